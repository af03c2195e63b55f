/* Texturing scenes (issue 5): the book's Figure 2.6, NEAREST and LINEAR filtering, a grazing plane
 * for each mipmap filter, every wrap mode, every environment mode on RGB, RGBA, LUMINANCE and ALPHA
 * textures, the texture matrix, texgen, non-power-of-two sizes, 1D textures, GENERATE_MIPMAP,
 * sub-images and copies, and two units with GL_COMBINE.
 *
 * Alpha convention (scenes.h): every pixel is written with alpha 1. Where a texture's alpha takes
 * part (RGBA and ALPHA environments), a second unit with GL_COMBINE makes it visible in the colour
 * and writes alpha 1: RGB = previous RGB * previous alpha, alpha = the constant 1. */
#include "scenes.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdlib.h>

/* ---------------------------------------------------------------------------------------------- */
/* Textures. */

/* The book's checkerboard: 64x64 texels, squares of 8x8, luminance 0 and 255. */
static void checker_image(unsigned char *img, int size, int square) {
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) img[j * size + i] = (unsigned char)((((i / square) + (j / square)) & 1) ? 255 : 0);
}

/* Deterministic n-component texels: smooth gradients plus noise, so filters and wraps show. */
static void pattern_image(unsigned char *img, int w, int h, int n, unsigned seed) {
  struct fp_rng rng;
  fp_rng_seed(&rng, seed);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      for (int c = 0; c < n; ++c) {
        int v = (int)((c == 0 ? i * 255 / (w > 1 ? w - 1 : 1) : c == 1 ? j * 255 / (h > 1 ? h - 1 : 1) : 128));
        v = (v + (int)(fp_rng_next(&rng) % 96) - 48) & 255;
        img[(j * w + i) * n + c] = (unsigned char)v;
      }
}

static GLuint new_texture(GLenum target) {
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(target, t);
  return t;
}

static void filters(GLenum target, GLenum min_filter, GLenum mag_filter) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)min_filter);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)mag_filter);
}

static void wraps(GLenum target, GLenum s, GLenum t) {
  glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)s);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)t);
}

/* A textured quad in the xy plane with the given corner texture coordinates. */
static void quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
  glBegin(GL_QUADS);
  glTexCoord2f(s0, t0);
  glVertex2f(x0, y0);
  glTexCoord2f(s1, t0);
  glVertex2f(x1, y0);
  glTexCoord2f(s1, t1);
  glVertex2f(x1, y1);
  glTexCoord2f(s0, t1);
  glVertex2f(x0, y1);
  glEnd();
}

/* Unit 1 shows unit 0's alpha in the colour and writes alpha 1 (see the header comment). */
static void alpha_to_colour_unit(void) {
  static const unsigned char white[4] = {255, 255, 255, 255};
  const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glActiveTexture(GL_TEXTURE1);
  new_texture(GL_TEXTURE_2D);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_CONSTANT);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, one);
  glActiveTexture(GL_TEXTURE0);
}

/* ---------------------------------------------------------------------------------------------- */
/* The book's Figure 2.6: the lit Gaussian height plot (Gouraud, analytic normals, as Figure 2.5)
 * with a 64x64 LUMINANCE checkerboard, texture coordinates (x + 1, y + 1) = x, y scaled to [0, 2],
 * GL_REPEAT, GL_MODULATE. */

static void book_light(void) {
  const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f}, diffuse[4] = {0.8f, 0.8f, 0.8f, 1.0f};
  const GLfloat specular[4] = {0.0f, 0.0f, 0.0f, 1.0f}, position[4] = {1.0f, -1.5f, 2.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
}

static void draw_fig2_6(int w, int h) {
  static unsigned char checker[64 * 64];
  const int n = 30;
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  fp_book_camera(w, h);
  glEnable(GL_DEPTH_TEST);
  book_light();
  checker_image(checker, 64, 8);
  new_texture(GL_TEXTURE_2D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 64, 64, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, checker);
  wraps(GL_TEXTURE_2D, GL_REPEAT, GL_REPEAT);
  filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glColor3f(0.3f, 0.8f, 0.37f);
  glBegin(GL_QUADS);
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        const float x = -1.0f + 2.0f * (float)(i + corner[k][0]) / (float)(n - 1);
        const float y = -1.0f + 2.0f * (float)(j + corner[k][1]) / (float)(n - 1);
        const float f = fp_gaussian(x, y);
        const float v[3] = {2.0f * x * f, 2.0f * y * f, 1.0f};
        const float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        glNormal3f(v[0] / len, v[1] / len, v[2] / len);
        glTexCoord2f(x + 1.0f, y + 1.0f);
        glVertex3f(x, y, f);
      }
    }
  }
  glEnd();
}

/* ---------------------------------------------------------------------------------------------- */
/* Filtering on a perspective plane. */

static void perspective_plane(int w, int h, float repeat, float tilt) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -(double)h / w, (double)h / w, 1.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(-1.2f, -tilt, -1.3f);
  glTexCoord2f(repeat, 0.0f);
  glVertex3f(1.2f, -tilt, -1.3f);
  glTexCoord2f(repeat, repeat);
  glVertex3f(1.2f, -tilt, -50.0f);
  glTexCoord2f(0.0f, repeat);
  glVertex3f(-1.2f, -tilt, -50.0f);
  glEnd();
}

static void draw_linear_checker(int w, int h) {
  static unsigned char checker[16 * 16];
  checker_image(checker, 16, 2);
  new_texture(GL_TEXTURE_2D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, checker);
  filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  perspective_plane(w, h, 3.0f, 0.9f);
}

/* A grazing plane with gluBuild2DMipmaps'd levels of a 64x64 RGB pattern. */
static void mipmapped_plane(int w, int h, GLenum min_filter) {
  static unsigned char img[64 * 64 * 3];
  pattern_image(img, 64, 64, 3, 7u);
  new_texture(GL_TEXTURE_2D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, img);
  filters(GL_TEXTURE_2D, min_filter, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  perspective_plane(w, h, 12.0f, 0.9f);
}

static void draw_mip_nn(int w, int h) { mipmapped_plane(w, h, GL_NEAREST_MIPMAP_NEAREST); }
static void draw_mip_ln(int w, int h) { mipmapped_plane(w, h, GL_LINEAR_MIPMAP_NEAREST); }
static void draw_mip_nl(int w, int h) { mipmapped_plane(w, h, GL_NEAREST_MIPMAP_LINEAR); }
static void draw_mip_ll(int w, int h) { mipmapped_plane(w, h, GL_LINEAR_MIPMAP_LINEAR); }

/* GENERATE_MIPMAP on a non-square texture, LOD bias and clamps, a base level above 0. */
static void draw_generate_mipmap(int w, int h) {
  static unsigned char img[64 * 32 * 4];
  pattern_image(img, 64, 32, 4, 11u);
  for (int i = 3; i < 64 * 32 * 4; i += 4) img[i] = 255;
  new_texture(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.5f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.5f);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.75f);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  perspective_plane(w, h, 10.0f, 0.9f);
}

/* ---------------------------------------------------------------------------------------------- */
/* Wrap modes: one column per mode (REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT),
 * texture coordinates from -1.25 to 2.25 on both axes; top half LINEAR, bottom half NEAREST. */

static void draw_wrap_modes(int w, int h) {
  static const GLenum modes[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
  static unsigned char img[8 * 4 * 3];
  const GLfloat border[4] = {0.9f, 0.2f, 0.6f, 1.0f};
  pattern_image(img, 8, 4, 3, 3u);
  fp_ortho_pixels(w, h);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const float cw = (float)w / 5.0f;
  for (int m = 0; m < 5; ++m) {
    for (int half = 0; half < 2; ++half) {
      new_texture(GL_TEXTURE_2D);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
      wraps(GL_TEXTURE_2D, modes[m], modes[m]);
      glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
      filters(GL_TEXTURE_2D, half ? GL_LINEAR : GL_NEAREST, half ? GL_LINEAR : GL_NEAREST);
      quad(cw * (float)m + 1.0f, half ? (float)h / 2.0f + 1.0f : 1.0f, cw * (float)(m + 1) - 1.0f,
           half ? (float)h - 1.0f : (float)h / 2.0f - 1.0f, -1.25f, -1.25f, 2.25f, 2.25f);
    }
  }
}

/* Non-power-of-two 37x23 texture, REPEAT: NEAREST left, LINEAR right, under a rotation. */
static void draw_npot(int w, int h) {
  static unsigned char img[37 * 23 * 3];
  pattern_image(img, 37, 23, 3, 5u);
  fp_ortho_pixels(w, h);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int k = 0; k < 2; ++k) {
    new_texture(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 37, 23, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    filters(GL_TEXTURE_2D, k ? GL_LINEAR : GL_NEAREST, k ? GL_LINEAR : GL_NEAREST);
    const float x0 = k ? (float)w / 2.0f + 2.0f : 2.0f, x1 = k ? (float)w - 2.0f : (float)w / 2.0f - 2.0f;
    quad(x0, 2.0f, x1, (float)h - 2.0f, -0.3f, -0.6f, 1.7f, 1.9f);
  }
}

/* ---------------------------------------------------------------------------------------------- */
/* Environments: one column per mode (MODULATE, REPLACE, DECAL, BLEND, ADD) over a smooth-coloured
 * quad, for one base format. */

static void env_modes(int w, int h, GLenum format, int components, int show_alpha) {
  static const GLenum modes[5] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  static unsigned char img[16 * 16 * 4];
  const GLfloat env_colour[4] = {0.2f, 0.5f, 0.9f, 0.6f};
  pattern_image(img, 16, 16, components, 9u);
  fp_ortho_pixels(w, h);
  if (show_alpha) alpha_to_colour_unit();
  new_texture(GL_TEXTURE_2D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, 16, 16, 0, format, GL_UNSIGNED_BYTE, img);
  filters(GL_TEXTURE_2D, GL_NEAREST, GL_LINEAR);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  glEnable(GL_TEXTURE_2D);
  const float cw = (float)w / 5.0f;
  for (int m = 0; m < 5; ++m) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.1f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(cw * (float)m + 1.0f, 1.0f);
    glColor3f(0.1f, 0.9f, 0.3f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(cw * (float)(m + 1) - 1.0f, 1.0f);
    glColor3f(0.2f, 0.3f, 1.0f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2f(cw * (float)(m + 1) - 1.0f, (float)h - 1.0f);
    glColor3f(0.9f, 0.9f, 0.9f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2f(cw * (float)m + 1.0f, (float)h - 1.0f);
    glEnd();
  }
}

static void draw_env_rgb(int w, int h) { env_modes(w, h, GL_RGB, 3, 0); }
static void draw_env_rgba(int w, int h) { env_modes(w, h, GL_RGBA, 4, 1); }
static void draw_env_luminance(int w, int h) { env_modes(w, h, GL_LUMINANCE, 1, 0); }
static void draw_env_alpha(int w, int h) { env_modes(w, h, GL_ALPHA, 1, 1); }
static void draw_env_luminance_alpha(int w, int h) { env_modes(w, h, GL_LUMINANCE_ALPHA, 2, 1); }

/* ---------------------------------------------------------------------------------------------- */
/* Texture matrix and texgen. */

static void draw_texture_matrix(int w, int h) {
  static unsigned char img[16 * 16 * 3];
  pattern_image(img, 16, 16, 3, 13u);
  fp_ortho_pixels(w, h);
  new_texture(GL_TEXTURE_2D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
  filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glMatrixMode(GL_TEXTURE);
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glScalef(2.0f, 1.5f, 1.0f);
  glTranslatef(-0.5f, -0.5f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  quad(2.0f, 2.0f, (float)w / 2.0f - 2.0f, (float)h - 2.0f, 0.0f, 0.0f, 1.0f, 1.0f);
  /* Right: a projective texture matrix (q varies across the quad). */
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  {
    const GLfloat m[16] = {1, 0, 0, 0.4f, 0, 1, 0, -0.3f, 0, 0, 1, 0, 0, 0, 0, 1};
    glLoadMatrixf(m);
  }
  glMatrixMode(GL_MODELVIEW);
  quad((float)w / 2.0f + 2.0f, 2.0f, (float)w - 2.0f, (float)h - 2.0f, 0.0f, 0.0f, 1.5f, 1.5f);
  glMatrixMode(GL_TEXTURE);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

/* Three columns: OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP on a smooth bumpy surface of normals. */
static void draw_texgen(int w, int h) {
  static unsigned char img[32 * 32 * 3];
  static const GLenum modes[3] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP};
  const GLfloat splane[4] = {0.05f, 0.01f, 0.0f, 0.1f}, tplane[4] = {0.0f, 0.04f, 0.01f, -0.2f};
  pattern_image(img, 32, 32, 3, 17u);
  fp_ortho_pixels(w, h);
  new_texture(GL_TEXTURE_2D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
  filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  const float cw = (float)w / 3.0f;
  for (int m = 0; m < 3; ++m) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)modes[m]);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)modes[m]);
    glTexGenfv(GL_S, m == 0 ? GL_OBJECT_PLANE : GL_EYE_PLANE, splane);
    glTexGenfv(GL_T, m == 0 ? GL_OBJECT_PLANE : GL_EYE_PLANE, tplane);
    const int n = 8;
    for (int j = 0; j < n; ++j) {
      glBegin(GL_TRIANGLE_STRIP);
      for (int i = 0; i <= n; ++i) {
        for (int d = 1; d >= 0; --d) {
          const float u = (float)i / (float)n, v = (float)(j + d) / (float)n;
          const float nx = 0.6f * sinf(6.0f * u), ny = 0.6f * cosf(5.0f * v);
          const float len = sqrtf(nx * nx + ny * ny + 1.0f);
          glNormal3f(nx / len, ny / len, 1.0f / len);
          glVertex2f(cw * (float)m + 2.0f + u * (cw - 4.0f), 2.0f + v * ((float)h - 4.0f));
        }
      }
      glEnd();
    }
  }
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
}

/* ---------------------------------------------------------------------------------------------- */
/* 1D textures, sub-images and copies. */

static void draw_texture_1d(int w, int h) {
  static unsigned char img[32 * 3];
  pattern_image(img, 32, 1, 3, 19u);
  fp_ortho_pixels(w, h);
  new_texture(GL_TEXTURE_1D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  filters(GL_TEXTURE_1D, GL_LINEAR, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_1D);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 1.0f);
  glTexCoord1f(-1.0f);
  glVertex2f(2.0f, 2.0f);
  glColor3f(0.4f, 1.0f, 0.8f);
  glTexCoord1f(2.5f);
  glVertex2f((float)w - 2.0f, (float)h / 3.0f);
  glColor3f(1.0f, 0.7f, 0.3f);
  glTexCoord1f(0.5f);
  glVertex2f((float)w / 3.0f, (float)h - 2.0f);
  glEnd();
}

static void draw_subimage_copy(int w, int h) {
  static unsigned char img[32 * 32 * 3], patch[8 * 6 * 4];
  pattern_image(img, 32, 32, 3, 23u);
  pattern_image(patch, 8, 6, 4, 29u);
  fp_ortho_pixels(w, h);
  /* Something to copy: a smooth triangle in the bottom-left corner. */
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(0.0f, 0.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(40.0f, 0.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(0.0f, 40.0f);
  glEnd();
  new_texture(GL_TEXTURE_2D);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 20, 8, 6, GL_BGRA, GL_UNSIGNED_BYTE, patch);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 14, 2, 4, 4, 16, 16);
  filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  quad(48.0f, 2.0f, (float)w - 2.0f, (float)h - 2.0f, 0.0f, 0.0f, 1.0f, 1.0f);
  /* A copied texture image of the triangle, LUMINANCE. */
  new_texture(GL_TEXTURE_2D);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 32, 32, 0);
  filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
  quad(2.0f, 44.0f, 44.0f, (float)h - 2.0f, 0.0f, 0.0f, 1.0f, 1.0f);
}

/* ---------------------------------------------------------------------------------------------- */
/* Two units: a base RGB texture (MODULATE with the vertex colour) and a luminance "light map" on
 * unit 1 combined with GL_COMBINE; one column per combine function. */

static void draw_multitexture_combine(int w, int h) {
  static const GLenum funcs[6] = {GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB};
  static unsigned char base[16 * 16 * 3], light[8 * 8];
  const GLfloat env_colour[4] = {0.8f, 0.6f, 0.2f, 0.5f};
  pattern_image(base, 16, 16, 3, 31u);
  pattern_image(light, 8, 8, 1, 37u);
  fp_ortho_pixels(w, h);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  new_texture(GL_TEXTURE_2D);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, base);
  filters(GL_TEXTURE_2D, GL_NEAREST, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  new_texture(GL_TEXTURE_2D);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, light);
  filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
  wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  glActiveTexture(GL_TEXTURE0);
  const float cw = (float)w / 6.0f;
  for (int f = 0; f < 6; ++f) {
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)funcs[f]);
    glActiveTexture(GL_TEXTURE0);
    const float x0 = cw * (float)f + 1.0f, x1 = cw * (float)(f + 1) - 1.0f;
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.9f, 0.8f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
    glMultiTexCoord2f(GL_TEXTURE1, -0.2f, 0.0f);
    glVertex2f(x0, 1.0f);
    glColor3f(0.7f, 1.0f, 0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 0.0f);
    glMultiTexCoord2f(GL_TEXTURE1, 1.2f, 0.0f);
    glVertex2f(x1, 1.0f);
    glColor3f(0.9f, 0.8f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 2.0f);
    glMultiTexCoord2f(GL_TEXTURE1, 1.2f, 3.0f);
    glVertex2f(x1, (float)h - 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 2.0f);
    glMultiTexCoord2f(GL_TEXTURE1, -0.2f, 3.0f);
    glVertex2f(x0, (float)h - 1.0f);
    glEnd();
  }
}

const struct fp_scene fp_scenes_texture[] = {
  {"tex_fig2_6", "Book Figure 2.6: lit 30x30 Gaussian with a 64x64 LUMINANCE checkerboard, GL_REPEAT, GL_MODULATE",
   "GL_TEXTURE_2D,GL_LUMINANCE,GL_REPEAT,GL_MODULATE,GL_NEAREST,lighting", 256, 192, 24, draw_fig2_6},
  {"tex_linear", "Bilinear filtering of a 16x16 checkerboard on a perspective plane",
   "GL_LINEAR,perspective texture coordinates", 160, 120, 0, draw_linear_checker},
  {"tex_mip_nearest_nearest", "Grazing plane, gluBuild2DMipmaps, GL_NEAREST_MIPMAP_NEAREST",
   "mipmaps,GL_NEAREST_MIPMAP_NEAREST,gluBuild2DMipmaps,LOD", 160, 120, 0, draw_mip_nn},
  {"tex_mip_linear_nearest", "Grazing plane, gluBuild2DMipmaps, GL_LINEAR_MIPMAP_NEAREST",
   "mipmaps,GL_LINEAR_MIPMAP_NEAREST,gluBuild2DMipmaps,LOD", 160, 120, 0, draw_mip_ln},
  {"tex_mip_nearest_linear", "Grazing plane, gluBuild2DMipmaps, GL_NEAREST_MIPMAP_LINEAR",
   "mipmaps,GL_NEAREST_MIPMAP_LINEAR,gluBuild2DMipmaps,LOD", 160, 120, 0, draw_mip_nl},
  {"tex_mip_linear_linear", "Grazing plane, gluBuild2DMipmaps, GL_LINEAR_MIPMAP_LINEAR (trilinear)",
   "mipmaps,GL_LINEAR_MIPMAP_LINEAR,gluBuild2DMipmaps,LOD", 160, 120, 0, draw_mip_ll},
  {"tex_generate_mipmap", "GL_GENERATE_MIPMAP on 64x32 RGBA, trilinear with LOD bias and MIN/MAX_LOD",
   "GL_GENERATE_MIPMAP,GL_TEXTURE_LOD_BIAS,GL_TEXTURE_MIN_LOD,GL_TEXTURE_MAX_LOD", 160, 120, 0, draw_generate_mipmap},
  {"tex_wrap_modes", "REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT; NEAREST below, LINEAR above",
   "wrap modes,GL_TEXTURE_BORDER_COLOR,GL_NEAREST,GL_LINEAR", 250, 100, 0, draw_wrap_modes},
  {"tex_npot", "Non-power-of-two 37x23 texture with GL_REPEAT, NEAREST and LINEAR",
   "NPOT,GL_REPEAT,GL_NEAREST,GL_LINEAR", 160, 80, 0, draw_npot},
  {"tex_env_rgb", "MODULATE, REPLACE, DECAL, BLEND, ADD on an RGB texture over smooth colours",
   "glTexEnv,GL_RGB,GL_TEXTURE_ENV_COLOR", 200, 80, 0, draw_env_rgb},
  {"tex_env_rgba", "The five environments on an RGBA texture; alpha shown through a second unit",
   "glTexEnv,GL_RGBA,GL_DECAL,GL_COMBINE", 200, 80, 0, draw_env_rgba},
  {"tex_env_luminance", "The five environments on a LUMINANCE texture",
   "glTexEnv,GL_LUMINANCE", 200, 80, 0, draw_env_luminance},
  {"tex_env_alpha", "The five environments on an ALPHA texture; alpha shown through a second unit",
   "glTexEnv,GL_ALPHA,GL_COMBINE", 200, 80, 0, draw_env_alpha},
  {"tex_env_luminance_alpha", "The five environments on a LUMINANCE_ALPHA texture; alpha shown through a second unit",
   "glTexEnv,GL_LUMINANCE_ALPHA,GL_COMBINE", 200, 80, 0, draw_env_luminance_alpha},
  {"tex_texture_matrix", "Texture matrix: rotate/scale about the centre (left), projective q (right)",
   "GL_TEXTURE matrix,glLoadMatrix,projective texture coordinates", 160, 80, 0, draw_texture_matrix},
  {"tex_texgen", "glTexGen OBJECT_LINEAR, EYE_LINEAR and SPHERE_MAP on a surface of varying normals",
   "glTexGen,GL_OBJECT_LINEAR,GL_EYE_LINEAR,GL_SPHERE_MAP", 192, 80, 0, draw_texgen},
  {"tex_1d", "1D texture, MIRRORED_REPEAT, LINEAR, MODULATE on a smooth triangle",
   "GL_TEXTURE_1D,glTexImage1D,GL_MIRRORED_REPEAT", 160, 100, 0, draw_texture_1d},
  {"tex_subimage_copy", "glTexSubImage2D (BGRA source), glCopyTexSubImage2D and glCopyTexImage2D (LUMINANCE)",
   "glTexSubImage2D,glCopyTexSubImage2D,glCopyTexImage2D,GL_BGRA", 160, 100, 0, draw_subimage_copy},
  {"tex_multitexture_combine", "Two units: RGB base MODULATE, luminance map with GL_COMBINE, one column per function",
   "glActiveTexture,glMultiTexCoord,GL_COMBINE,GL_RGB_SCALE,GL_CONSTANT", 240, 80, 0, draw_multitexture_combine},
  {NULL, NULL, NULL, 0, 0, 0, NULL}};
