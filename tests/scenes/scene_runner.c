/*
 * Renders scenes of the suite to PNG files. Built twice from the same source: fixpipe-scenes
 * (libfixpipe) and fixpipe-scenes-mesa (Mesa's libOSMesa), so only the GL/GLU/OSMesa C API is used.
 *
 *   scene_runner --list                  name, width, height, depth bits, description, features (TAB separated)
 *   scene_runner --info                  GL_VERSION, GL_RENDERER, GL_VENDOR of this build (one per line)
 *   scene_runner --scene NAME --out DIR  render one scene to DIR/NAME.png
 *   scene_runner --all --out DIR         render every scene
 *
 * Every scene gets a fresh context (OSMesaCreateContextExt(OSMESA_RGBA, depth bits, stencil bits, 0)) and a
 * colour buffer cleared to (0, 0, 0, 0) before it draws (see scenes.h for the alpha convention).
 * The PNG is RGBA with its top row at the top of the image (the Y_UP buffer is flipped), written to
 * a temporary name and renamed, so a failed run leaves no partial file.
 */
#include "scenes.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

static void usage(FILE *f) {
  fprintf(f, "usage: scene_runner --list | --info | --scene NAME --out DIR | --all --out DIR\n");
}

static int render(const struct fp_scene *s, const char *dir) {
  const int w = s->width, h = s->height;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, s->depth_bits, s->stencil_bits, 0, NULL);
  if (!ctx) {
    fprintf(stderr, "scene %s: OSMesaCreateContextExt(OSMESA_RGBA, %d, 0, 0) failed\n", s->name, s->depth_bits);
    return 1;
  }
  unsigned char *pixels = calloc((size_t)w * (size_t)h, 4);
  unsigned char *flipped = malloc((size_t)w * (size_t)h * 4);
  if (!pixels || !flipped) {
    fprintf(stderr, "scene %s: out of memory\n", s->name);
    return 1;
  }
  if (!OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, w, h)) {
    fprintf(stderr, "scene %s: OSMesaMakeCurrent(%dx%d) failed\n", s->name, w, h);
    return 1;
  }
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | (s->depth_bits >= 16 ? GL_DEPTH_BUFFER_BIT : 0));
  s->draw(w, h);
  glFinish();
  GLenum err = glGetError();
  if (err != GL_NO_ERROR) {
    /* A scene must be valid GL: an error means the scene or the implementation is wrong. */
    fprintf(stderr, "scene %s: glGetError() = 0x%04x after drawing\n", s->name, (unsigned)err);
    OSMesaDestroyContext(ctx);
    free(pixels);
    free(flipped);
    return 1;
  }
  for (int y = 0; y < h; ++y)
    memcpy(flipped + (size_t)y * w * 4, pixels + (size_t)(h - 1 - y) * w * 4, (size_t)w * 4);
  OSMesaDestroyContext(ctx);
  free(pixels);

  size_t n = strlen(dir) + strlen(s->name) + 64;
  char *path = malloc(n), *tmp = malloc(n);
  snprintf(path, n, "%s/%s.png", dir, s->name);
  snprintf(tmp, n, "%s/.%s.png.tmp%ld", dir, s->name, (long)getpid());
  int ok = stbi_write_png(tmp, w, h, 4, flipped, w * 4);
  free(flipped);
  if (!ok || rename(tmp, path) != 0) {
    fprintf(stderr, "scene %s: cannot write %s\n", s->name, path);
    remove(tmp);
    free(path);
    free(tmp);
    return 1;
  }
  free(path);
  free(tmp);
  return 0;
}

static int info(void) {
  static unsigned char pixel[4 * 4 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixel, GL_UNSIGNED_BYTE, 4, 4)) {
    fprintf(stderr, "cannot create an OSMesa context\n");
    return 1;
  }
  const char *v = (const char *)glGetString(GL_VERSION), *r = (const char *)glGetString(GL_RENDERER);
  const char *vendor = (const char *)glGetString(GL_VENDOR);
  printf("%s\n%s\n%s\n", v ? v : "(null)", r ? r : "(null)", vendor ? vendor : "(null)");
  OSMesaDestroyContext(ctx);
  return 0;
}

int main(int argc, char **argv) {
  const char *scene = NULL, *out = NULL;
  int all = 0, list = 0, want_info = 0;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--list") == 0) {
      list = 1;
    } else if (strcmp(argv[i], "--info") == 0) {
      want_info = 1;
    } else if (strcmp(argv[i], "--all") == 0) {
      all = 1;
    } else if (strcmp(argv[i], "--scene") == 0 && i + 1 < argc) {
      scene = argv[++i];
    } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out = argv[++i];
    } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    } else {
      fprintf(stderr, "scene_runner: unexpected argument '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }
  if (list) {
    for (int i = 0; i < fp_scene_count(); ++i) {
      const struct fp_scene *s = fp_scene_at(i);
      printf("%s\t%d\t%d\t%d\t%s\t%s\n", s->name, s->width, s->height, s->depth_bits, s->description,
             s->features);
    }
    return 0;
  }
  if (want_info) return info();
  if ((!scene && !all) || (scene && all) || !out) {
    usage(stderr);
    return 2;
  }
  if (access(out, W_OK) != 0) {
    fprintf(stderr, "scene_runner: output directory '%s' does not exist or is not writable\n", out);
    return 2;
  }
  if (scene) {
    const struct fp_scene *s = fp_scene_find(scene);
    if (!s) {
      fprintf(stderr, "scene_runner: no scene named '%s' (see --list)\n", scene);
      return 2;
    }
    return render(s, out);
  }
  int failures = 0;
  for (int i = 0; i < fp_scene_count(); ++i) failures += render(fp_scene_at(i), out);
  return failures ? 1 : 0;
}
