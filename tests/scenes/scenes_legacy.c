/* Scenes for the legacy GL 1.x machinery that old programs use (issue 7): vertex arrays in every
   interleaved format, buffer objects, display lists, attribute stacks and evaluators. */
#define GL_GLEXT_PROTOTYPES
#include "scenes.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <stddef.h>
#include <string.h>

/* A 6x5 grid of quads whose vertices carry texcoords, colours, normals and positions; drawn with
   glInterleavedArrays in the given format (unlit, untextured: only colour and position show). */
static void draw_interleaved(GLenum format, int comps_t, int comps_c, int ubyte_color, int comps_n, int comps_v) {
  enum { NX = 7, NY = 6 };
  float buf[NX * NY * 16];
  unsigned char *bytes = (unsigned char *)buf;
  int stride_floats = comps_t + (ubyte_color ? 1 : comps_c) + comps_n + comps_v;
  for (int j = 0; j < NY; ++j)
    for (int i = 0; i < NX; ++i) {
      float *p = buf + (j * NX + i) * stride_floats;
      float x = -0.9f + 1.8f * (float)i / (NX - 1), y = -0.9f + 1.8f * (float)j / (NY - 1);
      for (int k = 0; k < comps_t; ++k) *p++ = 0.5f;
      if (ubyte_color) {
        unsigned char *c = (unsigned char *)p;
        c[0] = (unsigned char)(40 * i); c[1] = (unsigned char)(50 * j); c[2] = 200; c[3] = 255;
        p++;
      } else if (comps_c) {
        *p++ = (float)i / (NX - 1); *p++ = (float)j / (NY - 1); *p++ = 0.8f;
        if (comps_c == 4) *p++ = 1.0f;
      }
      for (int k = 0; k < comps_n; ++k) *p++ = k == 2 ? 1.0f : 0.0f;
      *p++ = x; *p++ = y;
      if (comps_v >= 3) *p++ = 0.0f;
      if (comps_v == 4) *p++ = 1.0f;
    }
  (void)bytes;
  if (!comps_c && !ubyte_color) glColor3f(0.9f, 0.6f, 0.2f);
  glInterleavedArrays(format, 0, buf);
  GLuint idx[(NX - 1) * (NY - 1) * 4];
  int n = 0;
  for (int j = 0; j + 1 < NY; ++j)
    for (int i = 0; i + 1 < NX; ++i) {
      idx[n++] = (GLuint)(j * NX + i); idx[n++] = (GLuint)(j * NX + i + 1);
      idx[n++] = (GLuint)((j + 1) * NX + i + 1); idx[n++] = (GLuint)((j + 1) * NX + i);
    }
  glDrawElements(GL_QUADS, n, GL_UNSIGNED_INT, idx);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

static void draw_arrays_interleaved_all(int w, int h) {
  /* 14 formats in a 4x4 layout of viewports. */
  static const struct { GLenum f; int t, c, ub, n, v; } fmts[14] = {
      {GL_V2F, 0, 0, 0, 0, 2},           {GL_V3F, 0, 0, 0, 0, 3},          {GL_C4UB_V2F, 0, 0, 1, 0, 2},
      {GL_C4UB_V3F, 0, 0, 1, 0, 3},      {GL_C3F_V3F, 0, 3, 0, 0, 3},      {GL_N3F_V3F, 0, 0, 0, 3, 3},
      {GL_C4F_N3F_V3F, 0, 4, 0, 3, 3},   {GL_T2F_V3F, 2, 0, 0, 0, 3},      {GL_T4F_V4F, 4, 0, 0, 0, 4},
      {GL_T2F_C4UB_V3F, 2, 0, 1, 0, 3},  {GL_T2F_C3F_V3F, 2, 3, 0, 0, 3},  {GL_T2F_N3F_V3F, 2, 0, 0, 3, 3},
      {GL_T2F_C4F_N3F_V3F, 2, 4, 0, 3, 3}, {GL_T4F_C4F_N3F_V4F, 4, 4, 0, 3, 4}};
  for (int k = 0; k < 14; ++k) {
    glViewport((k % 4) * w / 4, (k / 4) * h / 4, w / 4, h / 4);
    draw_interleaved(fmts[k].f, fmts[k].t, fmts[k].c, fmts[k].ub, fmts[k].n, fmts[k].v);
  }
}

static void draw_buffer_objects(int w, int h) {
  (void)w; (void)h;
  /* A triangle fan disc from a vertex buffer, drawn with glDrawRangeElements from an index buffer. */
  enum { N = 48 };
  float verts[(N + 1) * 5];
  verts[0] = 0; verts[1] = 0; verts[2] = 1; verts[3] = 1; verts[4] = 1;
  for (int i = 0; i < N; ++i) {
    float a = 6.2831853f * (float)i / N;
    float c = 1.0f - a * a / 2 + a * a * a * a / 24, s = a - a * a * a / 6 + a * a * a * a * a / 120;
    /* polynomial approximations keep the scene free of libm differences */
    if (a > 3.14159265f) { float b = a - 3.14159265f; c = -(1.0f - b * b / 2 + b * b * b * b / 24 - b * b * b * b * b * b / 720); s = -(b - b * b * b / 6 + b * b * b * b * b / 120); }
    else { c = 1.0f - a * a / 2 + a * a * a * a / 24 - a * a * a * a * a * a / 720; }
    float *v = verts + (i + 1) * 5;
    v[0] = 0.9f * c; v[1] = 0.9f * s; v[2] = (float)i / N; v[3] = 0.2f; v[4] = 1.0f - (float)i / N;
  }
  GLushort idx[N + 2];
  for (int i = 0; i <= N; ++i) idx[i] = (GLushort)i;
  idx[N + 1] = 1;
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 5 * sizeof(float), (const void *)0);
  glColorPointer(3, GL_FLOAT, 5 * sizeof(float), (const void *)(2 * sizeof(float)));
  glDrawRangeElements(GL_TRIANGLE_FAN, 0, N, N + 2, GL_UNSIGNED_SHORT, (const void *)0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, b);
}

static void draw_display_lists(int w, int h) {
  (void)w; (void)h;
  GLuint base = glGenLists(3);
  glNewList(base, GL_COMPILE); /* a coloured triangle */
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(-0.2f, -0.2f);
  glColor3f(0, 1, 0); glVertex2f(0.2f, -0.2f);
  glColor3f(0, 0, 1); glVertex2f(0.0f, 0.25f);
  glEnd();
  glEndList();
  glNewList(base + 1, GL_COMPILE); /* move and call the triangle */
  glTranslatef(0.45f, 0.0f, 0.0f);
  glCallList(base);
  glEndList();
  glNewList(base + 2, GL_COMPILE_AND_EXECUTE); /* a row of five, built from the nested list */
  glPushMatrix();
  glTranslatef(-0.9f, 0.5f, 0.0f);
  for (int i = 0; i < 4; ++i) glCallList(base + 1);
  glPopMatrix();
  glEndList();
  glListBase(base);
  static const GLubyte names[] = {2, 2};
  glPushMatrix();
  glTranslatef(0.0f, -0.6f, 0.0f);
  glRotatef(10.0f, 0, 0, 1);
  glCallLists(1, GL_UNSIGNED_BYTE, names);
  glPopMatrix();
  glDeleteLists(base, 3);
}

static void draw_attrib_stack(int w, int h) {
  (void)w; (void)h;
  glShadeModel(GL_SMOOTH);
  glPushAttrib(GL_LIGHTING_BIT | GL_CURRENT_BIT | GL_POLYGON_BIT);
  glShadeModel(GL_FLAT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 1, 0);
  glRectf(-0.9f, -0.9f, -0.1f, -0.1f);
  glPopAttrib(); /* back to smooth, fill, white */
  glBegin(GL_TRIANGLES);
  glVertex2f(0.1f, 0.1f);
  glColor3f(0, 1, 1);
  glVertex2f(0.9f, 0.1f);
  glVertex2f(0.5f, 0.9f);
  glEnd();
}

static const GLfloat ctrl_curve[4][3] = {{-0.9f, -0.8f, 0}, {-0.4f, 0.9f, 0}, {0.3f, -0.9f, 0}, {0.9f, 0.8f, 0}};
static const GLfloat ctrl_colors[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}};

static void draw_evaluators(int w, int h) {
  (void)w; (void)h;
  /* A cubic curve as a 30-segment line strip, a bicubic patch filled with glEvalMesh2 and its
     control grid as points. */
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &ctrl_curve[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &ctrl_colors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1f(30, 0.0f, 1.0f);
  glEvalMesh1(GL_LINE, 0, 30);
  glDisable(GL_MAP1_VERTEX_3);
  glDisable(GL_MAP1_COLOR_4);

  GLfloat patch[4][4][3];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      patch[i][j][0] = -0.6f + 0.4f * (float)j;
      patch[i][j][1] = -0.6f + 0.4f * (float)i;
      patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.5f : -0.2f;
    }
  static const GLfloat pc[2][2][4] = {{{1, 1, 0, 1}, {0, 1, 0, 1}}, {{1, 0, 1, 1}, {0, 1, 1, 1}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &pc[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(8, 0.0f, 1.0f, 6, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 8, 0, 6);
  glDisable(GL_MAP2_COLOR_4);
  glColor3f(1, 1, 1);
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) glEvalCoord2f((float)j / 3.0f, (float)i / 3.0f);
  glEnd();
}

const struct fp_scene fp_scenes_legacy[] = {
    {"arrays_interleaved_formats", "All 14 glInterleavedArrays formats drawn with glDrawElements quads",
     "glInterleavedArrays,glDrawElements,vertex arrays", 256, 256, 24, draw_arrays_interleaved_all},
    {"arrays_buffer_objects", "A fan from vertex and index buffer objects with glDrawRangeElements",
     "glBufferData,glBindBuffer,glDrawRangeElements,offsets as pointers", 128, 128, 24, draw_buffer_objects},
    {"display_lists_nested", "Nested display lists, COMPILE_AND_EXECUTE, glCallLists with a list base",
     "glNewList,glCallList,glCallLists,glListBase", 200, 160, 24, draw_display_lists},
    {"attrib_stack", "glPushAttrib/glPopAttrib restore shade model, polygon mode and colour",
     "glPushAttrib,glPopAttrib", 128, 128, 24, draw_attrib_stack},
    {"evaluators_curve_patch", "A Bezier curve with glEvalMesh1 and a bicubic patch with glEvalMesh2",
     "glMap1,glMap2,glMapGrid,glEvalMesh1,glEvalMesh2,glEvalCoord2", 200, 200, 24, draw_evaluators},
    {NULL, NULL, NULL, 0, 0, 0, NULL},
};
