/* Every primitive type of glBegin, each in smooth and in flat shading (the flat variant shows which
 * vertex provokes the colour). Window-pixel ortho projection, no depth test. */
#include "scenes.h"

#include <GL/gl.h>
#include <math.h>

static const float fp_palette[8][3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f},
                                       {1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f},
                                       {1.0f, 0.5f, 0.0f}, {0.5f, 0.25f, 1.0f}};

static void colour(int i) { glColor3fv(fp_palette[i % 8]); }

static void setup(int w, int h, int flat) {
  fp_ortho_pixels(w, h);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
}

/* Points of sizes 1 .. 8 (including fractional sizes) at fractional and pixel-centre positions. */
static void draw_points(int w, int h, int flat) {
  static const float sizes[] = {1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 4.0f, 5.0f, 8.0f};
  setup(w, h, flat);
  for (int s = 0; s < 8; ++s) {
    glPointSize(sizes[s]);
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; ++i) {
      colour(i + s);
      float x = 12.0f + 24.0f * (float)i + 0.37f * (float)(s % 3);
      float y = 14.0f + 30.0f * (float)s + ((i & 1) ? 0.5f : 0.25f * (float)(i % 4));
      glVertex2f(x, y);
    }
    glEnd();
  }
}

/* A star of independent lines at many angles and three widths. */
static void draw_lines(int w, int h, int flat) {
  setup(w, h, flat);
  for (int wd = 0; wd < 3; ++wd) {
    glLineWidth((float)(wd + 1));
    float cx = 64.0f + 64.0f * (float)wd, cy = wd == 1 ? 180.0f : 76.0f;
    glBegin(GL_LINES);
    for (int i = 0; i < 16; ++i) {
      float a = (float)i * 0.3926991f + 0.05f;
      colour(i);
      glVertex2f(cx + 8.0f * cosf(a), cy + 8.0f * sinf(a));
      colour(i + 3);
      glVertex2f(cx + 58.0f * cosf(a), cy + 58.0f * sinf(a));
    }
    glEnd();
  }
  /* Axis-aligned lines on pixel centres and on pixel edges. */
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  colour(0); glVertex2f(2.5f, 250.5f); colour(1); glVertex2f(100.5f, 250.5f);
  colour(2); glVertex2f(2.0f, 246.0f); colour(3); glVertex2f(100.0f, 246.0f);
  colour(4); glVertex2f(250.5f, 2.5f); colour(5); glVertex2f(250.5f, 120.5f);
  colour(6); glVertex2f(246.0f, 2.0f); colour(7); glVertex2f(246.0f, 120.0f);
  glEnd();
}

/* A zigzag and a spiral as line strips. */
static void draw_line_strip(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 20; ++i) {
    colour(i);
    glVertex2f(8.0f + 12.0f * (float)i, (i & 1) ? 60.0f : 10.3f);
  }
  glEnd();
  glLineWidth(2.0f);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 60; ++i) {
    float a = (float)i * 0.25f, r = 10.0f + 1.6f * (float)i;
    colour(i);
    glVertex2f(128.0f + r * cosf(a), 160.0f + r * sinf(a));
  }
  glEnd();
}

/* Closed outlines: a star polygon and a rectangle whose corners sit on pixel centres. */
static void draw_line_loop(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 10; ++i) {
    float a = (float)i * 0.6283185f, r = (i & 1) ? 45.0f : 110.0f;
    colour(i);
    glVertex2f(128.0f + r * cosf(a), 128.0f + r * sinf(a));
  }
  glEnd();
  glBegin(GL_LINE_LOOP);
  colour(0); glVertex2f(20.5f, 20.5f);
  colour(1); glVertex2f(60.5f, 20.5f);
  colour(2); glVertex2f(60.5f, 50.5f);
  colour(3); glVertex2f(20.5f, 50.5f);
  glEnd();
  glLineWidth(3.0f);
  glBegin(GL_LINE_LOOP);
  colour(4); glVertex2f(190.0f, 15.0f);
  colour(5); glVertex2f(245.0f, 30.0f);
  colour(6); glVertex2f(200.0f, 60.0f);
  glEnd();
}

/* Independent triangles: shared edges, both windings, vertices on pixel centres and sub-pixel. */
static void draw_triangles(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_TRIANGLES);
  colour(0); glVertex2f(10.0f, 10.0f);
  colour(1); glVertex2f(120.0f, 20.0f);
  colour(2); glVertex2f(40.0f, 120.0f);
  colour(3); glVertex2f(120.0f, 20.0f); /* shares an edge with the first, opposite winding order */
  colour(4); glVertex2f(130.0f, 115.0f);
  colour(5); glVertex2f(40.0f, 120.0f);
  colour(6); glVertex2f(140.5f, 10.5f); /* on pixel centres */
  colour(7); glVertex2f(250.5f, 10.5f);
  colour(0); glVertex2f(140.5f, 120.5f);
  colour(1); glVertex2f(20.3f, 240.7f); /* clockwise */
  colour(2); glVertex2f(240.9f, 230.1f);
  colour(3); glVertex2f(130.2f, 135.6f);
  colour(4); glVertex2f(200.0f, 100.0f); /* thin sliver */
  colour(5); glVertex2f(250.0f, 140.0f);
  colour(6); glVertex2f(201.0f, 101.5f);
  glEnd();
}

/* A zigzag strip band and a strip wound around a ring. */
static void draw_triangle_strip(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 14; ++i) {
    colour(i);
    glVertex2f(6.0f + 18.0f * (float)i, (i & 1) ? 70.0f : 20.0f + 0.5f * (float)i);
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 24; ++i) {
    float a = (float)i * 0.2617994f;
    colour(i);
    glVertex2f(128.0f + 40.0f * cosf(a), 170.0f + 40.0f * sinf(a));
    colour(i + 4);
    glVertex2f(128.0f + 75.0f * cosf(a), 170.0f + 75.0f * sinf(a));
  }
  glEnd();
}

/* A full disc as a fan (many shared edges around one centre) and a partial fan. */
static void draw_triangle_fan(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(100.3f, 120.6f);
  for (int i = 0; i <= 32; ++i) {
    float a = (float)(i % 32) * 0.19634954f;
    colour(i);
    glVertex2f(100.3f + 90.0f * cosf(a), 120.6f + 90.0f * sinf(a));
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  colour(2); glVertex2f(230.0f, 230.0f);
  colour(3); glVertex2f(250.0f, 150.0f);
  colour(4); glVertex2f(240.0f, 190.0f);
  colour(5); glVertex2f(200.0f, 245.0f);
  colour(6); glVertex2f(160.0f, 250.0f);
  glEnd();
}

/* Independent quads: squares, a skewed quad, a concave-looking colour layout, an adjacent pair. */
static void draw_quads(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_QUADS);
  colour(0); glVertex2f(10.0f, 10.0f);
  colour(1); glVertex2f(110.0f, 10.0f);
  colour(2); glVertex2f(110.0f, 110.0f);
  colour(3); glVertex2f(10.0f, 110.0f);
  colour(4); glVertex2f(130.0f, 20.0f); /* skewed */
  colour(5); glVertex2f(245.0f, 5.0f);
  colour(6); glVertex2f(230.0f, 120.0f);
  colour(7); glVertex2f(150.0f, 100.0f);
  colour(0); glVertex2f(20.5f, 130.5f); /* two quads sharing an edge */
  colour(2); glVertex2f(120.5f, 140.5f);
  colour(4); glVertex2f(110.5f, 240.5f);
  colour(6); glVertex2f(15.5f, 235.5f);
  colour(1); glVertex2f(120.5f, 140.5f);
  colour(3); glVertex2f(240.5f, 135.5f);
  colour(5); glVertex2f(245.5f, 250.5f);
  colour(7); glVertex2f(110.5f, 240.5f);
  glEnd();
}

/* A quad strip band bent along a sine wave. */
static void draw_quad_strip(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 12; ++i) {
    float x = 8.0f + 20.0f * (float)i, y = 128.0f + 60.0f * sinf((float)i * 0.5f);
    colour(i);
    glVertex2f(x, y - 30.0f);
    colour(i + 5);
    glVertex2f(x + 3.0f, y + 30.0f);
  }
  glEnd();
}

/* Convex polygons: a hexagon, a pentagon and a triangle given as a polygon. */
static void draw_polygon(int w, int h, int flat) {
  setup(w, h, flat);
  glBegin(GL_POLYGON);
  for (int i = 0; i < 6; ++i) {
    float a = (float)i * 1.0471976f + 0.2f;
    colour(i);
    glVertex2f(80.0f + 70.0f * cosf(a), 90.0f + 70.0f * sinf(a));
  }
  glEnd();
  glBegin(GL_POLYGON);
  for (int i = 0; i < 5; ++i) {
    float a = (float)i * 1.2566371f;
    colour(i + 3);
    glVertex2f(190.0f + 55.0f * cosf(a), 180.0f + 55.0f * sinf(a));
  }
  glEnd();
  glBegin(GL_POLYGON);
  colour(7); glVertex2f(160.0f, 10.0f);
  colour(1); glVertex2f(250.0f, 40.0f);
  colour(2); glVertex2f(180.0f, 80.0f);
  glEnd();
}

#define FP_PRIM(fn, name, what, feat)                                                                     \
  static void fn##_smooth(int w, int h) { fn(w, h, 0); }                                                  \
  static void fn##_flat(int w, int h) { fn(w, h, 1); }
FP_PRIM(draw_points, points, "", "")
FP_PRIM(draw_lines, lines, "", "")
FP_PRIM(draw_line_strip, line_strip, "", "")
FP_PRIM(draw_line_loop, line_loop, "", "")
FP_PRIM(draw_triangles, triangles, "", "")
FP_PRIM(draw_triangle_strip, triangle_strip, "", "")
FP_PRIM(draw_triangle_fan, triangle_fan, "", "")
FP_PRIM(draw_quads, quads, "", "")
FP_PRIM(draw_quad_strip, quad_strip, "", "")
FP_PRIM(draw_polygon, polygon, "", "")

#define FP_ENTRY(stem, fn, what, feat)                                                                    \
  {"prim_" stem "_smooth", what ", smooth shading", "GL_" feat ",smooth shading", 256, 256, 24, fn##_smooth}, \
  {"prim_" stem "_flat", what ", flat shading", "GL_" feat ",flat shading,provoking vertex", 256, 256, 24, fn##_flat}

const struct fp_scene fp_scenes_primitives[] = {
  FP_ENTRY("points", draw_points, "GL_POINTS of sizes 1 to 8 at fractional positions", "POINTS,glPointSize"),
  FP_ENTRY("lines", draw_lines, "GL_LINES star at 16 angles, widths 1-3, axis-aligned lines", "LINES,glLineWidth"),
  FP_ENTRY("line_strip", draw_line_strip, "GL_LINE_STRIP zigzag and width-2 spiral", "LINE_STRIP"),
  FP_ENTRY("line_loop", draw_line_loop, "GL_LINE_LOOP star, pixel-centre rectangle, width-3 triangle", "LINE_LOOP"),
  FP_ENTRY("triangles", draw_triangles, "GL_TRIANGLES with shared edges, both windings, a sliver", "TRIANGLES,fill rule"),
  FP_ENTRY("triangle_strip", draw_triangle_strip, "GL_TRIANGLE_STRIP band and ring", "TRIANGLE_STRIP"),
  FP_ENTRY("triangle_fan", draw_triangle_fan, "GL_TRIANGLE_FAN disc of 32 triangles and a partial fan", "TRIANGLE_FAN,shared edges"),
  FP_ENTRY("quads", draw_quads, "GL_QUADS: square, skewed quad, two adjacent quads", "QUADS,quad split"),
  FP_ENTRY("quad_strip", draw_quad_strip, "GL_QUAD_STRIP band along a sine wave", "QUAD_STRIP,quad split"),
  FP_ENTRY("polygon", draw_polygon, "GL_POLYGON hexagon, pentagon and triangle", "POLYGON"),
  {NULL, NULL, NULL, 0, 0, 0, NULL},
};
