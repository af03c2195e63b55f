/* User clip planes cut a lit sphere and a torus open (glClipPlane, GL_CLIP_PLANE0/1). */
#include <GL/glut.h>

static void display(void) {
  GLdouble eq0[] = {0.0, 1.0, 0.0, 0.2};
  GLdouble eq1[] = {1.0, 0.0, -0.5, 0.0};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  gluLookAt(0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glPushMatrix();
  glTranslatef(-1.1f, 0.0f, 0.0f);
  glClipPlane(GL_CLIP_PLANE0, eq0);
  glEnable(GL_CLIP_PLANE0);
  glutSolidSphere(1.0, 24, 16);
  glDisable(GL_CLIP_PLANE0);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.2f, 0.0f, 0.0f);
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  glClipPlane(GL_CLIP_PLANE1, eq1);
  glEnable(GL_CLIP_PLANE1);
  glutSolidTorus(0.3, 0.8, 12, 24);
  glDisable(GL_CLIP_PLANE1);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  GLfloat pos[] = {1.0f, 1.0f, 2.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 200);
  glutCreateWindow("clip");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
