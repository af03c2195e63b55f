/* No reshape callback: GLUT's default reshape sets the viewport to the window. The window size
 * comes from -geometry on the command line (ctest passes -geometry 160x120 -display :0 -sync). */
#include <GL/glut.h>
#include <stdio.h>

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.2f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex2f(-0.8f, -0.8f);
  glVertex2f(0.8f, -0.8f);
  glColor3f(0.0f, 0.5f, 1.0f);
  glVertex2f(0.8f, 0.8f);
  glVertex2f(-0.8f, 0.8f);
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  if (argc != 1) { fprintf(stderr, "glutInit left %d arguments\n", argc); return 1; }
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutCreateWindow(argv[0]);
  if (glutGet(GLUT_WINDOW_WIDTH) != 160 || glutGet(GLUT_WINDOW_HEIGHT) != 120) {
    fprintf(stderr, "window is %dx%d, -geometry asked for 160x120\n", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    return 1;
  }
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
