/* Stencil buffer: a disk is drawn into the stencil only; a striped pattern is then drawn where
 * the stencil is 1, and a solid colour where it is not (GLUT_STENCIL window). */
#include <GL/glut.h>
#include <math.h>

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  /* Mask: a disk, written to the stencil only. */
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(0.0f, 0.0f);
  for (int i = 0; i <= 40; ++i) {
    float a = 6.2831853f * i / 40.0f;
    glVertex2f(0.7f * cosf(a), 0.7f * sinf(a));
  }
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  /* Inside the disk: stripes. */
  glStencilFunc(GL_EQUAL, 1, 0xff);
  for (int i = 0; i < 10; ++i) {
    glColor3f(i % 2 ? 1.0f : 0.2f, 0.4f, i % 2 ? 0.2f : 1.0f);
    glRectf(-1.0f + 0.2f * i, -1.0f, -0.8f + 0.2f * i, 1.0f);
  }
  /* Outside: a band across the window. */
  glStencilFunc(GL_NOTEQUAL, 1, 0xff);
  glColor3f(0.9f, 0.9f, 0.1f);
  glRectf(-1.0f, -0.3f, 1.0f, 0.3f);
  glDisable(GL_STENCIL_TEST);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_STENCIL);
  glutInitWindowSize(200, 200);
  glutCreateWindow("stencil");
  if (glutGet(GLUT_WINDOW_STENCIL_SIZE) < 1) return 1;
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
