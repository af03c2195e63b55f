/* Scenes of the per-fragment operations and the rest of rasterization (issue 6): the book's
 * Figures 2.7 and 2.8 (a half-transparent height plot over its grid), blending factors and
 * equations, alpha test, logic ops, fog of each mode, stencil masking, polygon offset, polygon
 * stipple and user clip planes.
 *
 * Alpha convention (scenes.h): blended pixels keep a non-zero alpha (source alphas are >= 0.25 and
 * backgrounds are drawn or cleared with alpha 1), except where a scene says otherwise. The stencil
 * scenes need 8 stencil bits: their table entries ask the runner for them; without a stencil buffer GL makes the stencil test pass. */
#define GL_GLEXT_PROTOTYPES
#include "scenes.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <math.h>

/* ---------------------------------------------------------------------------------------------- */
/* The book's height plot: exp(-(x^2+y^2)) on [-1,1]^2, 30x30 samples as GL_QUADS over the red
 * sample grid at z = 0, perspective camera (as heightplot and scenes_pipeline.c draw it). */

static float sample(int i, int n) { return -1.0f + 2.0f * (float)i / (float)(n - 1); }

static void plot_grid(int n) {
  glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
  glBegin(GL_LINES);
  for (int i = 0; i < n; ++i) {
    glVertex3f(sample(i, n), -1.0f, 0.0f);
    glVertex3f(sample(i, n), 1.0f, 0.0f);
    glVertex3f(-1.0f, sample(i, n), 0.0f);
    glVertex3f(1.0f, sample(i, n), 0.0f);
  }
  glEnd();
}

static void plot_quads(int n, float alpha) {
  glColor4f(0.3f, 0.8f, 0.37f, alpha);
  glBegin(GL_QUADS);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        float x = sample(i + corner[k][0], n), y = sample(j + corner[k][1], n);
        glVertex3f(x, y, fp_gaussian(x, y));
      }
    }
  glEnd();
}

/* Figure 2.7a: the grid alone, opaque, on black. */
static void draw_fig2_7a(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  plot_grid(30);
}

/* Figure 2.7b: the plot with alpha 0.7 blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over the grid. */
static void draw_fig2_7b(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  plot_grid(30);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  plot_quads(30, 0.7f);
}

/* Figure 2.7c: as 2.7b with depth writes off while blending, so hidden parts of the surface blend
 * too (the surface and the grid both show through). */
static void draw_fig2_7c(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  plot_grid(30);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  plot_quads(30, 0.7f);
  glDepthMask(GL_TRUE);
}

/* Figure 2.8: Figure 2.7b on a white background. */
static void draw_fig2_8(int w, int h) {
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_fig2_7b(w, h);
}

/* Additive blending (SRC_ALPHA, ONE) of overlapping smooth triangles: saturation at 255. */
static void draw_blend_additive(int w, int h) {
  struct fp_rng rng;
  fp_rng_seed(&rng, 77);
  fp_ortho_pixels(w, h);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 60; ++i)
    for (int k = 0; k < 3; ++k) {
      glColor4f(fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1),
                fp_rng_range(&rng, 0.25f, 1));
      glVertex2f(fp_rng_range(&rng, -20, (float)w + 20), fp_rng_range(&rng, -20, (float)h + 20));
    }
  glEnd();
}

/* Additive blending on the book's plot: SRC_ALPHA, ONE over the grid with depth writes off. */
static void draw_blend_additive_plot(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  plot_grid(30);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  glDepthMask(GL_FALSE);
  plot_quads(30, 0.4f);
  glDepthMask(GL_TRUE);
}

static const GLenum kFactors[15] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                                    GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                    GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR,
                                    GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};

/* A smooth destination gradient with alpha from 0.3 to 1 over the cell (x0, y0, size). */
static void gradient_cell(float x0, float y0, float s) {
  glBegin(GL_QUADS);
  glColor4f(1.0f, 0.1f, 0.2f, 0.3f);
  glVertex2f(x0, y0);
  glColor4f(0.1f, 0.9f, 0.3f, 0.6f);
  glVertex2f(x0 + s, y0);
  glColor4f(0.2f, 0.3f, 1.0f, 1.0f);
  glVertex2f(x0 + s, y0 + s);
  glColor4f(0.9f, 0.9f, 0.1f, 0.8f);
  glVertex2f(x0, y0 + s);
  glEnd();
}

/* A source triangle with its own smooth colours over the cell. */
static void source_triangle(float x0, float y0, float s) {
  glBegin(GL_TRIANGLES);
  glColor4f(0.9f, 0.6f, 0.1f, 0.9f);
  glVertex2f(x0, y0 + 0.1f * s);
  glColor4f(0.2f, 0.4f, 0.8f, 0.4f);
  glVertex2f(x0 + s, y0 + 0.4f * s);
  glColor4f(0.5f, 1.0f, 0.6f, 0.65f);
  glVertex2f(x0 + 0.3f * s, y0 + s);
  glEnd();
}

/* All 15 x 15 source/destination factor pairs with GL_FUNC_ADD and a blend colour, one 16x16 cell
 * each (row: source factor, column: destination factor). Factors like ZERO, ZERO write alpha 0. */
static void draw_blend_factor_matrix(int w, int h) {
  fp_ortho_pixels(w, h);
  glBlendColor(0.25f, 0.5f, 0.75f, 0.6f);
  for (int s = 0; s < 15; ++s)
    for (int d = 0; d < 15; ++d) {
      float x0 = 8.0f + 16.0f * (float)d, y0 = 8.0f + 16.0f * (float)s;
      glDisable(GL_BLEND);
      gradient_cell(x0, y0, 16.0f);
      glEnable(GL_BLEND);
      glBlendFunc(kFactors[s], kFactors[d]);
      source_triangle(x0, y0, 16.0f);
    }
}

/* The five equations (rows) with separate RGB/alpha factors and equations (columns). */
static void draw_blend_equations(int w, int h) {
  static const GLenum eq[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
  static const GLenum f[4][4] = {{GL_ONE, GL_ONE, GL_ONE, GL_ONE},
                                 {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO},
                                 {GL_DST_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA_SATURATE, GL_ONE},
                                 {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_ONE, GL_ONE}};
  fp_ortho_pixels(w, h);
  glBlendColor(0.8f, 0.3f, 0.55f, 0.35f);
  for (int e = 0; e < 5; ++e)
    for (int c = 0; c < 4; ++c) {
      float x0 = 8.0f + 60.0f * (float)c, y0 = 8.0f + 48.0f * (float)e;
      glDisable(GL_BLEND);
      gradient_cell(x0, y0, 44.0f);
      glEnable(GL_BLEND);
      glBlendFuncSeparate(f[c][0], f[c][1], f[c][2], f[c][3]);
      glBlendEquationSeparate(eq[e], eq[(e + c) % 5]);
      source_triangle(x0, y0, 44.0f);
    }
}

/* Alpha test: eight functions (bands) on a horizontal alpha ramp, reference 0.5 (and 0.3 for the
 * lower half of each band). Pixels failing the test keep the runner's clear (alpha 0). */
static void draw_alpha_test(int w, int h) {
  fp_ortho_pixels(w, h);
  glEnable(GL_ALPHA_TEST);
  for (int f = 0; f < 8; ++f)
    for (int half = 0; half < 2; ++half) {
      float y0 = (float)(f * 32 + half * 16);
      glAlphaFunc(GL_NEVER + f, half ? 0.5f : 0.3f);
      glBegin(GL_QUADS);
      glColor4f(1.0f, 0.2f, 0.0f, 0.01f);
      glVertex2f(0.0f, y0);
      glColor4f(0.0f, 0.5f, 1.0f, 1.0f);
      glVertex2f((float)w, y0);
      glVertex2f((float)w, y0 + 15.0f);
      glColor4f(1.0f, 0.2f, 0.0f, 0.01f);
      glVertex2f(0.0f, y0 + 15.0f);
      glEnd();
    }
}

/* The sixteen logic ops (4x4 cells) of a smooth triangle over a gradient; ops such as CLEAR or AND
 * write alpha 0 in places (the same on both renderers). Blending is enabled and ignored. */
static void draw_logic_ops(int w, int h) {
  fp_ortho_pixels(w, h);
  for (int op = 0; op < 16; ++op) {
    float x0 = 4.0f + 63.0f * (float)(op % 4), y0 = 4.0f + 63.0f * (float)(op / 4);
    glDisable(GL_COLOR_LOGIC_OP);
    gradient_cell(x0, y0, 58.0f);
    glEnable(GL_COLOR_LOGIC_OP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glLogicOp(GL_CLEAR + op);
    source_triangle(x0, y0, 58.0f);
    glDisable(GL_BLEND);
  }
}

/* ---------------------------------------------------------------------------------------------- */
/* Fog on the coloured height plot, one scene per mode; the fog colour is opaque. */

static void fogged_plot(int w, int h, GLenum mode) {
  static const GLfloat fog_colour[4] = {0.55f, 0.6f, 0.7f, 1.0f};
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, mode);
  glFogfv(GL_FOG_COLOR, fog_colour);
  glFogf(GL_FOG_START, 3.2f);
  glFogf(GL_FOG_END, 6.0f);
  glFogf(GL_FOG_DENSITY, mode == GL_EXP ? 0.35f : 0.3f);
  plot_grid(30);
  glBegin(GL_QUADS);
  for (int j = 0; j + 1 < 30; ++j)
    for (int i = 0; i + 1 < 30; ++i) {
      static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        float x = sample(i + corner[k][0], 30), y = sample(j + corner[k][1], 30), z = fp_gaussian(x, y);
        glColor3f(z, 0.3f + 0.5f * (1.0f - z), 1.0f - z);
        glVertex3f(x, y, z);
      }
    }
  glEnd();
}

static void draw_fog_linear(int w, int h) { fogged_plot(w, h, GL_LINEAR); }
static void draw_fog_exp(int w, int h) { fogged_plot(w, h, GL_EXP); }
static void draw_fog_exp2(int w, int h) { fogged_plot(w, h, GL_EXP2); }

/* ---------------------------------------------------------------------------------------------- */
/* Stencil (8 stencil bits needed). */

/* A disc of stencil 1 written with the colour masked off, then the plot drawn only inside it and
 * its grid only outside. */
static void draw_stencil_mask(int w, int h) {
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  fp_ortho_pixels(w, h);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE); /* alpha stays writable (scenes.h) */
  glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f((float)w * 0.5f, (float)h * 0.5f);
  for (int i = 0; i <= 48; ++i) {
    float a = 6.2831853f * (float)i / 48.0f;
    glVertex2f((float)w * (0.5f + 0.33f * cosf(a)), (float)h * (0.5f + 0.33f * sinf(a)));
  }
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
  plot_grid(30);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  plot_quads(30, 1.0f);
}

/* Random triangles counting overlaps with INCR / DECR_WRAP by facing (separate front/back state),
 * then the count shown as colour bands with EQUAL tests. */
static void draw_stencil_ops(int w, int h) {
  struct fp_rng rng;
  fp_rng_seed(&rng, 4242);
  glClearStencil(3);
  glClear(GL_STENCIL_BUFFER_BIT);
  fp_ortho_pixels(w, h);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR);
  glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 40 * 3; ++i) glVertex2f(fp_rng_range(&rng, -10, (float)w + 10), fp_rng_range(&rng, -10, (float)h + 10));
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (int v = 0; v < 12; ++v) {
    glStencilFunc(GL_EQUAL, v, 0xFF);
    glColor3f((float)(v % 3) * 0.5f, (float)(v % 4) / 3.0f, (float)v / 11.0f);
    glRectf(0.0f, 0.0f, (float)w, (float)h);
  }
  glStencilFunc(GL_LESS, 11, 0xFF); /* wrapped counts (255, 254, ...) */
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(0.0f, 0.0f, (float)w, (float)h);
}

/* ---------------------------------------------------------------------------------------------- */
/* Polygon offset, polygon stipple, user clip planes. */

/* Hidden-line drawing: the filled plot pushed back with GL_POLYGON_OFFSET_FILL, its wireframe on
 * top; and a second copy with the wireframe pulled forward by GL_POLYGON_OFFSET_LINE. */
static void draw_polygon_offset(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glViewport(0, 0, w / 2, h);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  plot_quads(20, 1.0f);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(0.1f, 0.1f, 0.1f);
  plot_quads(20, 1.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glViewport(w / 2, 0, w - w / 2, h);
  plot_quads(20, 1.0f);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -2.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1.0f, 1.0f, 0.2f);
  plot_quads(20, 1.0f);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* Points of polygon mode POINT offset towards the viewer over the filled plot. */
static void draw_polygon_offset_point(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  plot_quads(16, 1.0f);
  glEnable(GL_POLYGON_OFFSET_POINT);
  glPolygonOffset(-2.0f, -4.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glColor3f(1.0f, 0.2f, 0.9f);
  plot_quads(16, 1.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* The classic halftone stipple and a checkerboard on overlapping polygons. */
static void draw_polygon_stipple(int w, int h) {
  GLubyte halftone[128], checker[128];
  for (int r = 0; r < 32; ++r)
    for (int b = 0; b < 4; ++b) {
      halftone[r * 4 + b] = (GLubyte)((r & 1) ? 0x55 : 0xAA);
      checker[r * 4 + b] = (GLubyte)(((r / 4) & 1) ? 0x0F : 0xF0);
    }
  fp_ortho_pixels(w, h);
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(halftone);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.3f, 0.1f);
  glVertex2f(10.0f, 10.0f);
  glColor3f(0.1f, 1.0f, 0.3f);
  glVertex2f(240.0f, 30.0f);
  glColor3f(0.2f, 0.3f, 1.0f);
  glVertex2f(120.0f, 245.0f);
  glEnd();
  glPolygonStipple(checker);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRectf(60.0f, 50.0f, 200.0f, 170.0f);
  glDisable(GL_POLYGON_STIPPLE);
  glColor3f(0.0f, 1.0f, 1.0f);
  glBegin(GL_LINES); /* lines are not stippled by the polygon stipple */
  glVertex2f(5.0f, 200.0f);
  glVertex2f(250.0f, 220.0f);
  glEnd();
}

/* The plot cut by two user clip planes (one set under a rotated modelview) and a line grid cut
 * by a third. */
static void draw_user_clip_planes(int w, int h) {
  static const GLdouble p0[4] = {1.0, 0.3, 0.0, 0.35};  /* object space at glClipPlane time */
  static const GLdouble p1[4] = {0.0, -1.0, 0.2, 0.6};
  static const GLdouble p2[4] = {0.0, 0.0, 1.0, -0.05};
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glClipPlane(GL_CLIP_PLANE0, p0);
  glPushMatrix();
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glClipPlane(GL_CLIP_PLANE3, p1);
  glPopMatrix();
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE3);
  plot_grid(30);
  glBegin(GL_QUADS);
  for (int j = 0; j + 1 < 30; ++j)
    for (int i = 0; i + 1 < 30; ++i) {
      static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        float x = sample(i + corner[k][0], 30), y = sample(j + corner[k][1], 30), z = fp_gaussian(x, y);
        glColor3f(z, 0.3f + 0.5f * (1.0f - z), 1.0f - z);
        glVertex3f(x, y, z);
      }
    }
  glEnd();
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE3);
  glClipPlane(GL_CLIP_PLANE0 + 7, p2);
  glEnable(GL_CLIP_PLANE0 + 7);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_POINTS);
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) glVertex3f(sample(i, 30), sample(j, 30), fp_gaussian(sample(i, 30), sample(j, 30)) + 0.02f);
  glEnd();
}

/* Stippled lines: GL_LINES (the pattern restarts per segment), a strip and a loop (it runs on),
 * repeat factors 1 to 4, widths 1 and 3, a stippled wireframe of the plot. */
static void draw_line_stipple(int w, int h) {
  static const GLushort patterns[4] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47};
  fp_ortho_pixels(w, h);
  glEnable(GL_LINE_STIPPLE);
  for (int k = 0; k < 4; ++k) {
    glLineStipple(k + 1, patterns[k]);
    glLineWidth(k == 3 ? 3.0f : 1.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 6; ++i) {
      glColor3f(1.0f, 0.25f * (float)k, 0.2f * (float)i);
      glVertex2f(6.0f + 30.0f * (float)i, 8.0f + 30.0f * (float)k);
      glColor3f(0.1f, 1.0f, 0.5f);
      glVertex2f(30.0f + 31.0f * (float)i, 30.0f + 30.0f * (float)k + 0.3f * (float)i);
    }
    glEnd();
  }
  glLineStipple(2, 0x33FF);
  glLineWidth(1.0f);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 24; ++i) {
    glColor3f(0.5f + 0.5f * sinf((float)i), 0.5f, 1.0f);
    glVertex2f(10.0f + 9.5f * (float)i, 150.0f + 25.0f * sinf(0.7f * (float)i));
  }
  glEnd();
  glLineStipple(1, 0xF0F0);
  glColor3f(1.0f, 1.0f, 0.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(20.0f, 200.0f);
  glVertex2f(236.0f, 190.0f);
  glVertex2f(200.0f, 250.0f);
  glVertex2f(40.0f, 245.0f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
}

/* Pixel rectangles: glDrawPixels of several formats and zooms (2 x 1.5, -1.5 x -2), with pixel
 * transfer scale and bias, glBitmap "text" with raster-position moves and colour changes,
 * glWindowPos, and glCopyPixels of a smooth triangle (overlapping source and destination). */
static void draw_pixel_rectangles(int w, int h) {
  static unsigned char img[24 * 18 * 4];
  static float fimg[24 * 18 * 3];
  static unsigned char glyph[16 * 2];
  struct fp_rng rng;
  fp_rng_seed(&rng, 99);
  for (int i = 0; i < 24 * 18; ++i) {
    for (int c = 0; c < 3; ++c) {
      img[i * 4 + c] = (unsigned char)(fp_rng_next(&rng) & 255u);
      fimg[i * 3 + c] = fp_rng_range(&rng, -0.1f, 1.1f);
    }
    img[i * 4 + 3] = 255;
  }
  for (int i = 0; i < 32; ++i) glyph[i] = (unsigned char)(fp_rng_next(&rng) & 255u);
  fp_ortho_pixels(w, h);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(140.0f, 140.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(250.0f, 150.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(170.0f, 250.0f);
  glEnd();
  glRasterPos2f(4.4f, 6.6f);
  glDrawPixels(24, 18, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glRasterPos2f(40.5f, 3.49f);
  glDrawPixels(24, 18, GL_RGB, GL_FLOAT, fimg);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos2i(80, 4);
  glDrawPixels(13, 11, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelZoom(2.0f, 1.5f);
  glRasterPos2i(4, 40);
  glDrawPixels(24, 18, GL_BGRA, GL_UNSIGNED_BYTE, img);
  glPixelZoom(-1.4f, -2.0f); /* no pixel centre falls exactly on a texel boundary (see docs) */
  glRasterPos2i(120, 110);
  glDrawPixels(24, 18, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelZoom(1.0f, 1.0f);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glRasterPos2i(60, 60);
  glDrawPixels(24, 18, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glColor3f(1.0f, 0.8f, 0.2f);
  glRasterPos2f(8.3f, 120.7f);
  /* The glyph is 2 bytes per row, tightly packed: unpack alignment 1 (with the default 4, GL reads
     64 bytes from the 32-byte array). */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int k = 0; k < 12; ++k) {
    glBitmap(14, 16, 1.5f, 2.0f, 9.25f, 0.5f, glyph);
    if (k == 5) glColor3f(0.2f, 1.0f, 0.9f);
  }
  glColor3f(1.0f, 1.0f, 1.0f);
  glWindowPos2i(10, 230);
  glBitmap(16, 16, 0.0f, 0.0f, 20.0f, 0.0f, glyph);
  glBitmap(16, 16, 0.0f, 0.0f, 20.0f, 0.0f, glyph);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glRasterPos2i(130, 20);
  glCopyPixels(140, 140, 110, 110, GL_COLOR);
  glRasterPos2i(150, 150);
  glCopyPixels(140, 140, 80, 80, GL_COLOR);
}

/* Smooth (antialiased) lines of widths 1 to 6 and a strip, blended with SRC_ALPHA,
 * ONE_MINUS_SRC_ALPHA over a grey background. */
static void draw_smooth_lines(int w, int h) {
  struct fp_rng rng;
  fp_rng_seed(&rng, 5150);
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  fp_ortho_pixels(w, h);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (int i = 0; i < 24; ++i) {
    glLineWidth(1.0f + (float)(i % 6));
    glBegin(GL_LINES);
    glColor3f(fp_rng_range(&rng, 0.3f, 1), fp_rng_range(&rng, 0.3f, 1), fp_rng_range(&rng, 0.3f, 1));
    glVertex2f(fp_rng_range(&rng, -10, (float)w + 10), fp_rng_range(&rng, -10, (float)h * 0.5f));
    glColor3f(fp_rng_range(&rng, 0.3f, 1), fp_rng_range(&rng, 0.3f, 1), fp_rng_range(&rng, 0.3f, 1));
    glVertex2f(fp_rng_range(&rng, -10, (float)w + 10), fp_rng_range(&rng, -10, (float)h * 0.5f));
    glEnd();
  }
  glLineWidth(1.0f);
  glBegin(GL_LINE_STRIP); /* a smooth strip across the top half */
  for (int i = 0; i <= 20; ++i) {
    glColor3f(0.9f, 0.5f + 0.02f * (float)i, 0.3f);
    glVertex2f(8.0f + 12.0f * (float)i, (float)h * 0.75f + 40.0f * sinf(0.6f * (float)i));
  }
  glEnd();
}

/* Wide aliased and smooth points (round, hard-edged in llvmpipe) of sizes 1 to 24. */
static void draw_wide_smooth_points(int w, int h) {
  struct fp_rng rng;
  fp_rng_seed(&rng, 31337);
  fp_ortho_pixels(w, h);
  for (int i = 0; i < 60; ++i) {
    if (i == 30) glEnable(GL_POINT_SMOOTH);
    glPointSize(fp_rng_range(&rng, 1.0f, 24.0f));
    glBegin(GL_POINTS);
    glColor3f(fp_rng_range(&rng, 0.2f, 1), fp_rng_range(&rng, 0.2f, 1), fp_rng_range(&rng, 0.2f, 1));
    glVertex2f(fp_rng_range(&rng, 0, (float)w), i < 30 ? fp_rng_range(&rng, 0, (float)h * 0.5f)
                                                         : fp_rng_range(&rng, (float)h * 0.5f, (float)h));
    glEnd();
  }
}

/* Point parameters: distance attenuation with size limits, points over the plot's samples. */
static void draw_point_parameters(int w, int h) {
  static const GLfloat attenuation[3] = {0.1f, 0.2f, 0.03f};
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  glPointParameterf(GL_POINT_SIZE_MIN, 1.5f);
  glPointParameterf(GL_POINT_SIZE_MAX, 11.0f);
  glPointSize(16.0f);
  glBegin(GL_POINTS);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) {
      float x = sample(i, 12), y = sample(j, 12);
      glColor3f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.8f);
      glVertex3f(x * 1.4f, y * 1.4f, fp_gaussian(x, y));
    }
  glEnd();
}

const struct fp_scene fp_scenes_fragment[] = {
  {"fig2_7a_grid", "Book Figure 2.7a: the 30x30 red sample grid, opaque, on black", "GL_LINES,depth test",
   256, 256, 24, draw_fig2_7a},
  {"fig2_7b_blended_plot", "Book Figure 2.7b: the plot with alpha 0.7 blended over the grid",
   "glBlendFunc(SRC_ALPHA,ONE_MINUS_SRC_ALPHA),depth test", 256, 256, 24, draw_fig2_7b},
  {"fig2_7c_blended_no_depth_write", "Book Figure 2.7c: Figure 2.7b with depth writes off while blending",
   "blending,glDepthMask", 256, 256, 24, draw_fig2_7c},
  {"fig2_8_blended_on_white", "Book Figure 2.8: Figure 2.7b on a white background",
   "blending,glClearColor", 256, 256, 24, draw_fig2_8},
  {"blend_additive", "60 random triangles blended with SRC_ALPHA, ONE (saturating)",
   "glBlendFunc(SRC_ALPHA,ONE)", 256, 256, 0, draw_blend_additive},
  {"blend_additive_plot", "The plot with alpha 0.4 added (SRC_ALPHA, ONE) over the grid, no depth writes",
   "glBlendFunc(SRC_ALPHA,ONE),glDepthMask", 256, 256, 24, draw_blend_additive_plot},
  {"blend_factor_matrix", "All 15x15 blend factor pairs with GL_FUNC_ADD and a blend colour",
   "glBlendFunc,glBlendColor,every factor", 256, 256, 0, draw_blend_factor_matrix},
  {"blend_equations", "The five blend equations with separate functions and equations",
   "glBlendEquationSeparate,glBlendFuncSeparate,MIN,MAX,SUBTRACT", 256, 256, 0, draw_blend_equations},
  {"alpha_test", "Eight alpha functions on an alpha ramp, references 0.3 and 0.5",
   "glAlphaFunc,GL_ALPHA_TEST", 256, 256, 0, draw_alpha_test},
  {"logic_ops", "The sixteen logic ops of a triangle over a gradient, blending ignored",
   "glLogicOp,GL_COLOR_LOGIC_OP", 256, 256, 0, draw_logic_ops},
  {"fog_linear", "Coloured plot and grid with GL_LINEAR fog", "GL_FOG,GL_LINEAR", 256, 256, 24, draw_fog_linear},
  {"fog_exp", "Coloured plot and grid with GL_EXP fog", "GL_FOG,GL_EXP", 256, 256, 24, draw_fog_exp},
  {"fog_exp2", "Coloured plot and grid with GL_EXP2 fog", "GL_FOG,GL_EXP2", 256, 256, 24, draw_fog_exp2},
  {"stencil_mask", "Plot inside a stencilled disc, grid outside (needs 8 stencil bits)",
   "GL_STENCIL_TEST,glStencilFunc,glStencilOp,glClearStencil", 256, 256, 24, draw_stencil_mask, 8},
  {"stencil_ops_separate", "Overlap counts with INCR / DECR_WRAP by facing (needs 8 stencil bits)",
   "glStencilOpSeparate,GL_INCR,GL_DECR_WRAP", 256, 256, 24, draw_stencil_ops, 8},
  {"polygon_offset", "Hidden-line plot: offset fill under its wireframe, offset lines over a fill",
   "glPolygonOffset,GL_POLYGON_OFFSET_FILL,GL_POLYGON_OFFSET_LINE", 256, 256, 24, draw_polygon_offset},
  {"polygon_offset_point", "Polygon mode POINT offset towards the viewer over the filled plot",
   "GL_POLYGON_OFFSET_POINT,glPolygonMode(GL_POINT)", 256, 256, 24, draw_polygon_offset_point},
  {"polygon_stipple", "Halftone and checkerboard polygon stipples; an unstippled line",
   "glPolygonStipple,GL_POLYGON_STIPPLE", 256, 256, 0, draw_polygon_stipple},
  {"user_clip_planes", "The plot cut by two user clip planes, points cut by a third",
   "glClipPlane,GL_CLIP_PLANE0,GL_CLIP_PLANE3,GL_CLIP_PLANE0 + 7", 256, 256, 24, draw_user_clip_planes},
  {"line_stipple", "Stippled GL_LINES, strip and loop, repeat factors 1-4, widths 1 and 3",
   "glLineStipple,GL_LINE_STIPPLE,glLineWidth", 256, 256, 0, draw_line_stipple},
  {"pixel_rectangles", "glDrawPixels formats and zooms, pixel transfer, glBitmap text, glCopyPixels",
   "glRasterPos,glWindowPos,glDrawPixels,glPixelZoom,glPixelTransfer,glBitmap,glCopyPixels", 256, 256, 0,
   draw_pixel_rectangles},
  {"smooth_lines", "Blended GL_LINE_SMOOTH lines of widths 1-6 and a smooth line strip",
   "GL_LINE_SMOOTH,glLineWidth,blending", 256, 256, 24, draw_smooth_lines},
  {"wide_smooth_points", "Aliased and GL_POINT_SMOOTH points of sizes 1 to 24",
   "glPointSize,GL_POINT_SMOOTH", 256, 256, 0, draw_wide_smooth_points},
  {"point_parameters", "Distance-attenuated points with GL_POINT_SIZE_MIN/MAX over the plot's samples",
   "glPointParameterfv,GL_POINT_DISTANCE_ATTENUATION,GL_POINT_SIZE_MIN,GL_POINT_SIZE_MAX", 256, 256, 24,
   draw_point_parameters},
  {NULL, NULL, NULL, 0, 0, 0, NULL},
};
