/* The book's Listing 2.7 structure (main / viewing / draw) around a height plot of
 * f(x, y) = exp(-(x^2 + y^2)) drawn as coloured quads, with depth testing and double buffering. */
#include <GL/glut.h>
#include <math.h>

#define N 30

static float f(float x, float y) { return expf(-(x * x + y * y)); }

static void color_for(float z) { glColor3f(z, 0.3f + 0.5f * z, 1.0f - z); }

void viewing(int W, int H) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(3.0, -4.0, 3.0, 0.0, 0.0, 0.3, 0.0, 0.0, 1.0);

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (float)W / H, 0.5, 20.0);

  glViewport(0, 0, W, H);
}

void draw() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  float d = 4.0f / N;
  glBegin(GL_QUADS);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      float x0 = -2 + i * d, y0 = -2 + j * d, x1 = x0 + d, y1 = y0 + d;
      float z;
      z = f(x0, y0); color_for(z); glVertex3f(x0, y0, z);
      z = f(x1, y0); color_for(z); glVertex3f(x1, y0, z);
      z = f(x1, y1); color_for(z); glVertex3f(x1, y1, z);
      z = f(x0, y1); color_for(z); glVertex3f(x0, y1, z);
    }
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_DOUBLE);
  glutInitWindowSize(500, 500);
  glutCreateWindow("Complete program");
  glutDisplayFunc(draw);
  glutReshapeFunc(viewing);
  glutMainLoop();
  return 0;
}
