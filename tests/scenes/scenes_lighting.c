/* Lighting scenes (issue 4): the book's lit Figures 2.1, 2.2 and 2.5, and every term of the GL 1.5
 * lighting equation: point light with attenuation, spot, two-sided, local viewer, all 8 lights,
 * colour material modes, separate specular, normalize vs rescale, per-vertex materials, shininess,
 * flat-shaded lighting. All colours are drawn with alpha 1 (diffuse alpha 1), as scenes.h asks. */
#include "scenes.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>

static void light4(GLenum light, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  glLightfv(light, pname, v);
}

static void material4(GLenum face, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  glMaterialfv(face, pname, v);
}

static void perspective_camera(int w, int h, double ex, double ey, double ez) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(ex, ey, ez, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

/* ---------------------------------------------------------------------------------------------- */
/* The book's height plot, lit (chapter 2, section 2.3): f(x, y) = exp(-(x^2 + y^2)) on [-1, 1]^2,
 * n x n samples, quads, the plot colour (0.3, 0.8, 0.37) given with glColor3f, which with
 * GL_COLOR_MATERIAL (default GL_AMBIENT_AND_DIFFUSE) sets the material as the book says; GL_LIGHT0
 * with explicit ambient/diffuse/specular intensities and a directional position set after the
 * camera; the sample domain framed in red under the plot. Same camera as scenes_pipeline.c. */

static void book_light(void) {
  light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
  light4(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
  light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  light4(GL_LIGHT0, GL_POSITION, 1.0f, -1.5f, 2.0f, 0.0f); /* directional, world coordinates */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
}

static void book_frame(void) {
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 0.0f, 0.0f);
  glBegin(GL_LINE_LOOP);
  glVertex3f(-1.0f, -1.0f, 0.0f);
  glVertex3f(1.0f, -1.0f, 0.0f);
  glVertex3f(1.0f, 1.0f, 0.0f);
  glVertex3f(-1.0f, 1.0f, 0.0f);
  glEnd();
  glEnable(GL_LIGHTING);
}

/* smooth: analytic vertex normals (equation 2.6, sign corrected); otherwise one normal per quad, from the cross
 * product of its diagonals (the flat-shaded figures). */
static void book_plot(int n, int smooth) {
  static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  glColor3f(0.3f, 0.8f, 0.37f);
  glBegin(GL_QUADS);
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      float p[4][3];
      for (int k = 0; k < 4; ++k) {
        p[k][0] = -1.0f + 2.0f * (float)(i + corner[k][0]) / (float)(n - 1);
        p[k][1] = -1.0f + 2.0f * (float)(j + corner[k][1]) / (float)(n - 1);
        p[k][2] = fp_gaussian(p[k][0], p[k][1]);
      }
      if (!smooth) {
        const float a[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
        const float b[3] = {p[3][0] - p[1][0], p[3][1] - p[1][1], p[3][2] - p[1][2]};
        const float c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        const float len = sqrtf(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        glNormal3f(c[0] / len, c[1] / len, c[2] / len);
      }
      for (int k = 0; k < 4; ++k) {
        if (smooth) {
          const float f = p[k][2];
          /* (-df/dx, -df/dy, 1) = (2xf, 2yf, 1). The chapter prints (-2xf, -2yf, 1), which has the
           * x and y signs flipped (it leans towards the peak); its Figure 2.5 is lit as with this one. */
          const float v[3] = {2.0f * p[k][0] * f, 2.0f * p[k][1] * f, 1.0f};
          const float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          glNormal3f(v[0] / len, v[1] / len, v[2] / len);
        }
        glVertex3fv(p[k]);
      }
    }
  }
  glEnd();
}

static void draw_book_figure(int w, int h, int n, int smooth) {
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
  book_light();
  book_frame();
  book_plot(n, smooth);
}

static void draw_fig2_1_lit(int w, int h) { draw_book_figure(w, h, 30, 0); }
static void draw_fig2_2_lit(int w, int h) { draw_book_figure(w, h, 10, 0); }
static void draw_fig2_5_gouraud(int w, int h) { draw_book_figure(w, h, 30, 1); }

/* ---------------------------------------------------------------------------------------------- */
/* Shared geometry. */

/* A lat-long sphere of radius r at (cx, cy, cz), unit normals, triangle strips (or quad strips, whose
 * diagonals differ; light_quad_strips covers those). */
static GLenum g_sphere_mode = GL_TRIANGLE_STRIP; /* light_quad_strips switches to GL_QUAD_STRIP */

static void sphere(float cx, float cy, float cz, float r, int slices, int stacks) {
  const float pi = 3.14159265358979f;
  for (int j = 0; j < stacks; ++j) {
    const float t0 = pi * (float)j / (float)stacks - 0.5f * pi;
    const float t1 = pi * (float)(j + 1) / (float)stacks - 0.5f * pi;
    glBegin(g_sphere_mode);
    for (int i = 0; i <= slices; ++i) {
      const float a = 2.0f * pi * (float)i / (float)slices;
      const float n1[3] = {cosf(t1) * cosf(a), sinf(t1), cosf(t1) * sinf(a)};
      const float n0[3] = {cosf(t0) * cosf(a), sinf(t0), cosf(t0) * sinf(a)};
      glNormal3fv(n1);
      glVertex3f(cx + r * n1[0], cy + r * n1[1], cz + r * n1[2]);
      glNormal3fv(n0);
      glVertex3f(cx + r * n0[0], cy + r * n0[1], cz + r * n0[2]);
    }
    glEnd();
  }
}

/* The plane z = 0 over [-s, s]^2, n x n cells as triangle strips, normal +z. */
static void floor_grid(float s, int n) {
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (int j = 0; j < n; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= n; ++i) {
      const float x = -s + 2.0f * s * (float)i / (float)n;
      glVertex3f(x, -s + 2.0f * s * (float)(j + 1) / (float)n, 0.0f);
      glVertex3f(x, -s + 2.0f * s * (float)j / (float)n, 0.0f);
    }
    glEnd();
  }
}

static void floor_camera(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)h, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, -2.2, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
}

/* ---------------------------------------------------------------------------------------------- */

/* A positional light just above a floor: constant, linear and quadratic attenuation. */
static void draw_point_attenuation(int w, int h) {
  floor_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.2f, 0.4f, 1.0f);
  light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
  light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.4f);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.8f);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.5f);
  material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.4f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  floor_grid(1.2f, 24);
  sphere(-0.5f, 0.4f, 0.25f, 0.25f, 20, 12);
}

/* Spot lights on a floor: a narrow one with a high exponent, a wide one with exponent 0, and two
 * directional spots (one lighting, one turned away). */
static void draw_spot(int w, int h) {
  floor_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.0f, 1.2f, 1.0f);
  light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.2f, -1.0f, 0.0f);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 12.0f);
  light4(GL_LIGHT1, GL_POSITION, 0.6f, 0.3f, 0.8f, 1.0f);
  light4(GL_LIGHT1, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
  light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.4f, 1.0f, 1.0f);
  light4(GL_LIGHT1, GL_SPECULAR, 0.2f, 0.4f, 1.0f, 1.0f);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f);
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0.0f);
  /* A directional light is never attenuated but its spot still applies (the spot axis 30 degrees
   * off the light direction: factor cos(30)^4); a second one points its cone away: no light. */
  glEnable(GL_LIGHT2);
  glEnable(GL_LIGHT3);
  light4(GL_LIGHT2, GL_POSITION, 0.0f, -1.0f, 1.0f, 0.0f);
  light4(GL_LIGHT2, GL_SPOT_DIRECTION, 0.0f, 0.9659258f, -0.2588190f, 0.0f);
  light4(GL_LIGHT2, GL_DIFFUSE, 0.3f, 0.1f, 0.0f, 1.0f);
  light4(GL_LIGHT2, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 50.0f);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 4.0f);
  light4(GL_LIGHT3, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
  light4(GL_LIGHT3, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
  glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 20.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
  floor_grid(1.2f, 32);
}

/* An open half cylinder seen from above at an angle: its inside shows back faces. Two-sided
 * lighting with a different back material: the outside (front faces) green, the inside red. */
static void draw_two_sided(int w, int h) {
  perspective_camera(w, h, 0.6, 1.6, 2.6);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.0f, 0.8f, 0.0f);
  light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
  material4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.7f, 0.3f, 1.0f);
  material4(GL_BACK, GL_DIFFUSE, 0.8f, 0.3f, 0.2f, 1.0f);
  material4(GL_BACK, GL_AMBIENT, 0.4f, 0.1f, 0.1f, 1.0f);
  material4(GL_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.3f, 1.0f);
  glMaterialf(GL_BACK, GL_SHININESS, 30.0f);
  const float pi = 3.14159265358979f;
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 24; ++i) {
    const float a = pi * (float)i / 24.0f; /* 0 .. pi: the lower half of a cylinder along x */
    const float ny = -sinf(a), nz = cosf(a);
    glNormal3f(0.0f, ny, nz); /* outward */
    glVertex3f(1.0f, 0.6f * ny, 0.6f * nz); /* counter-clockwise seen from outside */
    glVertex3f(-1.0f, 0.6f * ny, 0.6f * nz);
  }
  glEnd();
}

/* Shiny spheres in a row, infinite viewer on the left image half and local viewer on the right. */
static void draw_local_viewer(int w, int h) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  material4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.8f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  for (int half = 0; half < 2; ++half) {
    glViewport(half * w / 2, 0, w / 2, h);
    perspective_camera(w / 2, h, 0.0, 0.0, 4.0);
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.8f, 1.0f, 0.0f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, half);
    for (int k = 0; k < 3; ++k) sphere(0.0f, -1.1f + 1.1f * (float)k, 0.0f, 0.5f, 24, 16);
  }
}

/* All eight lights, mixed directional and positional, different colours, on spheres and a floor. */
static void draw_eight_lights(int w, int h) {
  floor_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  static const float colour[8][3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.2f}, {0.2f, 0.2f, 1}, {1, 1, 0.2f},
                                     {1, 0.2f, 1},    {0.2f, 1, 1},    {0.6f, 0.6f, 0.6f}, {1, 0.6f, 0.2f}};
  for (int i = 0; i < 8; ++i) {
    const GLenum l = GL_LIGHT0 + (GLenum)i;
    const float a = 6.2831853f * (float)i / 8.0f;
    glEnable(l);
    light4(l, GL_DIFFUSE, 0.5f * colour[i][0], 0.5f * colour[i][1], 0.5f * colour[i][2], 1.0f);
    light4(l, GL_SPECULAR, colour[i][0], colour[i][1], colour[i][2], 1.0f);
    light4(l, GL_AMBIENT, 0.03f, 0.03f, 0.03f, 1.0f);
    light4(l, GL_POSITION, 1.1f * cosf(a), 1.1f * sinf(a), 0.5f + 0.1f * (float)i, (i % 2) ? 1.0f : 0.0f);
    if (i % 2) glLightf(l, GL_QUADRATIC_ATTENUATION, 0.5f);
  }
  material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
  floor_grid(1.2f, 20);
  sphere(-0.45f, 0.0f, 0.3f, 0.3f, 20, 12);
  sphere(0.45f, 0.2f, 0.3f, 0.3f, 20, 12);
}

/* Five strips, one per glColorMaterial mode, with per-vertex colours that vary along each strip. */
static void draw_colour_material(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  (void)w;
  (void)h;
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.5f, 1.0f, 0.0f);
  light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
  static const GLenum modes[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
  glEnable(GL_COLOR_MATERIAL);
  for (int m = 0; m < 5; ++m) {
    glColorMaterial(GL_FRONT, modes[m]);
    const float y0 = -0.95f + 0.39f * (float)m, y1 = y0 + 0.33f;
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 16; ++i) {
      const float t = (float)i / 16.0f;
      const float x = -0.95f + 1.9f * t;
      /* a bent normal so that the diffuse and specular terms vary along the strip */
      const float nx = 0.9f * (t - 0.5f);
      glNormal3f(nx, 0.0f, 1.0f);
      glColor3f(t, 0.5f * (1.0f - t) + 0.2f, 1.0f - t);
      glVertex3f(x, y1, 0.0f);
      glVertex3f(x, y0, 0.0f);
    }
    glEnd();
  }
  /* back to the defaults so that the material keeps the last tracked colour */
  glDisable(GL_COLOR_MATERIAL);
}

/* Separate specular colour: coloured spheres, the highlight added after (here: without) texturing. */
static void draw_separate_specular(int w, int h) {
  perspective_camera(w, h, 0.0, 0.0, 4.0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.7f, 1.0f, 0.0f);
  material4(GL_FRONT, GL_AMBIENT, 0.1f, 0.0f, 0.0f, 1.0f);
  material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.1f, 0.1f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  sphere(-0.7f, 0.0f, 0.0f, 0.6f, 28, 18);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  sphere(0.7f, 0.0f, 0.0f, 0.6f, 28, 18);
}

/* Separate specular on a textured sphere (GL_MODULATE with a luminance checkerboard): with the
 * secondary colour the highlight is added after texturing and stays white over dark squares (left);
 * with a single colour it is modulated by the texture (right). */
static void textured_sphere(float cx) {
  const float pi = 3.14159265f;
  for (int j = 0; j < 16; ++j) {
    const float t0 = pi * (float)j / 16.0f - 0.5f * pi, t1 = pi * (float)(j + 1) / 16.0f - 0.5f * pi;
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 24; ++i) {
      const float a = 2.0f * pi * (float)i / 24.0f;
      glNormal3f(cosf(t1) * cosf(a), sinf(t1), cosf(t1) * sinf(a));
      glTexCoord2f((float)i / 12.0f, (float)(j + 1) / 8.0f);
      glVertex3f(cx + 0.6f * cosf(t1) * cosf(a), 0.6f * sinf(t1), 0.6f * cosf(t1) * sinf(a));
      glNormal3f(cosf(t0) * cosf(a), sinf(t0), cosf(t0) * sinf(a));
      glTexCoord2f((float)i / 12.0f, (float)j / 8.0f);
      glVertex3f(cx + 0.6f * cosf(t0) * cosf(a), 0.6f * sinf(t0), 0.6f * cosf(t0) * sinf(a));
    }
    glEnd();
  }
}

static void draw_separate_specular_textured(int w, int h) {
  perspective_camera(w, h, 0.0, 0.0, 4.0);
  glEnable(GL_DEPTH_TEST);
  unsigned char tex[8 * 8];
  for (int i = 0; i < 64; ++i) tex[i] = ((i / 8 + i % 8) & 1) ? 255 : 60;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.7f, 1.0f, 0.0f);
  material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.3f, 0.2f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  textured_sphere(-0.7f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  textured_sphere(0.7f);
}

/* A scaled modelview: unit-length normals become too long or short. Left: uniform scale with
 * GL_RESCALE_NORMAL; middle: non-uniform scale with GL_NORMALIZE; right: uniform scale, neither
 * (the too-long normals over-brighten, as the spec says they must). */
static void draw_normalize_rescale(int w, int h) {
  perspective_camera(w, h, 0.0, 0.0, 5.0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.6f, 1.0f, 0.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
  glPushMatrix();
  glTranslatef(-1.5f, 0.0f, 0.0f);
  glScalef(0.5f, 0.5f, 0.5f);
  glEnable(GL_RESCALE_NORMAL);
  sphere(0.0f, 0.0f, 0.0f, 1.2f, 24, 16);
  glDisable(GL_RESCALE_NORMAL);
  glPopMatrix();
  glPushMatrix();
  glScalef(0.4f, 0.9f, 0.6f);
  glEnable(GL_NORMALIZE);
  sphere(0.0f, 0.0f, 0.0f, 1.2f, 24, 16);
  glDisable(GL_NORMALIZE);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.5f, 0.0f, 0.0f);
  glScalef(0.7f, 0.7f, 0.7f);
  sphere(0.0f, 0.0f, 0.0f, 0.9f, 24, 16);
  glPopMatrix();
}

/* glMaterial between glBegin and glEnd: the diffuse and emission change from vertex to vertex in a
 * fan and in a long strip (long enough to span vertex batches). */
static void draw_per_vertex_material(int w, int h) {
  perspective_camera(w, h, 0.0, 0.0, 3.0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.3f, 1.0f, 0.0f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLE_FAN);
  material4(GL_FRONT, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
  glVertex3f(-0.5f, 0.3f, 0.0f);
  for (int i = 0; i <= 12; ++i) {
    const float a = 6.2831853f * (float)i / 12.0f;
    material4(GL_FRONT, GL_DIFFUSE, 0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.3f, 1.0f);
    glVertex3f(-0.5f + 0.6f * cosf(a), 0.3f + 0.6f * sinf(a), 0.0f);
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 5000; ++i) {
    const float t = (float)(i / 2) / 2500.0f;
    if (i % 2 == 0) material4(GL_FRONT, GL_EMISSION, 0.4f * t, 0.0f, 0.4f * (1.0f - t), 1.0f);
    glNormal3f(0.6f * (t - 0.5f), 0.0f, 1.0f);
    glVertex3f(-1.0f + 2.0f * t, (i % 2) ? -0.9f : -0.5f, 0.0f);
  }
  glEnd();
  /* After glEnd the last material stays current: this triangle uses it. */
  glBegin(GL_TRIANGLES);
  glVertex3f(0.5f, 0.0f, 0.0f);
  glVertex3f(0.9f, 0.0f, 0.0f);
  glVertex3f(0.7f, 0.6f, 0.0f);
  glEnd();
}

/* Shininess 0, 5, 30 and 128 on four spheres, under a white light and a positional coloured one. */
static void draw_shininess(int w, int h) {
  perspective_camera(w, h, 0.0, 0.0, 5.0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.6f, 1.0f, 0.0f);
  light4(GL_LIGHT1, GL_POSITION, -2.0f, -1.0f, 2.0f, 1.0f);
  light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.2f, 0.0f, 1.0f);
  light4(GL_LIGHT1, GL_SPECULAR, 0.9f, 0.6f, 0.1f, 1.0f);
  material4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.5f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
  static const float shininess[4] = {0.0f, 5.0f, 30.0f, 128.0f};
  for (int k = 0; k < 4; ++k) {
    glMaterialf(GL_FRONT, GL_SHININESS, shininess[k]);
    sphere(-1.5f + 1.0f * (float)k, 0.0f, 0.0f, 0.45f, 24, 16);
  }
}

/* Flat-shaded lit triangles with per-vertex normals: each takes its provoking (last) vertex's lit
 * colour; plus emission and the light-model ambient. */
static void draw_flat_lit(int w, int h) {
  perspective_camera(w, h, 0.0, 0.0, 4.0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 1.0f, 1.0f);
  {
    const GLfloat amb[4] = {0.1f, 0.15f, 0.3f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  }
  material4(GL_FRONT, GL_EMISSION, 0.1f, 0.05f, 0.0f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
  sphere(0.0f, 0.0f, 0.0f, 1.2f, 16, 10);
}

/* Lighting under an oblique modelview with a positional light: normals by the inverse transpose
 * of a sheared/rotated matrix with GL_NORMALIZE; lines and points are lit too. */
static void draw_lit_lines_points(int w, int h) {
  perspective_camera(w, h, 1.0, 1.5, 3.5);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  light4(GL_LIGHT0, GL_POSITION, 1.0f, 2.0f, 1.0f, 1.0f);
  light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
  {
    const GLfloat shear[16] = {1.0f, 0.0f, 0.0f, 0.0f, 0.4f, 1.0f, 0.0f, 0.0f, 0.0f, 0.3f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
    glMultMatrixf(shear);
  }
  sphere(0.0f, 0.0f, 0.0f, 0.8f, 20, 12);
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  for (int i = 0; i < 12; ++i) {
    const float a = 6.2831853f * (float)i / 12.0f;
    glNormal3f(cosf(a), 0.0f, sinf(a));
    glVertex3f(1.0f * cosf(a), -0.9f, 1.0f * sinf(a));
    glVertex3f(1.3f * cosf(a), 0.9f, 1.3f * sinf(a));
  }
  glEnd();
  glPointSize(4.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 16; ++i) {
    const float a = 6.2831853f * (float)i / 16.0f;
    glNormal3f(cosf(a), 1.0f, sinf(a));
    glVertex3f(1.5f * cosf(a), 1.0f, 1.5f * sinf(a));
  }
  glEnd();
}

/* Lit spheres as GL_QUAD_STRIP (llvmpipe's quad diagonal matters: lit colours are far from
 * bilinear across a quad), smooth and flat, with a positional light and a sharp highlight. */
static void draw_quad_strips(int w, int h) {
  perspective_camera(w, h, 0.0, 0.0, 4.0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.5f, 2.0f, 1.0f);
  material4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.5f, 0.2f, 1.0f);
  material4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
  g_sphere_mode = GL_QUAD_STRIP;
  sphere(-0.7f, 0.0f, 0.0f, 0.6f, 16, 10);
  glShadeModel(GL_FLAT);
  sphere(0.7f, 0.0f, 0.0f, 0.6f, 16, 10);
  g_sphere_mode = GL_TRIANGLE_STRIP;
}

/* Everything at once, at random (fixed seed): 300 triangles with random positions and per-vertex
 * normals, three random lights (directional or positional, some spots, some attenuated), random
 * front and back materials, two-sided lighting, a local viewer and separate specular. */
static void random_lit_soup(unsigned int seed) {
  struct fp_rng rng;
  fp_rng_seed(&rng, seed);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 1.0, 0.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.3, 0.4, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  for (int i = 0; i < 3; ++i) {
    const GLenum l = GL_LIGHT0 + (GLenum)i;
    glEnable(l);
    const float w = (i == 0) ? 0.0f : 1.0f;
    light4(l, GL_POSITION, fp_rng_range(&rng, -2, 2), fp_rng_range(&rng, -2, 2), fp_rng_range(&rng, 0.5f, 2.5f), w);
    light4(l, GL_AMBIENT, fp_rng_range(&rng, 0, 0.2f), fp_rng_range(&rng, 0, 0.2f), fp_rng_range(&rng, 0, 0.2f), 1);
    light4(l, GL_DIFFUSE, fp_rng_range(&rng, 0, 0.8f), fp_rng_range(&rng, 0, 0.8f), fp_rng_range(&rng, 0, 0.8f), 1);
    light4(l, GL_SPECULAR, fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), 1);
    if (i == 1) {
      light4(l, GL_SPOT_DIRECTION, fp_rng_range(&rng, -0.3f, 0.3f), fp_rng_range(&rng, -0.3f, 0.3f), -1.0f, 0);
      glLightf(l, GL_SPOT_CUTOFF, fp_rng_range(&rng, 20, 70));
      glLightf(l, GL_SPOT_EXPONENT, fp_rng_range(&rng, 0, 20));
    }
    if (i == 2) {
      glLightf(l, GL_CONSTANT_ATTENUATION, fp_rng_range(&rng, 0.2f, 1));
      glLightf(l, GL_LINEAR_ATTENUATION, fp_rng_range(&rng, 0, 0.5f));
      glLightf(l, GL_QUADRATIC_ATTENUATION, fp_rng_range(&rng, 0, 0.5f));
    }
  }
  for (int f = 0; f < 2; ++f) {
    const GLenum face = f ? GL_BACK : GL_FRONT;
    material4(face, GL_AMBIENT, fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), 1);
    material4(face, GL_DIFFUSE, fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), 1);
    material4(face, GL_SPECULAR, fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), fp_rng_range(&rng, 0, 1), 1);
    material4(face, GL_EMISSION, fp_rng_range(&rng, 0, 0.2f), fp_rng_range(&rng, 0, 0.2f), fp_rng_range(&rng, 0, 0.2f), 1);
    glMaterialf(face, GL_SHININESS, fp_rng_range(&rng, 0, 100));
  }
  glBegin(GL_TRIANGLES);
  for (int t = 0; t < 300; ++t) {
    const float cx = fp_rng_range(&rng, -1, 1), cy = fp_rng_range(&rng, -1, 1), cz = fp_rng_range(&rng, -1, 1);
    for (int k = 0; k < 3; ++k) {
      glNormal3f(fp_rng_range(&rng, -1, 1), fp_rng_range(&rng, -1, 1), fp_rng_range(&rng, -1, 1));
      glVertex3f(cx + fp_rng_range(&rng, -0.3f, 0.3f), cy + fp_rng_range(&rng, -0.3f, 0.3f),
                 cz + fp_rng_range(&rng, -0.3f, 0.3f));
    }
  }
  glEnd();
}

static void draw_random_lit(int w, int h) {
  (void)w;
  (void)h;
  glEnable(GL_NORMALIZE);
  random_lit_soup(4u);
}

const struct fp_scene fp_scenes_lighting[] = {
  {"light_fig2_1", "Book Figure 2.1 lit: 30x30 Gaussian height plot, flat shading, GL_LIGHT0, colour material",
   "lighting,GL_FLAT,glColorMaterial,directional light", 256, 192, 24, draw_fig2_1_lit},
  {"light_fig2_2", "Book Figure 2.2 lit: 10x10 Gaussian height plot, flat shading",
   "lighting,GL_FLAT,glColorMaterial,directional light", 256, 192, 24, draw_fig2_2_lit},
  {"light_fig2_5", "Book Figure 2.5: 30x30 Gaussian, Gouraud shading with analytic normals",
   "lighting,GL_SMOOTH,vertex normals,glColorMaterial", 256, 192, 24, draw_fig2_5_gouraud},
  {"light_point_attenuation", "Positional light near a floor with constant, linear and quadratic attenuation",
   "positional light,attenuation,specular", 192, 160, 24, draw_point_attenuation},
  {"light_spot", "Narrow and wide positional spots, and directional lights with spot cones",
   "spot cutoff,spot exponent,positional light,directional spot", 192, 160, 24, draw_spot},
  {"light_two_sided", "Half cylinder with two-sided lighting and a distinct back material",
   "GL_LIGHT_MODEL_TWO_SIDE,back material", 192, 160, 24, draw_two_sided},
  {"light_local_viewer", "Shiny spheres: infinite viewer (left) and local viewer (right)",
   "GL_LIGHT_MODEL_LOCAL_VIEWER,specular,glViewport", 256, 160, 24, draw_local_viewer},
  {"light_eight_lights", "All eight lights, directional and attenuated positional, coloured",
   "GL_LIGHT0-7,attenuation,specular", 192, 160, 24, draw_eight_lights},
  {"light_colour_material", "One strip per glColorMaterial mode with varying vertex colours",
   "glColorMaterial,GL_COLOR_MATERIAL", 160, 160, 0, draw_colour_material},
  {"light_separate_specular", "Separate specular colour (left) against single colour (right)",
   "GL_SEPARATE_SPECULAR_COLOR,colour sum", 192, 128, 24, draw_separate_specular},
  {"light_separate_specular_textured", "Separate specular added after GL_MODULATE texturing (left) vs single colour",
   "GL_SEPARATE_SPECULAR_COLOR,colour sum,GL_TEXTURE_2D,GL_MODULATE", 192, 128, 24, draw_separate_specular_textured},
  {"light_normalize_rescale", "Scaled modelview: GL_RESCALE_NORMAL, GL_NORMALIZE, and neither",
   "GL_RESCALE_NORMAL,GL_NORMALIZE,glScale", 240, 120, 24, draw_normalize_rescale},
  {"light_per_vertex_material", "glMaterial between glBegin and glEnd, across vertex batches",
   "glMaterial in glBegin,per-vertex material,emission", 160, 160, 0, draw_per_vertex_material},
  {"light_shininess", "Shininess 0, 5, 30 and 128 under a white and a coloured positional light",
   "GL_SHININESS,specular,positional light", 240, 96, 24, draw_shininess},
  {"light_flat", "Flat-shaded lit sphere: provoking-vertex colours, emission, light-model ambient",
   "GL_FLAT,lighting,emission,GL_LIGHT_MODEL_AMBIENT", 160, 160, 24, draw_flat_lit},
  {"light_lines_points", "Lit sphere, lines and points under a sheared modelview with GL_NORMALIZE",
   "lighting,GL_NORMALIZE,lines,points,inverse transpose", 192, 160, 24, draw_lit_lines_points},
  {"light_quad_strips", "Lit spheres drawn as GL_QUAD_STRIP, smooth (left) and flat (right)",
   "lighting,GL_QUAD_STRIP,quad diagonal,GL_FLAT,specular", 192, 128, 24, draw_quad_strips},
  {"light_random_soup", "300 random lit triangles: random lights, spots, attenuation, materials, two-sided",
   "lighting,random soup,two-sided,local viewer,separate specular,GL_NORMALIZE", 256, 256, 24, draw_random_lit},
  {NULL, NULL, NULL, 0, 0, 0, NULL},
};
