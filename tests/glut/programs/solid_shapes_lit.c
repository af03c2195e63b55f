/* Every GLUT solid shape in a 3x3 grid, lit by one directional light, depth tested, with
 * back-face culling (the teapot's front faces are clockwise, as in classic GLUT). */
#include <GL/glut.h>

static void init(void) {
  GLfloat light_pos[] = {1.0f, 1.0f, 1.0f, 0.0f};
  GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_NORMALIZE);
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4.5, 4.5, -4.5, 4.5, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

static void material(float r, float g, float b) {
  GLfloat c[] = {r, g, b, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
}

static void place(int i) {
  glLoadIdentity();
  glTranslatef(-3.0f + 3.0f * (i % 3), 3.0f - 3.0f * (i / 3), 0.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  material(0.9f, 0.9f, 0.9f); place(0); glutSolidSphere(1.2, 20, 14);
  material(0.9f, 0.2f, 0.2f); place(1); glutSolidCube(1.8);
  material(0.2f, 0.9f, 0.2f); place(2); glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); glutSolidCone(1.0, 2.0, 16, 4);
  material(0.2f, 0.4f, 0.9f); place(3); glutSolidTorus(0.35, 0.9, 12, 24);
  material(0.9f, 0.9f, 0.2f); place(4); glScalef(0.7f, 0.7f, 0.7f); glutSolidDodecahedron();
  material(0.9f, 0.2f, 0.9f); place(5); glScalef(1.2f, 1.2f, 1.2f); glutSolidOctahedron();
  material(0.2f, 0.9f, 0.9f); place(6); glScalef(1.2f, 1.2f, 1.2f); glutSolidTetrahedron();
  material(1.0f, 0.6f, 0.2f); place(7); glScalef(1.2f, 1.2f, 1.2f); glutSolidIcosahedron();
  material(0.8f, 0.7f, 0.6f); place(8);
  glFrontFace(GL_CW);
  glutSolidTeapot(0.9);
  glFrontFace(GL_CCW);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(360, 360);
  glutCreateWindow("solid shapes");
  init();
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
