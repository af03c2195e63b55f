/* A gears-style demo in immediate mode: three meshing gears, flat-shaded faces and smooth inner
 * bores, one positional light, the animation started from the visibility callback (as the demos
 * of the era did) and advanced by the idle callback (ctest runs 4 frames). */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

static float angle;

static void gear(float inner, float outer, float width, int teeth, float depth) {
  const float r0 = inner, r1 = outer - depth / 2, r2 = outer + depth / 2, hw = width / 2;
  const float da = 2.0f * 3.14159265f / teeth / 4.0f;
  glShadeModel(GL_FLAT);
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (int side = 0; side < 2; ++side) {
    const float z = side ? -hw : hw;
    glNormal3f(0.0f, 0.0f, side ? -1.0f : 1.0f);
    glBegin(GL_QUAD_STRIP); /* the face ring between the bore and the tooth roots */
    for (int i = 0; i <= teeth; ++i) {
      const float a = i * 2.0f * 3.14159265f / teeth;
      if (side) { glVertex3f(r1 * cosf(a), r1 * sinf(a), z); glVertex3f(r0 * cosf(a), r0 * sinf(a), z); }
      else { glVertex3f(r0 * cosf(a), r0 * sinf(a), z); glVertex3f(r1 * cosf(a), r1 * sinf(a), z); }
    }
    glEnd();
    glBegin(GL_QUADS); /* the teeth seen from the side */
    for (int i = 0; i < teeth; ++i) {
      const float a = i * 2.0f * 3.14159265f / teeth;
      float px[4] = {r1 * cosf(a), r2 * cosf(a + da), r2 * cosf(a + 2 * da), r1 * cosf(a + 3 * da)};
      float py[4] = {r1 * sinf(a), r2 * sinf(a + da), r2 * sinf(a + 2 * da), r1 * sinf(a + 3 * da)};
      for (int k = 0; k < 4; ++k) {
        const int j = side ? 3 - k : k;
        glVertex3f(px[j], py[j], z);
      }
    }
    glEnd();
  }
  glBegin(GL_QUADS); /* the outward faces of the teeth */
  for (int i = 0; i < teeth; ++i) {
    const float a = i * 2.0f * 3.14159265f / teeth;
    const float as[5] = {a, a + da, a + 2 * da, a + 3 * da, a + 4 * da};
    const float rs[5] = {r1, r2, r2, r1, r1};
    for (int k = 0; k < 4; ++k) {
      const float x0 = rs[k] * cosf(as[k]), y0 = rs[k] * sinf(as[k]);
      const float x1 = rs[k + 1] * cosf(as[k + 1]), y1 = rs[k + 1] * sinf(as[k + 1]);
      float nx = y1 - y0, ny = -(x1 - x0);
      const float l = sqrtf(nx * nx + ny * ny);
      glNormal3f(nx / l, ny / l, 0.0f);
      glVertex3f(x0, y0, hw);
      glVertex3f(x0, y0, -hw);
      glVertex3f(x1, y1, -hw);
      glVertex3f(x1, y1, hw);
    }
  }
  glEnd();
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP); /* the bore, facing the axis */
  for (int i = 0; i <= teeth; ++i) {
    const float a = i * 2.0f * 3.14159265f / teeth;
    glNormal3f(-cosf(a), -sinf(a), 0.0f);
    glVertex3f(r0 * cosf(a), r0 * sinf(a), -hw);
    glVertex3f(r0 * cosf(a), r0 * sinf(a), hw);
  }
  glEnd();
}

static void colour(float r, float g, float b) {
  GLfloat c[] = {r, g, b, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-3.0f, -2.0f, 0.0f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  colour(0.75f, 0.15f, 0.05f);
  gear(1.0f, 4.0f, 1.0f, 20, 0.7f);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(3.1f, -2.0f, 0.0f);
  glRotatef(-2.0f * angle - 7.0f, 0.0f, 0.0f, 1.0f);
  colour(0.1f, 0.7f, 0.25f);
  gear(0.5f, 2.0f, 2.0f, 10, 0.7f);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-3.1f, 4.2f, 0.0f);
  glRotatef(-2.0f * angle - 21.0f, 0.0f, 0.0f, 1.0f);
  colour(0.25f, 0.3f, 0.9f);
  gear(1.3f, 2.0f, 0.5f, 10, 0.7f);
  glPopMatrix();
  glPopMatrix();
  glutSwapBuffers();
}

static void idle(void) {
  angle += 2.0f;
  glutPostRedisplay();
}

static void visible(int vis) { glutIdleFunc(vis == GLUT_VISIBLE ? idle : NULL); }

static void reshape(int width, int height) {
  GLfloat h = (GLfloat)height / (GLfloat)width;
  glViewport(0, 0, (GLint)width, (GLint)height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -h, h, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -40.0f);
}

int main(int argc, char **argv) {
  GLfloat pos[] = {4.0f, 6.0f, 10.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_DOUBLE);
  glutInitWindowSize(300, 300);
  glutCreateWindow("Gears");
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutVisibilityFunc(visible);
  glutMainLoop();
  return 0;
}
