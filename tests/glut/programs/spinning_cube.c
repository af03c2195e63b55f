/* An animated program: the idle callback advances the angle from glutGet(GLUT_ELAPSED_TIME) and
 * posts a redisplay, a timer changes the colour every 100 ms (ctest runs 6 frames). Keyboard and
 * mouse callbacks are registered as a real program would; they never fire headless. */
#include <GL/glut.h>
#include <stdlib.h>

static float angle;
static int colour_step;

static void idle(void) {
  angle = glutGet(GLUT_ELAPSED_TIME) * 0.09f; /* 90 degrees a second */
  glutPostRedisplay();
}

static void tick(int value) {
  colour_step = value;
  glutTimerFunc(100, tick, value + 1);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 27) exit(0);
}

static void mouse(int button, int state, int x, int y) { (void)button; (void)state; (void)x; (void)y; }

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(angle, 1.0f, 1.0f, 0.0f);
  GLfloat c[] = {0.2f + 0.15f * colour_step, 0.5f, 0.9f - 0.1f * colour_step, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
  glutSolidCube(1.5);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / h, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  GLfloat pos[] = {-1.0f, 2.0f, 2.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 240);
  glutCreateWindow("spin");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMouseFunc(mouse);
  glutIdleFunc(idle);
  glutTimerFunc(100, tick, 1);
  glutMainLoop();
  return 0;
}
