/* Era tricks with fragment state: polygon stipple (a screen-door pattern), line stipple, wide
 * lines, alpha test cutting a smooth alpha gradient, and XOR logic op drawing a rubber band. */
#include <GL/glut.h>

static GLubyte halftone[128];

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  /* Screen door. */
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(halftone);
  glColor3f(0.2f, 0.8f, 0.2f);
  glRectf(-0.95f, 0.05f, -0.05f, 0.95f);
  glDisable(GL_POLYGON_STIPPLE);
  /* Stippled, wide lines. */
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(3, 0xAAAA);
  glLineWidth(3.0f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glBegin(GL_LINES);
  glVertex2f(0.05f, 0.1f); glVertex2f(0.95f, 0.9f);
  glVertex2f(0.05f, 0.9f); glVertex2f(0.95f, 0.5f);
  glEnd();
  glLineStipple(1, 0x0F0F);
  glLineWidth(1.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(0.1f, 0.2f); glVertex2f(0.9f, 0.2f); glVertex2f(0.5f, 0.8f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  /* Alpha test on a gradient. */
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.4f);
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.3f, 0.3f, 0.0f); glVertex2f(-0.95f, -0.95f);
  glColor4f(0.9f, 0.3f, 0.3f, 1.0f); glVertex2f(-0.05f, -0.95f);
  glColor4f(0.3f, 0.3f, 0.9f, 1.0f); glVertex2f(-0.05f, -0.05f);
  glColor4f(0.3f, 0.3f, 0.9f, 0.0f); glVertex2f(-0.95f, -0.05f);
  glEnd();
  glDisable(GL_ALPHA_TEST);
  /* XOR rubber band over a filled square. */
  glColor3f(0.6f, 0.6f, 0.6f);
  glRectf(0.1f, -0.9f, 0.9f, -0.1f);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(0.3f, -0.7f, 0.95f, -0.3f);
  glDisable(GL_COLOR_LOGIC_OP);
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  for (int i = 0; i < 128; ++i) halftone[i] = (GLubyte)(((i / 4) % 2) ? 0x55 : 0xAA);
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(240, 240);
  glutCreateWindow("stipple");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
