/* Picking: named objects are drawn in selection mode (glRenderMode(GL_SELECT)) through a 5x5 pixel
 * gluPickMatrix region at a few window positions; the names hit at each position are printed and
 * checked, then the scene is rendered with every object that was hit highlighted.
 *
 * Names: a lit sphere (group 10, object 1), a cube (group 10, object 2), a torus (group 20,
 * object 3), a flat panel behind the cube (object 4, no group) and a small sphere that no pick
 * reaches (object 5, drawn unhighlighted). The projection is orthographic,
 * 40 pixels per unit, so each pick position is known to cover exactly the objects listed below. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 320
#define HEIGHT 240
#define PICKS 5

struct pick {
  int x, y;              /* GL window coordinates (origin bottom left) */
  const char *expected;  /* the hit records, each as its name stack "a.b", in hit order */
};

static const struct pick picks[PICKS] = {
    {56, 120, "10.1"},        /* the sphere */
    {160, 120, "10.2 4"},     /* the cube and the panel behind it */
    {302, 120, "20.3"},       /* the torus ring */
    {216, 120, "4"},          /* the panel beside the cube */
    {160, 220, ""},           /* empty background */
};

static int highlighted[6]; /* indexed by object name 1..5 */
static int picked = 0;

static void projection(void) { glOrtho(-4.0, 4.0, -3.0, 3.0, -10.0, 10.0); }

static void material(int name) {
  GLfloat normal[] = {0.35f, 0.45f, 0.8f, 1.0f};
  GLfloat hot[] = {1.0f, 0.85f, 0.1f, 1.0f};
  GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
  GLfloat glow[] = {0.3f, 0.15f, 0.0f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, highlighted[name] ? hot : normal);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, highlighted[name] ? glow : none);
}

static void scene(void) {
  glLoadIdentity();
  glPushName(10);
  glPushName(1);
  material(1);
  glPushMatrix();
  glTranslatef(-2.6f, 0.0f, 0.0f);
  glutSolidSphere(0.8, 20, 14);
  glPopMatrix();
  glLoadName(2);
  material(2);
  glPushMatrix();
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidCube(1.2);
  glPopMatrix();
  glPopName();
  glLoadName(20);
  glPushName(3);
  material(3);
  glPushMatrix();
  glTranslatef(2.8f, 0.0f, 0.0f);
  glutSolidTorus(0.25, 0.75, 12, 24);
  glPopMatrix();
  glPopName();
  glPopName();
  glPushName(4);
  material(4);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  glVertex3f(-1.7f, -1.0f, -3.0f);
  glVertex3f(1.7f, -1.0f, -3.0f);
  glVertex3f(1.7f, 1.0f, -3.0f);
  glVertex3f(-1.7f, 1.0f, -3.0f);
  glEnd();
  glLoadName(5);
  material(5);
  glPushMatrix();
  glTranslatef(3.1f, 2.1f, 0.0f);
  glutSolidSphere(0.5, 16, 12);
  glPopMatrix();
  glPopName();
}

/* Selects at one position; writes the hit records as name stacks into text. */
static void pick_at(int x, int y, char *text, size_t size) {
  GLuint buffer[128];
  GLint viewport[4];
  GLint hits, i;
  GLuint *p = buffer;
  size_t used = 0;
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(128, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluPickMatrix(x, y, 5.0, 5.0, viewport);
  projection();
  glMatrixMode(GL_MODELVIEW);
  scene();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  hits = glRenderMode(GL_RENDER);
  text[0] = '\0';
  for (i = 0; i < hits; ++i) {
    GLuint count = p[0], j;
    p += 3; /* count, min z, max z */
    if (i > 0 && used + 1 < size) text[used++] = ' ';
    for (j = 0; j < count; ++j) {
      int n = snprintf(text + used, size - used, j ? ".%u" : "%u", p[j]);
      if (n > 0) used += (size_t)n;
      if (p[j] >= 1 && p[j] <= 5) highlighted[p[j]] = 1;
    }
    p += count;
    text[used < size ? used : size - 1] = '\0';
  }
}

static void do_picks(void) {
  int i, failed = 0;
  for (i = 0; i < PICKS; ++i) {
    char text[256];
    pick_at(picks[i].x, picks[i].y, text, sizeof text);
    printf("pick (%d, %d): [%s]\n", picks[i].x, picks[i].y, text);
    if (strcmp(text, picks[i].expected) != 0) {
      fprintf(stderr, "picking: at (%d, %d) expected [%s], got [%s]\n", picks[i].x, picks[i].y,
              picks[i].expected, text);
      failed = 1;
    }
  }
  fflush(stdout);
  if (failed) exit(1);
}

static void display(void) {
  if (!picked) {
    do_picks();
    picked = 1;
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  scene();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  projection();
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  GLfloat pos[] = {-1.0f, 2.0f, 3.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(WIDTH, HEIGHT);
  glutCreateWindow("picking");
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
