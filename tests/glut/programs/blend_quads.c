/* Overlapping translucent quads, blended back to front with SRC_ALPHA / ONE_MINUS_SRC_ALPHA,
 * then additive (ONE, ONE) triangles on top. */
#include <GL/glut.h>

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1.0f, 0.0f, 0.0f, 0.75f); glRectf(-0.9f, -0.9f, 0.3f, 0.3f);
  glColor4f(0.0f, 1.0f, 0.0f, 0.5f);  glRectf(-0.5f, -0.6f, 0.6f, 0.5f);
  glColor4f(0.0f, 0.0f, 1.0f, 0.3f);  glRectf(-0.2f, -0.3f, 0.9f, 0.9f);
  glBlendFunc(GL_ONE, GL_ONE);
  glBegin(GL_TRIANGLES);
  glColor4f(0.3f, 0.2f, 0.1f, 1.0f); glVertex2f(-0.8f, 0.8f);
  glColor4f(0.1f, 0.2f, 0.3f, 1.0f); glVertex2f(0.0f, 0.2f);
  glColor4f(0.2f, 0.1f, 0.3f, 1.0f); glVertex2f(0.4f, 0.95f);
  glEnd();
  glDisable(GL_BLEND);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA);
  glutInitWindowSize(256, 256);
  glutCreateWindow("blend");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
