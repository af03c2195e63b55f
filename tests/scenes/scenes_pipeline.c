/* Scenes over the rest of the GL 1.x core: the book's height-plot geometry, clipping, culling,
 * polygon modes, depth functions, ranges and precisions, viewport, scissor, colour mask, odd sizes,
 * tiny and huge triangles, random triangle soups, matrices and GLU. No lighting, texturing, blending,
 * fog or stencil (those come with later issues). */
#include "scenes.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>

/* ---------------------------------------------------------------------------------------------- */
/* The book's Figure 2.1 / 2.2 geometry: exp(-(x^2+y^2)) on [-1,1]^2 sampled n x n, drawn as
 * (n-1) x (n-1) GL_QUADS, colour (0.3, 0.8, 0.37), unlit, perspective camera. */

/* colour_by_height: smooth colour from the height instead of the book's constant colour. */
static void heightplot_quads(int n, int colour_by_height) {
  glBegin(GL_QUADS);
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        float x = -1.0f + 2.0f * (float)(i + corner[k][0]) / (float)(n - 1);
        float y = -1.0f + 2.0f * (float)(j + corner[k][1]) / (float)(n - 1);
        float z = fp_gaussian(x, y);
        if (colour_by_height)
          glColor3f(z, 0.3f + 0.5f * (1.0f - z), 1.0f - z);
        else
          glColor3f(0.3f, 0.8f, 0.37f);
        glVertex3f(x, y, z);
      }
    }
  }
  glEnd();
}

static void draw_fig2_1(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  heightplot_quads(30, 0);
}

static void draw_fig2_2(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  heightplot_quads(10, 0);
}

static void draw_fig2_2_wire(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  heightplot_quads(10, 0);
}

static void draw_heightplot_colours(int w, int h) {
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  heightplot_quads(30, 1);
}

/* ---------------------------------------------------------------------------------------------- */
/* Clipping. Ortho volume [-1,1]^3 unless noted; smooth colours so new vertices' colours show. */

static void ortho_unit(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void tri3(const float v[3][3], const float c[3][3]) {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) {
    glColor3fv(c[i]);
    glVertex3fv(v[i]);
  }
  glEnd();
}

static const float rgb[3][3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};

static void draw_clip_plane(int axis, float sign) {
  ortho_unit();
  /* One vertex far outside the plane, two inside; plus a quad crossing the plane. */
  float v[3][3] = {{-0.7f, -0.6f, 0.1f}, {0.6f, -0.5f, -0.2f}, {0.1f, 0.7f, 0.3f}};
  v[0][axis] = sign * 2.7f;
  tri3((const float(*)[3])v, rgb);
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) {
    float p[3] = {0.0f, 0.0f, 0.0f};
    int other = axis == 0 ? 1 : 0;
    p[axis] = sign * ((k == 1 || k == 2) ? 1.6f : 0.4f);
    p[other] = (k >= 2) ? -0.2f : -0.9f;
    if (axis == 2) {
      p[0] = (k == 1 || k == 2) ? 0.9f : -0.9f;
      p[1] = (k >= 2) ? -0.2f : -0.9f;
      p[2] = sign * ((k == 1 || k == 2) ? 1.8f : 0.2f);
    }
    glColor3f(k == 0 ? 1.0f : 0.2f, k == 1 ? 1.0f : 0.3f, k >= 2 ? 1.0f : 0.1f);
    glVertex3fv(p);
  }
  glEnd();
}

static void draw_clip_left(int w, int h) { (void)w; (void)h; draw_clip_plane(0, -1.0f); }
static void draw_clip_right(int w, int h) { (void)w; (void)h; draw_clip_plane(0, 1.0f); }
static void draw_clip_bottom(int w, int h) { (void)w; (void)h; draw_clip_plane(1, -1.0f); }
static void draw_clip_top(int w, int h) { (void)w; (void)h; draw_clip_plane(1, 1.0f); }
/* Ortho z: eye z = -1 is the near plane, glOrtho negates z, so NDC z = -eye z. */
static void draw_clip_near(int w, int h) { (void)w; (void)h; draw_clip_plane(2, 1.0f); }
static void draw_clip_far(int w, int h) { (void)w; (void)h; draw_clip_plane(2, -1.0f); }

/* Perspective near-plane clipping: triangles that reach behind the eye (w < 0). */
static void draw_clip_near_perspective(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (double)w / (double)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  static const float v[3][3] = {{-2.0f, -1.5f, 2.0f}, {3.0f, -1.0f, -12.0f}, {-1.0f, 2.0f, -6.0f}};
  tri3(v, rgb);
  static const float u[3][3] = {{1.5f, 1.5f, -0.2f}, {-3.0f, -2.0f, -9.0f}, {2.5f, -1.8f, -4.0f}};
  static const float c[3][3] = {{1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f}};
  tri3(u, c);
}

/* One polygon crossing all six planes at once, in a perspective frustum. */
static void draw_clip_all(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.4, 0.4, 1.0, 12.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  (void)w; (void)h;
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_POLYGON);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-9.0f, -1.0f, 0.5f);  /* behind the near plane, left */
  glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(0.0f, -12.0f, -6.0f); /* below */
  glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(14.0f, 0.5f, -20.0f); /* right, beyond far */
  glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(2.0f, 11.0f, -8.0f);  /* above */
  glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(-6.0f, 3.0f, -2.0f);
  glEnd();
}

/* Vertices with w close to 0 (given as glVertex4f). */
static void draw_clip_small_w(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex4f(0.0004f, 0.0002f, 0.0f, 0.0005f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex4f(0.8f, -0.6f, 0.0f, 1.0f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex4f(-0.7f, -0.9f, 0.0f, 1.0f);
  glColor3f(1.0f, 1.0f, 0.0f); glVertex4f(-0.3f, 0.5f, 0.2f, 1.0f);
  glColor3f(0.0f, 1.0f, 1.0f); glVertex4f(0.5f, 0.9f, -0.2f, 1.0f);
  glColor3f(1.0f, 0.0f, 1.0f); glVertex4f(-0.001f, 0.0015f, 0.0f, -0.0001f); /* w slightly < 0 */
  glEnd();
}

/* Lines crossing the viewport edges (clipped as lines): from inside to far outside, from outside to
 * outside through the viewport, and entirely outside; widths 1, 2 and 4. */
static void draw_lines_clipped(int w, int h) {
  fp_ortho_pixels(w, h);
  static const float widths[3] = {1.0f, 2.0f, 4.0f};
  for (int k = 0; k < 3; ++k) {
    glLineWidth(widths[k]);
    glBegin(GL_LINES);
    for (int i = 0; i < 12; ++i) {
      float a = (float)i * 0.5235988f + 0.1f * (float)k;
      glColor3f(1.0f, 0.3f * (float)k, 0.0f);
      glVertex2f(128.0f + 20.0f * (float)k, 128.0f - 15.0f * (float)k);
      glColor3f(0.0f, 0.5f, 1.0f);
      glVertex2f(128.0f + 400.0f * cosf(a), 128.0f + 400.0f * sinf(a));
    }
    glColor3f(0.2f, 1.0f, 0.2f); /* outside to outside, through the viewport */
    glVertex2f(-50.0f, 30.0f + 70.0f * (float)k);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(300.0f, 60.0f + 80.0f * (float)k);
    glVertex2f(-40.0f, -10.0f); /* entirely outside */
    glVertex2f(300.0f, -5.0f);
    glEnd();
  }
}

/* Points near the viewport edges: centres just inside are drawn (partly off the buffer when large),
 * centres just outside the clip volume are discarded whatever their size. */
static void draw_points_at_edges(int w, int h) {
  fp_ortho_pixels(w, h);
  static const float sizes[4] = {1.0f, 3.0f, 6.0f, 9.0f};
  static const float offs[4] = {0.3f, -0.3f, 1.5f, -2.0f};
  for (int k = 0; k < 4; ++k) {
    glPointSize(sizes[k]);
    glBegin(GL_POINTS);
    for (int j = 0; j < 4; ++j) {
      float o = offs[j], t = 30.0f + 60.0f * (float)k + 8.0f * (float)j;
      glColor3f(1.0f, 0.25f * (float)j, 0.0f); glVertex2f(o, t);                  /* left */
      glColor3f(0.0f, 1.0f, 0.25f * (float)j); glVertex2f((float)w - o, t + 4.0f); /* right */
      glColor3f(0.25f * (float)j, 0.0f, 1.0f); glVertex2f(t, o);                  /* bottom */
      glColor3f(1.0f, 1.0f, 0.25f * (float)j); glVertex2f(t + 4.0f, (float)h - o); /* top */
    }
    glEnd();
  }
}

/* ---------------------------------------------------------------------------------------------- */
/* Culling and front face: four viewport quadrants, each with a counter-clockwise (left) and a
 * clockwise (right) triangle plus one line and one point, which are never culled. */

static void cull_pair(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.2f, 0.2f); glVertex2f(-0.9f, -0.8f);
  glColor3f(0.2f, 1.0f, 0.2f); glVertex2f(-0.1f, -0.7f);
  glColor3f(0.2f, 0.2f, 1.0f); glVertex2f(-0.5f, 0.8f);
  glColor3f(1.0f, 1.0f, 0.2f); glVertex2f(0.1f, -0.7f);
  glColor3f(0.2f, 1.0f, 1.0f); glVertex2f(0.5f, 0.8f);
  glColor3f(1.0f, 0.2f, 1.0f); glVertex2f(0.9f, -0.8f);
  glEnd();
  glBegin(GL_LINES);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.9f, 0.92f); glVertex2f(0.9f, 0.92f);
  glEnd();
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  glVertex2f(0.0f, -0.9f);
  glEnd();
}

static void draw_cull_modes(int w, int h) {
  ortho_unit();
  int hw = w / 2, hh = h / 2;
  glViewport(0, 0, hw, hh); /* no culling */
  cull_pair();
  glEnable(GL_CULL_FACE);
  glViewport(hw, 0, hw, hh); /* default: cull back faces, CCW front */
  cull_pair();
  glCullFace(GL_FRONT);
  glViewport(0, hh, hw, hh);
  cull_pair();
  glCullFace(GL_FRONT_AND_BACK);
  glViewport(hw, hh, hw, hh);
  cull_pair();
}

static void draw_front_face_cw(int w, int h) {
  ortho_unit();
  int hw = w / 2, hh = h / 2;
  glFrontFace(GL_CW);
  glViewport(0, 0, hw, hh); /* CW front, no culling */
  cull_pair();
  glEnable(GL_CULL_FACE);
  glViewport(hw, 0, hw, hh); /* CW front, cull back */
  cull_pair();
  glCullFace(GL_FRONT);
  glViewport(0, hh, hw, hh); /* CW front, cull front */
  cull_pair();
  /* Mirror by a negative scale: the winding flips in window space. */
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glViewport(hw, hh, hw, hh);
  glScalef(-1.0f, 1.0f, 1.0f);
  cull_pair();
}

/* ---------------------------------------------------------------------------------------------- */
/* Polygon modes. */

static void polymode_shapes(void) {
  glBegin(GL_TRIANGLES); /* CCW = front */
  glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-0.9f, -0.9f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(-0.1f, -0.85f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(-0.5f, -0.1f);
  glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(0.1f, -0.85f); /* CW = back */
  glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(0.5f, -0.1f);
  glColor3f(1.0f, 0.0f, 1.0f); glVertex2f(0.9f, -0.9f);
  glEnd();
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.5f, 0.0f); glVertex2f(-0.9f, 0.1f);
  glColor3f(0.5f, 1.0f, 0.0f); glVertex2f(-0.1f, 0.15f);
  glColor3f(0.0f, 0.5f, 1.0f); glVertex2f(-0.15f, 0.9f);
  glColor3f(1.0f, 0.0f, 0.5f); glVertex2f(-0.85f, 0.85f);
  glEnd();
  glBegin(GL_POLYGON); /* crosses the right edge of the viewport: clipped in line mode */
  for (int i = 0; i < 7; ++i) {
    float a = (float)i * 0.8975979f;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.5f);
    glVertex2f(0.6f + 0.55f * cosf(a), 0.5f + 0.38f * sinf(a));
  }
  glEnd();
  /* Crosses the left and bottom edges (inclusive in window space, so edges or vertices the clipper
   * creates there would be visible in line and point modes). */
  glBegin(GL_POLYGON);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-1.3f, -0.55f);
  glColor3f(0.2f, 0.9f, 0.4f); glVertex2f(-0.6f, -1.2f);
  glColor3f(0.9f, 0.2f, 0.4f); glVertex2f(-0.55f, -0.6f);
  glColor3f(0.4f, 0.2f, 0.9f); glVertex2f(-0.9f, -0.35f);
  glEnd();
}

static void draw_polygon_mode_line(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  polymode_shapes();
}

static void draw_polygon_mode_point(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(3.0f);
  polymode_shapes();
}

static void draw_polygon_mode_mixed(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  glLineWidth(2.0f);
  polymode_shapes();
  glFrontFace(GL_CW);
  glPolygonMode(GL_BACK, GL_POINT);
  glTranslatef(0.05f, 0.03f, 0.0f);
  glScalef(0.5f, 0.5f, 1.0f);
  polymode_shapes();
}

/* glEdgeFlag hides edges in line mode: a polygon with alternate hidden edges, quads of a grid
 * drawn as triangles with the inner diagonal hidden. */
static void draw_edge_flags(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_POLYGON);
  for (int i = 0; i < 8; ++i) {
    float a = (float)i * 0.7853982f;
    glEdgeFlag((i & 1) ? GL_FALSE : GL_TRUE);
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 1.0f);
    glVertex2f(-0.45f + 0.45f * cosf(a), 0.45f * sinf(a));
  }
  glEnd();
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      float x0 = 0.1f + 0.2f * (float)i, y0 = -0.8f + 0.4f * (float)j, x1 = x0 + 0.2f, y1 = y0 + 0.4f;
      glColor3f(1.0f, 0.3f * (float)i, 0.3f * (float)j);
      glEdgeFlag(GL_TRUE); glVertex2f(x0, y0);
      glEdgeFlag(GL_TRUE); glVertex2f(x1, y0);
      glEdgeFlag(GL_FALSE); glVertex2f(x1, y1);
      glEdgeFlag(GL_TRUE); glVertex2f(x1, y1);
      glEdgeFlag(GL_TRUE); glVertex2f(x0, y1);
      glEdgeFlag(GL_FALSE); glVertex2f(x0, y0);
    }
  }
  glEnd();
}

/* ---------------------------------------------------------------------------------------------- */
/* Depth functions: a first layer drawn with GL_LESS (z slanted left to right), then with the
 * function under test the same quad again in white-ish (exactly equal depths) and a second
 * triangle slanted the other way. Depth cleared to 0.75. */

static void depth_func_scene(GLenum func) {
  ortho_unit();
  glEnable(GL_DEPTH_TEST);
  glClearDepth(0.75);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_LESS);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-0.9f, -0.9f, 0.8f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(0.4f, -0.9f, -0.8f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.4f, 0.3f, -0.8f);
  glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-0.9f, 0.3f, 0.8f);
  glEnd();
  glDepthFunc(func);
  glBegin(GL_QUADS);
  glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(-0.9f, -0.9f, 0.8f);
  glColor3f(0.7f, 0.7f, 0.7f); glVertex3f(0.4f, -0.9f, -0.8f);
  glColor3f(0.5f, 0.5f, 0.5f); glVertex3f(0.4f, 0.3f, -0.8f);
  glColor3f(0.8f, 0.8f, 0.8f); glVertex3f(-0.9f, 0.3f, 0.8f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(-0.6f, -0.6f, -0.9f);
  glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(0.9f, -0.2f, 0.9f);
  glColor3f(1.0f, 0.5f, 0.0f); glVertex3f(-0.2f, 0.9f, 0.3f);
  glEnd();
}

#define FP_DEPTH_FUNC(lower, upper)                                                                       \
  static void draw_depth_##lower(int w, int h) {                                                          \
    (void)w; (void)h;                                                                                     \
    depth_func_scene(GL_##upper);                                                                         \
  }
FP_DEPTH_FUNC(never, NEVER)
FP_DEPTH_FUNC(less, LESS)
FP_DEPTH_FUNC(equal, EQUAL)
FP_DEPTH_FUNC(lequal, LEQUAL)
FP_DEPTH_FUNC(greater, GREATER)
FP_DEPTH_FUNC(notequal, NOTEQUAL)
FP_DEPTH_FUNC(gequal, GEQUAL)
FP_DEPTH_FUNC(always, ALWAYS)

/* glDepthMask(GL_FALSE): a triangle drawn without writing depth does not hide a later one. */
static void draw_depth_mask(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  static const float a[3][3] = {{-0.9f, -0.9f, -0.5f}, {0.8f, -0.7f, -0.5f}, {-0.2f, 0.8f, -0.5f}};
  tri3(a, rgb);
  glDepthMask(GL_TRUE);
  static const float b[3][3] = {{-0.8f, 0.6f, 0.5f}, {0.0f, -0.9f, 0.5f}, {0.9f, 0.7f, 0.5f}};
  static const float c[3][3] = {{1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f}};
  tri3(b, c);
  static const float d[3][3] = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.9f}, {0.0f, 0.5f, -0.9f}};
  static const float e[3][3] = {{1.0f, 1.0f, 1.0f}, {0.5f, 0.5f, 0.5f}, {0.2f, 0.2f, 0.2f}};
  tri3(d, e);
}

/* glDepthRange: objects mapped to different depth sub-ranges swap their visibility. */
static void depth_range_scene(double n1, double f1, double n2, double f2, GLenum func) {
  ortho_unit();
  glEnable(GL_DEPTH_TEST);
  if (func == GL_GREATER) {
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  glDepthFunc(func);
  glDepthRange(n1, f1);
  static const float a[3][3] = {{-0.9f, -0.9f, 0.9f}, {0.8f, -0.6f, -0.9f}, {-0.3f, 0.9f, 0.0f}};
  tri3(a, rgb);
  glDepthRange(n2, f2);
  static const float b[3][3] = {{-0.8f, 0.5f, -0.9f}, {0.1f, -0.9f, 0.9f}, {0.9f, 0.8f, -0.2f}};
  static const float c[3][3] = {{1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f}};
  tri3(b, c);
}

static void draw_depth_range(int w, int h) {
  (void)w; (void)h;
  depth_range_scene(0.2, 0.6, 0.4, 0.9, GL_LESS);
}

static void draw_depth_range_reversed(int w, int h) {
  (void)w; (void)h;
  depth_range_scene(1.0, 0.0, 0.9, 0.3, GL_GREATER);
}

/* Depth precision: two nearly coplanar planes far from the eye whose intersection pattern depends on
 * how window z is quantized (16, 24 or 32 requested bits). */
static void draw_depth_precision(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 0.1, 1000.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.2f, 0.1f);
  glVertex3f(-40.0f, -30.0f, -80.0f);
  glVertex3f(40.0f, -30.0f, -80.5f);
  glVertex3f(40.0f, 30.0f, -79.5f);
  glVertex3f(-40.0f, 30.0f, -80.0f);
  glColor3f(0.1f, 0.4f, 1.0f);
  glVertex3f(-40.0f, -30.0f, -80.3f);
  glVertex3f(40.0f, -30.0f, -79.9f);
  glVertex3f(40.0f, 30.0f, -80.1f);
  glVertex3f(-40.0f, 30.0f, -79.8f);
  glEnd();
}

/* ---------------------------------------------------------------------------------------------- */
/* Viewport and scissor. */

static void unit_content(void) {
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.2f, 0.6f); glVertex2f(-1.0f, -1.0f);
  glColor3f(0.2f, 0.6f, 0.2f); glVertex2f(1.0f, -1.0f);
  glColor3f(0.6f, 0.2f, 0.2f); glVertex2f(1.0f, 1.0f);
  glColor3f(0.6f, 0.6f, 0.2f); glVertex2f(-1.0f, 1.0f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-0.8f, -0.7f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(0.9f, -0.3f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(-0.1f, 0.95f);
  glEnd();
  glBegin(GL_LINE_LOOP);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(-0.95f, -0.95f); glVertex2f(0.95f, -0.95f); glVertex2f(0.95f, 0.95f); glVertex2f(-0.95f, 0.95f);
  glEnd();
}

/* A viewport offset partly outside the buffer and one not aligned to anything in particular. */
static void draw_viewport_offset(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glViewport(37, -20, 200, 180);
  unit_content();
  glViewport(-50, 170, 120, 120);
  unit_content();
  glViewport(190, 150, 97, 61);
  unit_content();
}

/* A 3 x 3 grid of viewports of different sizes. */
static void draw_viewport_grid(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      glViewport(5 + 85 * i, 3 + 84 * j, 40 + 20 * i, 78 - 15 * j);
      unit_content();
    }
}

/* Scissored clears (alpha 1: they count as touching) and scissored drawing. */
static void draw_scissor(int w, int h) {
  ortho_unit();
  glEnable(GL_SCISSOR_TEST);
  glScissor(20, 30, 150, 100);
  glClearColor(0.1f, 0.3f, 0.5f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(100, 90, 140, 150);
  glClearColor(0.5f, 0.3f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(30, 60, 190, 120);
  unit_content();
  glScissor(-10, 200, 60, 100); /* partly outside the buffer */
  glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glViewport(w - 60, 0, 60, 60);
  unit_content();
  (void)h;
}

/* glColorMask on the RGB channels (alpha stays writable): four triangles with different masks over
 * a grey background, and a masked clear. */
static void draw_colour_mask(int w, int h) {
  (void)w; (void)h;
  ortho_unit();
  glBegin(GL_QUADS);
  glColor3f(0.5f, 0.5f, 0.5f);
  glVertex2f(-1.0f, -1.0f); glVertex2f(1.0f, -1.0f); glVertex2f(1.0f, 0.6f); glVertex2f(-1.0f, 0.6f);
  glEnd();
  static const GLboolean masks[4][3] = {{GL_TRUE, GL_FALSE, GL_FALSE}, {GL_FALSE, GL_TRUE, GL_TRUE},
                                        {GL_FALSE, GL_FALSE, GL_TRUE}, {GL_TRUE, GL_TRUE, GL_FALSE}};
  for (int k = 0; k < 4; ++k) {
    float x = -0.95f + 0.48f * (float)k;
    glColorMask(masks[k][0], masks[k][1], masks[k][2], GL_TRUE);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.9f, 0.1f); glVertex2f(x, -0.9f);
    glColor3f(0.1f, 1.0f, 0.9f); glVertex2f(x + 0.45f, -0.8f);
    glColor3f(0.9f, 0.1f, 1.0f); glVertex2f(x + 0.2f, 0.95f);
    glEnd();
  }
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 200, 236, 40);
  glClearColor(1.0f, 0.75f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

/* ---------------------------------------------------------------------------------------------- */
/* Sizes, tiny and huge triangles, random soups. */

static void random_triangles(int w, int h, unsigned seed, int count, float min_size, float max_size,
                             int flat, int depth) {
  struct fp_rng rng;
  fp_rng_seed(&rng, seed);
  fp_ortho_pixels(w, h);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  if (depth) glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  for (int t = 0; t < count; ++t) {
    float size = fp_rng_range(&rng, min_size, max_size);
    float cx = fp_rng_range(&rng, -0.1f * (float)w, 1.1f * (float)w);
    float cy = fp_rng_range(&rng, -0.1f * (float)h, 1.1f * (float)h);
    for (int k = 0; k < 3; ++k) {
      float r = fp_rng_range(&rng, 0.0f, 1.0f), g = fp_rng_range(&rng, 0.0f, 1.0f);
      float b = fp_rng_range(&rng, 0.0f, 1.0f);
      glColor3f(r, g, b);
      glVertex3f(cx + fp_rng_range(&rng, -size, size), cy + fp_rng_range(&rng, -size, size),
                 fp_rng_range(&rng, -0.99f, 0.99f));
    }
  }
  glEnd();
}

/* The issue-2 acceptance scene: 300 random smooth-shaded triangles, random colours and depths. */
static void draw_random_triangles_300(int w, int h) { random_triangles(w, h, 300u, 300, 4.0f, 60.0f, 0, 1); }
static void draw_random_flat_500(int w, int h) { random_triangles(w, h, 500u, 500, 3.0f, 40.0f, 1, 1); }
static void draw_random_nodepth_200(int w, int h) { random_triangles(w, h, 200u, 200, 10.0f, 90.0f, 0, 0); }
static void draw_tiny_triangles(int w, int h) { random_triangles(w, h, 77u, 3000, 0.05f, 1.5f, 0, 1); }

static void draw_odd_size(int w, int h) {
  random_triangles(w, h, 317u, 120, 5.0f, 70.0f, 0, 1);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.5f * (float)w, 0.5f * (float)h);
  for (int i = 0; i <= 12; ++i) {
    float a = (float)(i % 12) * 0.5235988f;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.3f);
    glVertex2f(0.5f * (float)w + 40.0f * cosf(a), 0.5f * (float)h + 40.0f * sinf(a));
  }
  glEnd();
  glBegin(GL_LINE_LOOP);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(0.5f, 0.5f); glVertex2f((float)w - 0.5f, 0.5f);
  glVertex2f((float)w - 0.5f, (float)h - 0.5f); glVertex2f(0.5f, (float)h - 0.5f);
  glEnd();
}

/* Huge triangles: window coordinates in the tens of thousands, clipped to the viewport, and a
 * triangle just inside the 16384 viewport limit drawn through a huge viewport. */
static void draw_huge_triangles(int w, int h) {
  fp_ortho_pixels(w, h);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-30000.0f, -20000.0f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(40000.0f, 100.0f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(128.0f, 150.0f);
  glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(-5000.0f, 260.0f);
  glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(20.0f, 180.0f);
  glColor3f(1.0f, 0.0f, 1.0f); glVertex2f(9000.0f, 25000.0f);
  glEnd();
  ortho_unit();
  glViewport(-8000, -8000, 16384, 16384);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.2f, -0.3f);
  glColor3f(0.3f, 0.3f, 0.3f); glVertex2f(0.02f, -0.01f);
  glColor3f(0.6f, 0.1f, 0.9f); glVertex2f(-0.01f, 0.03f);
  glEnd();
  (void)w; (void)h;
}

/* ---------------------------------------------------------------------------------------------- */
/* Perspective-correct colour, matrices, GLU. */

static void draw_perspective_colours(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(55.0, (double)w / (double)h, 0.3, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, -1.0, 1.2, 0.0, 6.0, 0.0, 0.0, 0.0, 1.0);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 4; ++i) {
      float x0 = -4.0f + 2.0f * (float)i, y0 = 4.0f * (float)j;
      glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(x0, y0, 0.0f);
      glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(x0 + 2.0f, y0, 0.0f);
      glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(x0 + 2.0f, y0 + 4.0f, 0.0f);
      glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(x0, y0 + 4.0f, 0.0f);
    }
  glEnd();
}

static void square(float r, float g, float b) {
  glBegin(GL_QUADS);
  glColor3f(r, g, b); glVertex2f(-0.5f, -0.5f);
  glColor3f(g, b, r); glVertex2f(0.5f, -0.5f);
  glColor3f(b, r, g); glVertex2f(0.5f, 0.5f);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.5f, 0.5f);
  glEnd();
}

/* Matrix stack: push/pop, rotate, scale, translate, load/mult (also transposed). */
static void draw_matrix_stack(int w, int h) {
  (void)w; (void)h;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-4.0, 4.0, -4.0, 4.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (int i = 0; i < 8; ++i) {
    glPushMatrix();
    glRotatef(45.0f * (float)i, 0.0f, 0.0f, 1.0f);
    glTranslatef(2.5f, 0.0f, 0.0f);
    glPushMatrix();
    glRotatef(15.0f * (float)i, 0.0f, 0.0f, 1.0f);
    glScalef(1.0f + 0.1f * (float)i, 0.6f, 1.0f);
    square(0.125f * (float)i, 1.0f - 0.125f * (float)i, 0.5f);
    glPopMatrix();
    glPopMatrix();
  }
  static const GLfloat shear[16] = {1.0f, 0.0f, 0.0f, 0.0f, 0.6f, 1.0f, 0.0f, 0.0f,
                                    0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
  static const GLdouble shear_t[16] = {1.0, 0.0, 0.0, -0.3, -0.4, 1.0, 0.0, 0.2,
                                       0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0};
  glPushMatrix();
  glMultMatrixf(shear);
  glScaled(1.5, 1.5, 1.0);
  square(1.0f, 0.5f, 0.0f);
  glPopMatrix();
  glPushMatrix();
  glLoadTransposeMatrixd(shear_t);
  glMultTransposeMatrixf(shear);
  glScalef(0.6f, 0.6f, 1.0f);
  square(0.0f, 0.5f, 1.0f);
  glPopMatrix();
}

/* gluPickMatrix: zoom into a region of the height plot. */
static void draw_glu_pick(int w, int h) {
  GLint viewport[4] = {0, 0, w, h};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix(0.45 * w, 0.55 * h, 0.4 * w, 0.3 * h, viewport);
  gluPerspective(40.0, (double)w / (double)h, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(2.6, -3.2, 2.4, 0.0, 0.0, 0.25, 0.0, 0.0, 1.0);
  glEnable(GL_DEPTH_TEST);
  heightplot_quads(30, 1);
}

/* ---------------------------------------------------------------------------------------------- */

const struct fp_scene fp_scenes_pipeline[] = {
  {"fig2_1_gaussian_30x30", "Book Figure 2.1: Gaussian height plot, 30x30 samples as GL_QUADS, unlit",
   "GL_QUADS,gluPerspective,gluLookAt,depth test", 256, 256, 24, draw_fig2_1},
  {"fig2_2_gaussian_10x10", "Book Figure 2.2: Gaussian height plot, 10x10 samples as GL_QUADS, unlit",
   "GL_QUADS,gluPerspective,gluLookAt,depth test", 256, 256, 24, draw_fig2_2},
  {"fig2_2_gaussian_10x10_wire", "Figure 2.2 geometry in polygon mode GL_LINE",
   "GL_QUADS,glPolygonMode LINE,depth test", 256, 256, 24, draw_fig2_2_wire},
  {"heightplot_colour_by_height", "Gaussian 30x30 with smooth colour from the height",
   "GL_QUADS,smooth shading,perspective-correct colour,depth test", 320, 240, 24, draw_heightplot_colours},
  {"clip_left", "Triangle and quad crossing the left clip plane", "clipping,x=-w", 256, 256, 24, draw_clip_left},
  {"clip_right", "Triangle and quad crossing the right clip plane", "clipping,x=+w", 256, 256, 24, draw_clip_right},
  {"clip_bottom", "Triangle and quad crossing the bottom clip plane", "clipping,y=-w", 256, 256, 24, draw_clip_bottom},
  {"clip_top", "Triangle and quad crossing the top clip plane", "clipping,y=+w", 256, 256, 24, draw_clip_top},
  {"clip_near", "Triangle and quad crossing the near plane (ortho)", "clipping,z=-w", 256, 256, 24, draw_clip_near},
  {"clip_far", "Triangle and quad crossing the far plane (ortho)", "clipping,z=+w", 256, 256, 24, draw_clip_far},
  {"clip_near_perspective", "Triangles reaching behind the eye in perspective", "clipping,z=-w,w<0,perspective",
   256, 256, 24, draw_clip_near_perspective},
  {"clip_all_planes", "One polygon crossing all six frustum planes", "clipping,all planes,GL_POLYGON,glFrustum",
   256, 256, 24, draw_clip_all},
  {"clip_small_w", "Vertices with w close to 0 and slightly negative", "clipping,glVertex4f,w near 0",
   256, 256, 24, draw_clip_small_w},
  {"lines_clipped", "Lines of widths 1, 2, 4 crossing the viewport edges, and lines entirely outside",
   "GL_LINES,line clipping,glLineWidth", 256, 256, 24, draw_lines_clipped},
  {"points_at_edges", "Points of sizes 1-9 with centres just inside and just outside the viewport",
   "GL_POINTS,point clipping,glPointSize", 256, 256, 24, draw_points_at_edges},
  {"cull_face_modes", "No culling, cull back, cull front, cull front-and-back (lines and points stay)",
   "glCullFace,GL_CULL_FACE,glViewport", 256, 256, 24, draw_cull_modes},
  {"front_face_cw", "glFrontFace(GL_CW) with culling, and a mirroring modelview",
   "glFrontFace,glCullFace,negative scale", 256, 256, 24, draw_front_face_cw},
  {"polygon_mode_line", "Triangles, quad and clipped polygon in GL_LINE mode", "glPolygonMode LINE,clipping",
   256, 256, 24, draw_polygon_mode_line},
  {"polygon_mode_point", "Triangles, quad and clipped polygon in GL_POINT mode, point size 3",
   "glPolygonMode POINT,glPointSize", 256, 256, 24, draw_polygon_mode_point},
  {"polygon_mode_front_back", "Different modes for front and back faces, glFrontFace switch",
   "glPolygonMode FRONT/BACK,glLineWidth,glFrontFace", 256, 256, 24, draw_polygon_mode_mixed},
  {"polygon_mode_edge_flags", "glEdgeFlag hiding edges in line mode", "glEdgeFlag,glPolygonMode LINE",
   256, 256, 24, draw_edge_flags},
  {"depth_func_never", "Second layer with glDepthFunc(GL_NEVER)", "glDepthFunc NEVER,glClearDepth", 160, 120, 24, draw_depth_never},
  {"depth_func_less", "Second layer with glDepthFunc(GL_LESS)", "glDepthFunc LESS,glClearDepth", 160, 120, 24, draw_depth_less},
  {"depth_func_equal", "Second layer with glDepthFunc(GL_EQUAL)", "glDepthFunc EQUAL,glClearDepth", 160, 120, 24, draw_depth_equal},
  {"depth_func_lequal", "Second layer with glDepthFunc(GL_LEQUAL)", "glDepthFunc LEQUAL,glClearDepth", 160, 120, 24, draw_depth_lequal},
  {"depth_func_greater", "Second layer with glDepthFunc(GL_GREATER)", "glDepthFunc GREATER,glClearDepth", 160, 120, 24, draw_depth_greater},
  {"depth_func_notequal", "Second layer with glDepthFunc(GL_NOTEQUAL)", "glDepthFunc NOTEQUAL,glClearDepth", 160, 120, 24, draw_depth_notequal},
  {"depth_func_gequal", "Second layer with glDepthFunc(GL_GEQUAL)", "glDepthFunc GEQUAL,glClearDepth", 160, 120, 24, draw_depth_gequal},
  {"depth_func_always", "Second layer with glDepthFunc(GL_ALWAYS)", "glDepthFunc ALWAYS,glClearDepth", 160, 120, 24, draw_depth_always},
  {"depth_mask", "A triangle drawn with glDepthMask(GL_FALSE) hides nothing", "glDepthMask", 256, 256, 24, draw_depth_mask},
  {"depth_range", "glDepthRange sub-ranges reorder two triangles", "glDepthRange", 256, 256, 24, draw_depth_range},
  {"depth_range_reversed", "glDepthRange(1,0) with GL_GREATER and depth cleared to 0",
   "glDepthRange reversed,glDepthFunc GREATER", 256, 256, 24, draw_depth_range_reversed},
  {"depth_bits_16", "Nearly coplanar far planes, 16-bit depth buffer", "depth 16 bits,z quantization",
   256, 256, 16, draw_depth_precision},
  {"depth_bits_24", "Nearly coplanar far planes, 24-bit depth buffer", "depth 24 bits,z quantization",
   256, 256, 24, draw_depth_precision},
  {"depth_bits_32", "Nearly coplanar far planes, 32 requested depth bits", "depth 32 bits,z quantization",
   256, 256, 32, draw_depth_precision},
  {"viewport_offset", "Viewports partly outside the buffer", "glViewport,clipping", 256, 256, 24, draw_viewport_offset},
  {"viewport_grid", "A 3x3 grid of viewports of different sizes", "glViewport", 256, 256, 24, draw_viewport_grid},
  {"scissor", "Scissored clears and drawing, scissor partly outside", "glScissor,GL_SCISSOR_TEST,glClear",
   256, 256, 24, draw_scissor},
  {"colour_mask", "glColorMask on RGB channels for triangles and a clear", "glColorMask,glClear",
   256, 256, 24, draw_colour_mask},
  {"odd_size_317x233", "Random triangles, fan and border loop on a 317x233 buffer", "odd size,non-square",
   317, 233, 24, draw_odd_size},
  {"tiny_triangles", "3000 random sub-pixel to 1.5-pixel triangles", "tiny triangles,fill rule,depth test",
   256, 256, 24, draw_tiny_triangles},
  {"huge_triangles", "Triangles tens of thousands of pixels large and a 16384 viewport",
   "huge triangles,clipping,max viewport", 256, 256, 24, draw_huge_triangles},
  {"random_triangles_300", "Issue-2 acceptance: 300 random smooth triangles, random depths, depth test",
   "random soup,smooth shading,depth test", 256, 256, 24, draw_random_triangles_300},
  {"random_triangles_flat_500", "500 random flat-shaded triangles with depth test",
   "random soup,flat shading,depth test", 256, 256, 24, draw_random_flat_500},
  {"random_triangles_nodepth_200", "200 large random smooth triangles, painter's order",
   "random soup,smooth shading", 200, 300, 0, draw_random_nodepth_200},
  {"perspective_colours", "A receding floor of quads with per-vertex colours",
   "perspective-correct colour,gluLookAt", 256, 256, 24, draw_perspective_colours},
  {"matrix_stack", "Push/pop, rotate, scale, translate, load/mult matrices (also transposed)",
   "glPushMatrix,glRotate,glScale,glTranslate,glMultMatrix,glLoadTransposeMatrix,gluOrtho2D",
   256, 256, 24, draw_matrix_stack},
  {"glu_pick_matrix", "gluPickMatrix zoom into the coloured height plot", "gluPickMatrix,gluPerspective",
   256, 256, 24, draw_glu_pick},
  {NULL, NULL, NULL, 0, 0, 0, NULL},
};
