/* Every GLUT wire shape in a 3x3 grid, unlit, one colour each. */
#include <GL/glut.h>

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4.5, 4.5, -4.5, 4.5, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

static void place(int i) {
  glLoadIdentity();
  glTranslatef(-3.0f + 3.0f * (i % 3), 3.0f - 3.0f * (i / 3), 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  place(0); glutWireSphere(1.2, 12, 8);
  glColor3f(1.0f, 0.3f, 0.3f);
  place(1); glutWireCube(1.8);
  glColor3f(0.3f, 1.0f, 0.3f);
  place(2); glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); glutWireCone(1.0, 2.0, 10, 4);
  glColor3f(0.3f, 0.3f, 1.0f);
  place(3); glutWireTorus(0.3, 0.9, 8, 16);
  glColor3f(1.0f, 1.0f, 0.3f);
  place(4); glScalef(0.7f, 0.7f, 0.7f); glutWireDodecahedron();
  glColor3f(1.0f, 0.3f, 1.0f);
  place(5); glScalef(1.2f, 1.2f, 1.2f); glutWireOctahedron();
  glColor3f(0.3f, 1.0f, 1.0f);
  place(6); glScalef(1.2f, 1.2f, 1.2f); glutWireTetrahedron();
  glColor3f(1.0f, 0.6f, 0.2f);
  place(7); glScalef(1.2f, 1.2f, 1.2f); glutWireIcosahedron();
  glColor3f(0.8f, 0.8f, 0.8f);
  place(8); glutWireTeapot(0.9);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(360, 360);
  glutCreateWindow("wire shapes");
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
