/* GLU quadrics in every draw style, lit: a smooth sphere, a flat cylinder, an inside-out cone,
 * a disk with a hole, a partial disk, and line/point/silhouette versions. */
#include <GL/glut.h>

static GLUquadricObj *q;

static void init(void) {
  GLfloat pos[] = {1.0f, 2.0f, 3.0f, 0.0f};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_COLOR_MATERIAL);
  q = gluNewQuadric();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4.0, 4.0, -3.0, 3.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

static void at(float x, float y) {
  glLoadIdentity();
  glTranslatef(x, y, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gluQuadricDrawStyle(q, GLU_FILL);
  gluQuadricNormals(q, GLU_SMOOTH);
  glColor3f(0.9f, 0.3f, 0.3f); at(-2.7f, 1.5f); gluSphere(q, 0.9, 20, 12);
  gluQuadricNormals(q, GLU_FLAT);
  glColor3f(0.3f, 0.9f, 0.3f); at(0.0f, 1.2f); gluCylinder(q, 0.7, 0.7, 1.2, 12, 3);
  gluQuadricNormals(q, GLU_SMOOTH);
  gluQuadricOrientation(q, GLU_INSIDE);
  glColor3f(0.3f, 0.3f, 0.9f); at(2.7f, 1.2f); gluCylinder(q, 0.9, 0.0, 1.4, 16, 2);
  gluQuadricOrientation(q, GLU_OUTSIDE);
  glColor3f(0.9f, 0.9f, 0.3f); at(-2.7f, -1.5f); gluDisk(q, 0.3, 0.9, 16, 3);
  glColor3f(0.9f, 0.5f, 0.9f); at(0.0f, -1.5f); gluPartialDisk(q, 0.0, 0.9, 12, 2, 30.0, 250.0);
  glDisable(GL_LIGHTING);
  gluQuadricDrawStyle(q, GLU_LINE);
  glColor3f(1.0f, 1.0f, 1.0f); at(2.7f, -1.5f); gluSphere(q, 0.8, 10, 6);
  gluQuadricDrawStyle(q, GLU_SILHOUETTE);
  glColor3f(0.0f, 1.0f, 1.0f); at(1.3f, -0.2f); gluDisk(q, 0.2, 0.5, 10, 2);
  gluQuadricDrawStyle(q, GLU_POINT);
  glColor3f(1.0f, 0.6f, 0.0f); at(-1.3f, -0.2f); gluCylinder(q, 0.4, 0.2, 0.8, 10, 3);
  glEnable(GL_LIGHTING);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 300);
  glutCreateWindow("quadrics");
  init();
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  gluDeleteQuadric(q);
  return 0;
}
