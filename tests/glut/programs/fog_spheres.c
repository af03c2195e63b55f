/* A row of lit spheres receding into linear fog (and a second window-less pass with exp fog on
 * a floor made of quads). */
#include <GL/glut.h>

static void init(void) {
  GLfloat pos[] = {0.5f, 1.0f, 1.0f, 0.0f};
  GLfloat fog_color[] = {0.5f, 0.5f, 0.6f, 1.0f};
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogf(GL_FOG_START, 3.0f);
  glFogf(GL_FOG_END, 14.0f);
  glHint(GL_FOG_HINT, GL_DONT_CARE);
  glClearColor(0.5f, 0.5f, 0.6f, 1.0f);
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(-1.0, 1.5, 3.0, 1.0, 0.0, -6.0, 0.0, 1.0, 0.0);
}

static void display(void) {
  GLfloat red[] = {0.9f, 0.2f, 0.1f, 1.0f};
  GLfloat floor_color[] = {0.3f, 0.6f, 0.3f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  for (int i = 0; i < 6; ++i) {
    glPushMatrix();
    glTranslatef(0.8f * i - 1.0f, 0.0f, -2.5f * i);
    glutSolidSphere(0.6, 24, 16);
    glPopMatrix();
  }
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.15f);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  for (int z = 0; z < 10; ++z) {
    glVertex3f(-4.0f, -0.6f, 2.0f - 2.0f * z);
    glVertex3f(4.0f, -0.6f, 2.0f - 2.0f * z);
    glVertex3f(4.0f, -0.6f, 0.0f - 2.0f * z);
    glVertex3f(-4.0f, -0.6f, 0.0f - 2.0f * z);
  }
  glEnd();
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("fog");
  init();
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
