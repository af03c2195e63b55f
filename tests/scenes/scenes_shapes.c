/* Shapes that legacy programs build with GLU and GL alone (issue 7): GLU quadrics in every draw
   style, with flat, smooth and inside normals and texture coordinates, and lit shapes built from
   evaluators and plain GL (the GLUT library is not linked into the scenes). */
#include "scenes.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>

static void shapes_light(void) {
  const GLfloat pos[] = {-1.0f, 1.5f, 2.0f, 0.0f};
  const GLfloat diffuse[] = {0.9f, 0.9f, 0.85f, 1.0f};
  const GLfloat ambient[] = {0.15f, 0.15f, 0.2f, 1.0f};
  const GLfloat spec[] = {0.6f, 0.6f, 0.6f, 1.0f};
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
}

/* A cell of a cols x rows layout as the viewport, with an orthographic box of +-1.2. */
static void cell(int w, int h, int cols, int rows, int col, int row) {
  int cw = w / cols, ch = h / rows;
  glViewport(col * cw, (rows - 1 - row) * ch, cw, ch);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.2, 1.2, -1.2, 1.2, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
}

static void quadric_shape(GLUquadric *q, int shape) {
  switch (shape) {
    case 0: gluSphere(q, 0.9, 14, 10); break;
    case 1: glTranslatef(0.0f, 0.0f, -0.8f); gluCylinder(q, 0.7, 0.35, 1.6, 14, 3); break;
    case 2: gluDisk(q, 0.3, 0.95, 16, 3); break;
    default: gluPartialDisk(q, 0.2, 0.95, 12, 2, 30.0, 250.0); break;
  }
}

/* Rows: GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT; columns: sphere, cylinder, disk, partial disk. */
static void draw_quadric_styles(int w, int h) {
  static const GLenum styles[4] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
  GLUquadric *q = gluNewQuadric();
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  shapes_light();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glPointSize(2.0f);
  gluQuadricNormals(q, GLU_SMOOTH);
  for (int row = 0; row < 4; ++row) {
    gluQuadricDrawStyle(q, styles[row]);
    for (int col = 0; col < 4; ++col) {
      cell(w, h, 4, 4, col, row);
      glColor3f(0.35f + 0.2f * (float)col, 0.8f - 0.15f * (float)row, 0.5f);
      quadric_shape(q, col);
    }
  }
  gluDeleteQuadric(q);
}

/* Rows: GLU_FLAT normals, GLU_SMOOTH normals, GLU_INSIDE orientation (smooth), and textured
   (a checker, GL_MODULATE with the lit colour); columns as above. */
static void draw_quadric_normals_textured(int w, int h) {
  enum { N = 8 };
  GLubyte texels[N * N * 3];
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      GLubyte *t = texels + (j * N + i) * 3;
      int on = (i + j) & 1;
      t[0] = on ? 255 : 40; t[1] = on ? 230 : 60; t[2] = on ? 90 : 200;
    }
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, N, N, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  GLUquadric *q = gluNewQuadric();
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  shapes_light();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  for (int row = 0; row < 4; ++row) {
    gluQuadricNormals(q, row == 0 ? GLU_FLAT : GLU_SMOOTH);
    gluQuadricOrientation(q, row == 2 ? GLU_INSIDE : GLU_OUTSIDE);
    gluQuadricTexture(q, row == 3 ? GL_TRUE : GL_FALSE);
    if (row == 3) glEnable(GL_TEXTURE_2D);
    for (int col = 0; col < 4; ++col) {
      cell(w, h, 4, 4, col, row);
      glColor3f(row == 3 ? 1.0f : 0.8f, row == 3 ? 1.0f : 0.55f + 0.1f * (float)col, row == 3 ? 1.0f : 0.3f);
      quadric_shape(q, col);
    }
    glDisable(GL_TEXTURE_2D);
  }
  gluDeleteQuadric(q);
  glDeleteTextures(1, &tex);
}

/* A torus of rings x sides quads with analytic normals, plain GL. */
static void torus(float r, float big_r, int sides, int rings) {
  const float two_pi = 6.28318530718f;
  for (int i = 0; i < rings; ++i) {
    float a0 = two_pi * (float)i / (float)rings, a1 = two_pi * (float)(i + 1) / (float)rings;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= sides; ++j) {
      float b = two_pi * (float)j / (float)sides;
      float cb = cosf(b), sb = sinf(b);
      for (int k = 1; k >= 0; --k) {
        float a = k ? a1 : a0;
        float ca = cosf(a), sa = sinf(a);
        glNormal3f(ca * cb, sa * cb, sb);
        glVertex3f(ca * (big_r + r * cb), sa * (big_r + r * cb), r * sb);
      }
    }
    glEnd();
  }
}

/* An octahedron with flat face normals. */
static void octahedron(float s) {
  static const float v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 8; ++i) {
    const float *a = v[f[i][0]], *b = v[f[i][1]], *c = v[f[i][2]];
    /* (a + b + c) / |a + b + c| is the face normal of this regular octahedron. */
    float n[3] = {a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
    float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    glNormal3f(n[0] / len, n[1] / len, n[2] / len);
    glVertex3f(s * a[0], s * a[1], s * a[2]);
    glVertex3f(s * b[0], s * b[1], s * b[2]);
    glVertex3f(s * c[0], s * c[1], s * c[2]);
  }
  glEnd();
}

/* Lit shapes without GLUT: a bicubic Bezier patch with GL_AUTO_NORMAL, and a torus and an
   octahedron in plain GL. */
static void draw_lit_gl_shapes(int w, int h) {
  static const GLfloat patch[4][4][3] = {
      {{-1.5f, -1.5f, 0.4f}, {-0.5f, -1.5f, 0.8f}, {0.5f, -1.5f, -0.4f}, {1.5f, -1.5f, 0.3f}},
      {{-1.5f, -0.5f, 0.9f}, {-0.5f, -0.5f, 1.6f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -0.6f}},
      {{-1.5f, 0.5f, 0.2f}, {-0.5f, 0.5f, 0.3f}, {0.5f, 0.5f, 1.5f}, {1.5f, 0.5f, 0.8f}},
      {{-1.5f, 1.5f, -0.8f}, {-0.5f, 1.5f, -0.3f}, {0.5f, 1.5f, 0.5f}, {1.5f, 1.5f, -0.2f}}};
  glClearColor(0.08f, 0.08f, 0.08f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  shapes_light();
  glShadeModel(GL_SMOOTH);

  /* Left half: the patch, evaluated on a 12x12 grid, normals from GL_AUTO_NORMAL. */
  glViewport(0, 0, w / 2, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)(w / 2) / h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, -5.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &patch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(12, 0.0f, 1.0f, 12, 0.0f, 1.0f);
  glEnable(GL_NORMALIZE);
  glColor3f(0.3f, 0.75f, 0.4f);
  glEvalMesh2(GL_FILL, 0, 12, 0, 12);
  glDisable(GL_MAP2_VERTEX_3);
  glDisable(GL_AUTO_NORMAL);
  glDisable(GL_NORMALIZE);

  /* Right half: the torus above, the octahedron below. */
  glViewport(w / 2, 0, w - w / 2, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.3, 1.3, -2.6, 2.6, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 1.2f, 0.0f);
  glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.85f, 0.45f, 0.25f);
  torus(0.3f, 0.8f, 12, 24);
  glLoadIdentity();
  glTranslatef(0.0f, -1.3f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
  glColor3f(0.4f, 0.5f, 0.9f);
  octahedron(0.9f);
}

const struct fp_scene fp_scenes_shapes[] = {
    {"quadrics_draw_styles", "GLU sphere, cylinder, disk and partial disk in GLU_FILL, LINE, SILHOUETTE and POINT, lit",
     "gluQuadricDrawStyle,gluSphere,gluCylinder,gluDisk,gluPartialDisk,lighting", 256, 256, 24, draw_quadric_styles},
    {"quadrics_normals_textured", "GLU quadrics with flat, smooth and inside normals, and textured with gluQuadricTexture",
     "gluQuadricNormals,gluQuadricOrientation,gluQuadricTexture,GL_MODULATE,lighting", 256, 256, 24,
     draw_quadric_normals_textured},
    {"shapes_lit_gl_only", "A lit Bezier patch (GL_AUTO_NORMAL), a torus and an octahedron built with GL alone",
     "glMap2,glEvalMesh2,GL_AUTO_NORMAL,quad strips,flat normals,lighting", 256, 192, 24, draw_lit_gl_shapes},
    {NULL, NULL, NULL, 0, 0, 0, NULL},
};
