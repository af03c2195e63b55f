/* Hidden-line rendering: filled polygons pushed back with glPolygonOffset, then the wire shape
 * on top (an icosahedron and a flat-shaded torus). */
#include <GL/glut.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-1.3f, 0.0f, 0.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glColor3f(0.1f, 0.1f, 0.3f);
  glutSolidIcosahedron();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glColor3f(1.0f, 1.0f, 1.0f);
  glutWireIcosahedron();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.2f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glColor3f(0.3f, 0.1f, 0.1f);
  glutSolidTorus(0.25, 0.75, 8, 16);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glColor3f(1.0f, 0.8f, 0.3f);
  glutWireTorus(0.25, 0.75, 8, 16);
  glShadeModel(GL_SMOOTH);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.5, 12.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 200);
  glutCreateWindow("hidden line");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
