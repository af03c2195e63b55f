/* Bitmap-font labels (glRasterPos2i + glutBitmapCharacter) over a coloured background, in all
 * bitmap fonts. */
#include <GL/glut.h>

static void label(int x, int y, void *font, const char *s) {
  glRasterPos2i(x, y);
  for (; *s; ++s) glutBitmapCharacter(font, *s);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.2f, 0.2f, 0.5f);
  glRecti(0, 0, 100, 200);
  glColor3f(1.0f, 1.0f, 1.0f);
  label(5, 180, GLUT_BITMAP_8_BY_13, "8x13 Hello");
  label(5, 160, GLUT_BITMAP_9_BY_15, "9x15 World");
  glColor3f(1.0f, 1.0f, 0.0f);
  label(5, 140, GLUT_BITMAP_TIMES_ROMAN_10, "Times 10");
  label(5, 110, GLUT_BITMAP_TIMES_ROMAN_24, "Times 24");
  glColor3f(0.0f, 1.0f, 0.5f);
  label(5, 90, GLUT_BITMAP_HELVETICA_10, "Helvetica 10");
  label(5, 70, GLUT_BITMAP_HELVETICA_12, "Helvetica 12");
  label(5, 40, GLUT_BITMAP_HELVETICA_18, "Helv 18 !?");
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, w, 0, h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(200, 200);
  glutCreateWindow("bitmap text");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
