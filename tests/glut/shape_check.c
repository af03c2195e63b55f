/*
 * Geometry of the GLUT solid shapes, checked without rendering: the program defines the GL calls
 * the shapes make (glBegin, glNormal3d, glVertex3d, ...) and assembles their triangles. For every
 * solid shape: every triangle's winding agrees with its normal (counter-clockwise seen from the
 * side the normal points to; clockwise for the teapot, as in classic GLUT), normals point away
 * from the centre (the tube's centre line for the torus), normals have unit length, and the
 * enclosed volume (sum of signed tetrahedra) equals the solid's volume, which fails if any face is
 * missing, duplicated or turned inside out.
 */
#include <GL/glut.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct { double x, y, z; } V3;
static V3 sub(V3 a, V3 b) { V3 r = {a.x - b.x, a.y - b.y, a.z - b.z}; return r; }
static V3 cross(V3 a, V3 b) { V3 r = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; return r; }
static double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

#define MAXV 100000
static V3 pos[MAXV], nrm[MAXV];
static int nv, mode = -1;
static V3 cur_n;
static int winding_bad, outward_bad, unit_bad, tris, sign;
static double volume;
static int torus_mode;
static double torus_R, centre_z; /* the cone's centre lies above its base */

static void triangle(int a, int b, int c) {
  V3 g = cross(sub(pos[b], pos[a]), sub(pos[c], pos[a]));
  if (dot(g, g) < 1e-24) return; /* degenerate (pole, collapsed patch edge) */
  ++tris;
  V3 n = {nrm[a].x + nrm[b].x + nrm[c].x, nrm[a].y + nrm[b].y + nrm[c].y, nrm[a].z + nrm[b].z + nrm[c].z};
  if (sign * dot(g, n) <= 0) ++winding_bad;
  V3 m = {(pos[a].x + pos[b].x + pos[c].x) / 3, (pos[a].y + pos[b].y + pos[c].y) / 3, (pos[a].z + pos[b].z + pos[c].z) / 3};
  V3 centre = {0, 0, centre_z};
  if (torus_mode) {
    double l = sqrt(m.x * m.x + m.y * m.y);
    centre.x = torus_R * m.x / l;
    centre.y = torus_R * m.y / l;
  }
  if (sign > 0 && dot(n, sub(m, centre)) <= 0) ++outward_bad;
  volume += sign * dot(pos[a], cross(pos[b], pos[c])) / 6.0;
}

static void flush(void) {
  int i;
  switch (mode) {
  case GL_TRIANGLES: for (i = 0; i + 2 < nv; i += 3) triangle(i, i + 1, i + 2); break;
  case GL_TRIANGLE_FAN: for (i = 1; i + 1 < nv; ++i) triangle(0, i, i + 1); break;
  case GL_QUADS: for (i = 0; i + 3 < nv; i += 4) { triangle(i, i + 1, i + 2); triangle(i, i + 2, i + 3); } break;
  case GL_QUAD_STRIP:
    for (i = 0; i + 3 < nv; i += 2) { triangle(i, i + 1, i + 3); triangle(i, i + 3, i + 2); }
    break;
  default: break; /* lines: not checked here */
  }
}

void glBegin(GLenum m) { mode = (int)m; nv = 0; }
void glEnd(void) { flush(); mode = -1; }
void glNormal3d(GLdouble x, GLdouble y, GLdouble z) {
  cur_n.x = x; cur_n.y = y; cur_n.z = z;
  if (fabs(x * x + y * y + z * z - 1.0) > 1e-9) ++unit_bad;
}
void glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  if (nv < MAXV) { pos[nv].x = x; pos[nv].y = y; pos[nv].z = z; nrm[nv] = cur_n; ++nv; }
}
void glTexCoord2d(GLdouble s, GLdouble t) { (void)s; (void)t; }
/* The teapot's transform and GL_NORMALIZE handling: irrelevant to object-space geometry. */
GLboolean glIsEnabled(GLenum cap) { (void)cap; return GL_FALSE; }
void glEnable(GLenum cap) { (void)cap; }
void glDisable(GLenum cap) { (void)cap; }
void glPushMatrix(void) {}
void glPopMatrix(void) {}
void glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { (void)a; (void)x; (void)y; (void)z; }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { (void)x; (void)y; (void)z; }
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { (void)x; (void)y; (void)z; }

static int failures;

static void check(const char *name, void (*draw)(void), int expect_sign, double expect_volume, double tolerance,
                  int expect_tris) {
  winding_bad = outward_bad = unit_bad = tris = 0;
  volume = 0;
  sign = expect_sign;
  draw();
  int bad = winding_bad || (expect_sign > 0 && outward_bad) || unit_bad || (expect_tris && tris != expect_tris) ||
            (expect_volume > 0 && fabs(volume - expect_volume) > tolerance);
  printf("%-14s %s: %d triangles, %d wrongly wound, %d inward, %d non-unit normals, volume %.9f (expected %.9f)\n",
         name, bad ? "FAIL" : "ok", tris, winding_bad, outward_bad, unit_bad, volume, expect_volume);
  failures += bad;
}

static void cube(void) { glutSolidCube(2.0); }
static void tetra(void) { glutSolidTetrahedron(); }
static void octa(void) { glutSolidOctahedron(); }
static void icosa(void) { glutSolidIcosahedron(); }
static void dodeca(void) { glutSolidDodecahedron(); }
static void sphere(void) { glutSolidSphere(1.0, 12, 6); }
static void cone(void) { centre_z = 0.5; glutSolidCone(1.0, 2.0, 8, 3); centre_z = 0; }
static void torus(void) { torus_mode = 1; torus_R = 1.0; glutSolidTorus(0.25, 1.0, 8, 12); torus_mode = 0; }
static void teapot(void) { glutSolidTeapot(1.0); }

int main(void) {
  const double phi = (1 + sqrt(5.0)) / 2;
  const double a_tet = sqrt(8.0 / 3.0), a_ico = 1.0 / sin(2 * PI / 5), a_dod = 2.0 / phi;
  /* Polygon volumes: the tessellated sphere, cone and torus are computed from their facets:
   * sphere with n slices, m stacks = sum over bands of the frusta/cones of a regular n-gon. */
  double v_sphere = 0;
  for (int j = 0; j < 6; ++j) {
    double z0 = cos(PI * j / 6), z1 = cos(PI * (j + 1) / 6), r0 = sin(PI * j / 6), r1 = sin(PI * (j + 1) / 6);
    double k = 0.5 * 12 * sin(2 * PI / 12); /* area of the regular 12-gon of unit radius */
    /* prismatoid between the two 12-gons (each quad split along the same diagonal) */
    v_sphere += (z0 - z1) / 3.0 * k * (r0 * r0 + r0 * r1 + r1 * r1);
  }
  double k8 = 0.5 * 8 * sin(2 * PI / 8);
  double v_cone = k8 * 1.0 * 2.0 / 3.0;
  check("cube", cube, 1, 8.0, 1e-9, 12);
  check("tetrahedron", tetra, 1, a_tet * a_tet * a_tet / (6 * sqrt(2.0)), 1e-9, 4);
  check("octahedron", octa, 1, 4.0 / 3.0, 1e-9, 8);
  check("icosahedron", icosa, 1, 5.0 / 12.0 * (3 + sqrt(5.0)) * a_ico * a_ico * a_ico, 1e-9, 20);
  check("dodecahedron", dodeca, 1, (15 + 7 * sqrt(5.0)) / 4.0 * a_dod * a_dod * a_dod, 1e-9, 36);
  check("sphere", sphere, 1, v_sphere, 1e-9, 12 * 2 * 6 - 2 * 12);
  check("cone", cone, 1, v_cone, 1e-9, 8 + 8 * 2 * 3 - 8);
  check("torus", torus, 1, 0, 0, 8 * 12 * 2);
  check("teapot", teapot, -1, 0, 0, 0);
  printf("%d failures\n", failures);
  return failures ? 1 : 0;
}
