/* A single-buffered 2D program: gluOrtho2D, smooth-shaded triangles and a fan, glFlush at the
 * end of display (the image is written when display returns). */
#include <GL/glut.h>
#include <math.h>

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void display(void) {
  glClearColor(0.0, 0.0, 0.0, 0.0);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0, 0.0, 0.0); glVertex2i(20, 20);
  glColor3f(0.0, 1.0, 0.0); glVertex2i(180, 30);
  glColor3f(0.0, 0.0, 1.0); glVertex2i(90, 170);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0, 1.0, 1.0); glVertex2f(230.0f, 120.0f);
  for (int i = 0; i <= 12; ++i) {
    float a = (float)i / 12.0f * 6.2831853f;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.5f);
    glVertex2f(230.0f + 55.0f * cosf(a), 120.0f + 55.0f * sinf(a));
  }
  glEnd();
  glFlush();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 200);
  glutInitWindowPosition(100, 100);
  glutCreateWindow("single buffer");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
