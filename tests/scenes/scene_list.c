/* The suite: the scene tables of all scene files in report order, plus the shared helpers. */
#include "scenes.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <string.h>

static const struct fp_scene *const fp_tables[] = {fp_scenes_primitives, fp_scenes_pipeline,
                                                         fp_scenes_lighting, fp_scenes_legacy, fp_scenes_shapes
#ifdef FIXPIPE_SCENES_FRAGMENT /* scenes_fragment.c (issue 6): defined where that file is compiled in */
                                                         , fp_scenes_fragment
#endif
#ifdef FIXPIPE_SCENES_TEXTURE /* scenes_texture.c (issue 5): defined where that file is compiled in */
                                                         , fp_scenes_texture
#endif
};

int fp_scene_count(void) {
  int n = 0;
  for (unsigned t = 0; t < sizeof fp_tables / sizeof fp_tables[0]; ++t)
    for (const struct fp_scene *s = fp_tables[t]; s->name; ++s) ++n;
  return n;
}

const struct fp_scene *fp_scene_at(int index) {
  for (unsigned t = 0; t < sizeof fp_tables / sizeof fp_tables[0]; ++t)
    for (const struct fp_scene *s = fp_tables[t]; s->name; ++s)
      if (index-- == 0) return s;
  return NULL;
}

const struct fp_scene *fp_scene_find(const char *name) {
  for (unsigned t = 0; t < sizeof fp_tables / sizeof fp_tables[0]; ++t)
    for (const struct fp_scene *s = fp_tables[t]; s->name; ++s)
      if (strcmp(s->name, name) == 0) return s;
  return NULL;
}

void fp_rng_seed(struct fp_rng *rng, unsigned int seed) { rng->state = seed ? seed : 0x9e3779b9u; }

unsigned int fp_rng_next(struct fp_rng *rng) {
  unsigned int x = rng->state;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  rng->state = x;
  return x;
}

float fp_rng_range(struct fp_rng *rng, float lo, float hi) {
  float u = (float)(fp_rng_next(rng) >> 8) * (1.0f / 16777216.0f);
  return lo + (hi - lo) * u;
}

void fp_ortho_pixels(int width, int height) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, (double)width, 0.0, (double)height, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

float fp_gaussian(float x, float y) { return expf(-(x * x + y * y)); }

void fp_book_camera(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(2.6, -3.2, 2.4, 0.0, 0.0, 0.25, 0.0, 0.0, 1.0);
}
