/* Two top-level windows and a sub-window, each with its own context and callbacks: the first
 * window (a lit octahedron over a gradient) is the one written; the others are drawn too, and
 * drawing in them must not disturb it (glutSetWindow switches contexts). */
#include <GL/glut.h>
#include <stdio.h>

static int main_win, other_win, sub_win;

static void main_display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.0, 2.0, -1.5, 1.5, -5.0, 5.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor3f(0.1f, 0.1f, 0.3f); glVertex3f(-2.0f, -1.5f, -4.0f); glVertex3f(2.0f, -1.5f, -4.0f);
  glColor3f(0.5f, 0.6f, 0.9f); glVertex3f(2.0f, 1.5f, -4.0f); glVertex3f(-2.0f, 1.5f, -4.0f);
  glEnd();
  glEnable(GL_LIGHTING);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glutSolidOctahedron();
  glutSwapBuffers();
}

static void other_display(void) {
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.0f, 1.0f, 0.0f);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glutSwapBuffers();
}

static void sub_display(void) {
  glClearColor(1.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  GLfloat pos[] = {1.0f, 1.0f, 1.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 150);
  main_win = glutCreateWindow("main");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_COLOR_MATERIAL);
  glutDisplayFunc(main_display);
  sub_win = glutCreateSubWindow(main_win, 10, 10, 50, 40);
  glutDisplayFunc(sub_display);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(64, 64);
  other_win = glutCreateWindow("other");
  glutDisplayFunc(other_display);
  glutSetWindow(main_win);
  if (glutGetWindow() != main_win || glutGet(GLUT_WINDOW_NUM_CHILDREN) != 1 || glutGet(GLUT_WINDOW_WIDTH) != 200) {
    fprintf(stderr, "window bookkeeping is wrong\n");
    return 1;
  }
  glutMainLoop();
  return 0;
}
