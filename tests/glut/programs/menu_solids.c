/* A menu-driven viewer as programs of the era were written: a menu (with a submenu) chooses the
 * solid, the right button opens it; headless, the menu is created and attached but never shown,
 * so the initial choice is drawn. Flat-shaded platonic solids, spot light, GL_COLOR_MATERIAL. */
#include <GL/glut.h>
#include <stdlib.h>

static int shape = 2;

static void choose(int value) {
  if (value == 0) exit(0);
  shape = value;
  glutPostRedisplay();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
  glColor3f(0.8f, 0.6f, 0.3f);
  glPushMatrix();
  glTranslatef(-1.2f, 0.0f, 0.0f);
  switch (shape) {
  case 1: glutSolidTetrahedron(); break;
  case 2: glutSolidOctahedron(); break;
  case 3: glScalef(0.6f, 0.6f, 0.6f); glutSolidDodecahedron(); break;
  default: glutSolidIcosahedron(); break;
  }
  glPopMatrix();
  glColor3f(0.3f, 0.7f, 0.8f);
  glTranslatef(1.2f, 0.0f, 0.0f);
  glutSolidIcosahedron();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / h, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  GLfloat pos[] = {0.0f, 0.0f, 2.0f, 1.0f};
  GLfloat dir[] = {0.0f, 0.0f, -1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 200);
  glutCreateWindow("solids");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
  glEnable(GL_COLOR_MATERIAL);
  glShadeModel(GL_FLAT);
  int sub = glutCreateMenu(choose);
  glutAddMenuEntry("Dodecahedron", 3);
  glutAddMenuEntry("Icosahedron", 4);
  glutCreateMenu(choose);
  glutAddMenuEntry("Tetrahedron", 1);
  glutAddMenuEntry("Octahedron", 2);
  glutAddSubMenu("More", sub);
  glutAddMenuEntry("Quit", 0);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
