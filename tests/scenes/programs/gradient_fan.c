/* A plain OSMesa program, written as a user would (nothing from fixpipe): draws a smooth-shaded fan
 * and a few lines into a W x H buffer (arguments, default 128 x 96), then writes out.ppm.
 * Used by the compare_program_sample test of fixpipe-compare --program. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv) {
  int w = argc > 1 ? atoi(argv[1]) : 128, h = argc > 2 ? atoi(argv[2]) : 96;
  if (w <= 0 || h <= 0) {
    fprintf(stderr, "usage: gradient_fan [WIDTH HEIGHT]\n");
    return 1;
  }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  unsigned char *buf = malloc((size_t)w * h * 4);
  if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
    fprintf(stderr, "OSMesa set-up failed\n");
    return 1;
  }
  glClearColor(0.1f, 0.1f, 0.2f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.0f, 0.0f);
  for (int i = 0; i <= 10; ++i) {
    float a = (float)i * 0.6283185f;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.2f);
    glVertex2f(0.8f * cosf(a), 0.8f * sinf(a));
  }
  glEnd();
  glBegin(GL_LINES);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(-0.95f, -0.9f);
  glVertex2f(0.95f, 0.85f);
  glEnd();
  glFinish();
  FILE *f = fopen("out.ppm", "wb");
  if (f) {
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; --y)
      for (int x = 0; x < w; ++x) fwrite(buf + ((size_t)y * w + x) * 4, 1, 3, f);
    fclose(f);
  }
  OSMesaDestroyContext(ctx);
  free(buf);
  return 0;
}
