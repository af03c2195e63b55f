/* Stroke-font text (glutStrokeCharacter) at several scales and rotations, in two colours, with
 * wide lines. */
#include <GL/glut.h>

static void text(const char *s) {
  for (; *s; ++s) glutStrokeCharacter(GLUT_STROKE_ROMAN, *s);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 0.0f);
  glTranslatef(10.0f, 140.0f, 0.0f);
  glScalef(0.2f, 0.2f, 1.0f);
  text("GLUT 3.7");
  glLoadIdentity();
  glColor3f(0.4f, 0.8f, 1.0f);
  glLineWidth(2.0f);
  glTranslatef(20.0f, 30.0f, 0.0f);
  glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
  glScalef(0.15f, 0.15f, 1.0f);
  for (const char *s = "fixpipe!"; *s; ++s) glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, *s);
  glLineWidth(1.0f);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, w, 0, h);
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(200, 200);
  glutCreateWindow("stroke");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
