/* Deliberately crashes after binding a framebuffer: fixpipe-compare --program must report it. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <signal.h>
#include <stdlib.h>

int main(void) {
  static unsigned char buf[16 * 16 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16)) return 1;
  glClear(GL_COLOR_BUFFER_BIT);
  raise(SIGSEGV);
  return 0;
}
