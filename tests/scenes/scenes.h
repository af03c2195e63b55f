/*
 * The fixpipe cross-check scene suite: small C99 drawings that use only the GL 1.x, GLU and OSMesa
 * C API, so that the same sources build against fixpipe and against Mesa.
 *
 * Coverage convention: the runner clears the colour buffer with alpha 0 before a scene draws, and
 * every scene draws with alpha 1 only (glColor3*, or glColor4* with alpha 1; a clear a scene issues
 * itself also uses alpha 1 and counts as touching the pixels it clears). A pixel whose alpha is 0 in
 * the output was therefore never written; the comparison uses this to find coverage differences.
 * Scenes never mask the alpha channel off.
 */
#ifndef FIXPIPE_SCENES_H
#define FIXPIPE_SCENES_H

#include <stddef.h>

struct fp_scene {
  const char *name;        /* file name stem, [a-z0-9_] */
  const char *description; /* one line */
  const char *features;    /* comma-separated list of what the scene exercises */
  int width, height;       /* colour buffer size in pixels */
  int depth_bits;          /* passed to OSMesaCreateContextExt (0: no depth buffer) */
  void (*draw)(int width, int height);
  int stencil_bits;        /* passed to OSMesaCreateContextExt (0 unless the scene needs a stencil buffer) */
};

/* All scenes, in report order: index 0 .. fp_scene_count()-1. */
int fp_scene_count(void);
const struct fp_scene *fp_scene_at(int index);
/* NULL when no scene has that name. */
const struct fp_scene *fp_scene_find(const char *name);

/* Deterministic pseudo-random numbers (xorshift32): rand() differs between C libraries. */
struct fp_rng {
  unsigned int state;
};
void fp_rng_seed(struct fp_rng *rng, unsigned int seed);
unsigned int fp_rng_next(struct fp_rng *rng);
/* Uniform in [lo, hi): 24 random bits, so the value is exact in float. */
float fp_rng_range(struct fp_rng *rng, float lo, float hi);

/* The book's Figure 2.1 set-up, shared by the scene files: the Gaussian z = exp(-(x^2 + y^2)) and
   the perspective camera looking at its [-1, 1]^2 domain from beyond the bounding box. */
float fp_gaussian(float x, float y);
void fp_book_camera(int width, int height);

/* glOrtho mapping window pixels (0..w, 0..h) with z in [-1, 1]; identity modelview. */
void fp_ortho_pixels(int width, int height);

/* Scene tables of the individual source files, each terminated by an entry whose name is NULL
   (concatenated by scene_list.c). */
extern const struct fp_scene fp_scenes_primitives[];
extern const struct fp_scene fp_scenes_pipeline[];
extern const struct fp_scene fp_scenes_lighting[]; /* scenes_lighting.c (issue 4) */
extern const struct fp_scene fp_scenes_fragment[]; /* scenes_fragment.c (issue 6) */
extern const struct fp_scene fp_scenes_texture[];  /* scenes_texture.c (issue 5) */
extern const struct fp_scene fp_scenes_legacy[];   /* scenes_legacy.c (issue 7) */
extern const struct fp_scene fp_scenes_shapes[];   /* scenes_shapes.c (issue 7) */

#endif
