/* A plain OSMesa program for the capture check of fixpipe-compare --program: renders into an ARGB
 * buffer with a row length larger than the width and OSMESA_Y_UP off, and writes out.ppm from the
 * buffer itself. The capture library's PNG must equal out.ppm pixel for pixel (the clear and the
 * triangle use alpha 1). (Mesa 22.3 rejects OSMESA_BGR and garbles OSMESA_RGB, so a 3-byte format
 * cannot be cross-checked.) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  const int w = 90, h = 70, row = 101;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_ARGB, 24, 0, 0, NULL);
  unsigned char *buf = calloc((size_t)row * h, 4);
  if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
    fprintf(stderr, "OSMesa set-up failed\n");
    return 1;
  }
  OSMesaPixelStore(OSMESA_ROW_LENGTH, row);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(5.0f, 5.0f);   /* red at the bottom left */
  glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(85.0f, 10.0f);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(20.0f, 65.0f); /* white at the top */
  glEnd();
  glFinish();
  FILE *f = fopen("out.ppm", "wb");
  if (!f) return 1;
  fprintf(f, "P6\n%d %d\n255\n", w, h);
  for (int y = 0; y < h; ++y) /* Y_UP off: buffer row 0 is the top row */
    for (int x = 0; x < w; ++x) {
      const unsigned char *p = buf + ((size_t)y * row + x) * 4;
      unsigned char rgb[3] = {p[1], p[2], p[3]}; /* A R G B */
      fwrite(rgb, 1, 3, f);
    }
  fclose(f);
  OSMesaDestroyContext(ctx);
  free(buf);
  return 0;
}
