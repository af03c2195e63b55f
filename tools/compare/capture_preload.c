/*
 * libfixpipe-capture.so: an LD_PRELOAD library for `fixpipe-compare --program`. It captures the
 * framebuffer an unmodified OSMesa program renders into, with either Mesa or fixpipe underneath.
 *
 * It interposes OSMesaMakeCurrent (remembers the bound buffer, type and size), glFinish and glFlush
 * (capture after the real call), and OSMesaDestroyContext (capture before the real call when the
 * context being destroyed is current). A new OSMesaMakeCurrent first captures the binding it
 * replaces. Each capture overwrites the PNG named by FIXPIPE_CAPTURE_PNG, so the file ends up
 * holding the last framebuffer the program bound, as it was at its last capture point.
 * Only GL_UNSIGNED_BYTE buffers are captured; formats RGBA, BGRA, ARGB, RGB, BGR are converted to
 * RGBA (alpha 255 for the 3-channel formats) with the top image row first (OSMESA_Y_UP respected,
 * as is OSMESA_ROW_LENGTH).
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>

/* The OSMesa constants (same values in Mesa's and fixpipe's osmesa.h); declared here so the library
 * depends on neither header. */
typedef struct osmesa_context *OSMesaContext;
#define FP_OSMESA_BGRA 0x1
#define FP_OSMESA_ARGB 0x2
#define FP_OSMESA_BGR 0x4
#define FP_OSMESA_FORMAT 0x22
#define FP_OSMESA_ROW_LENGTH 0x10
#define FP_OSMESA_Y_UP 0x11

typedef GLboolean (*make_current_fn)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
typedef void (*destroy_fn)(OSMesaContext);
typedef void (*void_fn)(void);
typedef void (*get_integerv_fn)(GLint, GLint *);

static OSMesaContext bound_ctx;
static void *bound_buffer;
static GLenum bound_type;
static int bound_w, bound_h;

static void *next_symbol(const char *name) {
  void *p = dlsym(RTLD_NEXT, name);
  if (!p) {
    fprintf(stderr, "libfixpipe-capture: %s not found in the OSMesa library\n", name);
    _exit(90);
  }
  return p;
}

static void capture(void) {
  const char *path = getenv("FIXPIPE_CAPTURE_PNG");
  if (!path || !bound_ctx || !bound_buffer || bound_w <= 0 || bound_h <= 0) return;
  if (bound_type != GL_UNSIGNED_BYTE) {
    fprintf(stderr, "libfixpipe-capture: buffer type 0x%x not captured (only GL_UNSIGNED_BYTE)\n", (unsigned)bound_type);
    return;
  }
  get_integerv_fn get = (get_integerv_fn)next_symbol("OSMesaGetIntegerv");
  GLint format = GL_RGBA, row_length = 0, y_up = 1;
  get(FP_OSMESA_FORMAT, &format);
  get(FP_OSMESA_ROW_LENGTH, &row_length);
  get(FP_OSMESA_Y_UP, &y_up);
  int bpp = (format == GL_RGB || format == FP_OSMESA_BGR) ? 3 : 4;
  if (format != GL_RGBA && format != GL_RGB && format != FP_OSMESA_BGRA && format != FP_OSMESA_ARGB &&
      format != FP_OSMESA_BGR) {
    fprintf(stderr, "libfixpipe-capture: colour format 0x%x not captured\n", (unsigned)format);
    return;
  }
  int stride = (row_length > 0 ? row_length : bound_w) * bpp;
  unsigned char *img = malloc((size_t)bound_w * (size_t)bound_h * 4);
  if (!img) return;
  for (int y = 0; y < bound_h; ++y) {
    int src_row = y_up ? bound_h - 1 - y : y;
    const unsigned char *s = (const unsigned char *)bound_buffer + (size_t)src_row * (size_t)stride;
    unsigned char *d = img + (size_t)y * (size_t)bound_w * 4;
    for (int x = 0; x < bound_w; ++x, s += bpp, d += 4) {
      switch (format) {
      case GL_RGBA: d[0] = s[0], d[1] = s[1], d[2] = s[2], d[3] = s[3]; break;
      case FP_OSMESA_BGRA: d[0] = s[2], d[1] = s[1], d[2] = s[0], d[3] = s[3]; break;
      case FP_OSMESA_ARGB: d[0] = s[1], d[1] = s[2], d[2] = s[3], d[3] = s[0]; break;
      case GL_RGB: d[0] = s[0], d[1] = s[1], d[2] = s[2], d[3] = 255; break;
      default: d[0] = s[2], d[1] = s[1], d[2] = s[0], d[3] = 255; break; /* BGR */
      }
    }
  }
  size_t n = strlen(path) + 32;
  char *tmp = malloc(n);
  if (tmp) {
    snprintf(tmp, n, "%s.tmp%ld", path, (long)getpid());
    if (stbi_write_png(tmp, bound_w, bound_h, 4, img, bound_w * 4) && rename(tmp, path) == 0) {
      /* captured */
    } else {
      fprintf(stderr, "libfixpipe-capture: cannot write %s\n", path);
      remove(tmp);
    }
    free(tmp);
  }
  free(img);
}

GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height) {
  make_current_fn real = (make_current_fn)next_symbol("OSMesaMakeCurrent");
  if (bound_ctx && bound_buffer && (ctx != bound_ctx || buffer != bound_buffer)) {
    ((void_fn)next_symbol("glFinish"))();
    capture();
  }
  GLboolean ok = real(ctx, buffer, type, width, height);
  if (ok) {
    bound_ctx = ctx;
    bound_buffer = buffer;
    bound_type = type;
    bound_w = width;
    bound_h = height;
  }
  return ok;
}

void OSMesaDestroyContext(OSMesaContext ctx) {
  if (ctx && ctx == bound_ctx) {
    ((void_fn)next_symbol("glFinish"))();
    capture();
    bound_ctx = NULL;
    bound_buffer = NULL;
  }
  ((destroy_fn)next_symbol("OSMesaDestroyContext"))(ctx);
}

void glFinish(void) {
  ((void_fn)next_symbol("glFinish"))();
  capture();
}

void glFlush(void) {
  ((void_fn)next_symbol("glFlush"))();
  /* glFlush does not wait for a threaded rasterizer (llvmpipe): finish before reading the buffer. */
  ((void_fn)next_symbol("glFinish"))();
  capture();
}
