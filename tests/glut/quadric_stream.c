/*
 * The GL call stream of fixpipe's GLU quadrics (fp_glu*, src/api/glu_quadric.cpp) against Mesa's
 * libGLU, call for call and bit for bit. The program defines glBegin, glEnd, glVertex3f,
 * glNormal3f and glTexCoord2f itself (the only GL calls GLU's quadrics make), so both GLUs record
 * into the same log instead of drawing. Every draw style x normal mode x orientation x texture
 * combination of gluSphere, gluCylinder, gluDisk and gluPartialDisk is compared for several sizes,
 * plus the error callback for invalid values and enums.
 *
 * Left out, because SGI's GLU reads uninitialized memory there (see glu_quadric.cpp): flat normals
 * with GLU_POINT / GLU_SILHOUETTE for spheres and cylinders, and smooth filled untextured spheres
 * with more stacks than slices.
 */
#include <GL/gl.h>
#include <GL/glu.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

GLUquadric *fp_gluNewQuadric(void);
void fp_gluDeleteQuadric(GLUquadric *);
void fp_gluQuadricCallback(GLUquadric *, GLenum, _GLUfuncptr);
void fp_gluQuadricDrawStyle(GLUquadric *, GLenum);
void fp_gluQuadricNormals(GLUquadric *, GLenum);
void fp_gluQuadricOrientation(GLUquadric *, GLenum);
void fp_gluQuadricTexture(GLUquadric *, GLboolean);
void fp_gluSphere(GLUquadric *, GLdouble, GLint, GLint);
void fp_gluCylinder(GLUquadric *, GLdouble, GLdouble, GLdouble, GLint, GLint);
void fp_gluDisk(GLUquadric *, GLdouble, GLdouble, GLint, GLint);
void fp_gluPartialDisk(GLUquadric *, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble);

typedef struct {
  int kind; /* 'B' begin(mode), 'E' end, 'V' vertex, 'N' normal, 'T' texcoord */
  unsigned mode;
  float v[3];
} Call;

static Call *calls;
static size_t ncalls, capacity;

static void record(int kind, unsigned mode, float a, float b, float c) {
  if (ncalls == capacity) {
    capacity = capacity ? capacity * 2 : 4096;
    calls = realloc(calls, capacity * sizeof(Call));
    if (!calls) { fprintf(stderr, "out of memory\n"); exit(2); }
  }
  Call *k = &calls[ncalls++];
  memset(k, 0, sizeof *k);
  k->kind = kind; k->mode = mode; k->v[0] = a; k->v[1] = b; k->v[2] = c;
}

void glBegin(GLenum mode) { record('B', mode, 0, 0, 0); }
void glEnd(void) { record('E', 0, 0, 0, 0); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { record('V', 0, x, y, z); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { record('N', 0, x, y, z); }
void glTexCoord2f(GLfloat s, GLfloat t) { record('T', 0, s, t, 0); }

static GLenum last_error;
static void GLAPIENTRY on_error(GLenum e) { last_error = e; }

typedef struct {
  GLUquadric *(*make)(void);
  void (*del)(GLUquadric *);
  void (*cb)(GLUquadric *, GLenum, _GLUfuncptr);
  void (*style)(GLUquadric *, GLenum);
  void (*normals)(GLUquadric *, GLenum);
  void (*orient)(GLUquadric *, GLenum);
  void (*tex)(GLUquadric *, GLboolean);
  void (*sphere)(GLUquadric *, GLdouble, GLint, GLint);
  void (*cylinder)(GLUquadric *, GLdouble, GLdouble, GLdouble, GLint, GLint);
  void (*disk)(GLUquadric *, GLdouble, GLdouble, GLint, GLint);
  void (*pdisk)(GLUquadric *, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble);
} Glu;

static const Glu mesa = {gluNewQuadric, gluDeleteQuadric, gluQuadricCallback, gluQuadricDrawStyle, gluQuadricNormals,
                         gluQuadricOrientation, gluQuadricTexture, gluSphere, gluCylinder, gluDisk, gluPartialDisk};
static const Glu ours = {fp_gluNewQuadric, fp_gluDeleteQuadric, fp_gluQuadricCallback, fp_gluQuadricDrawStyle,
                         fp_gluQuadricNormals, fp_gluQuadricOrientation, fp_gluQuadricTexture, fp_gluSphere,
                         fp_gluCylinder, fp_gluDisk, fp_gluPartialDisk};

typedef struct {
  int shape; /* 0 sphere, 1 cylinder, 2 disk, 3 partial disk */
  double a, b, c, d, e;
  int n1, n2;
  GLenum style, normals, orient;
  GLboolean tex;
} Case;

/* Runs one case on one GLU; returns the recorded calls (caller frees) and the error seen. */
static Call *run(const Glu *g, const Case *k, size_t *n, GLenum *err) {
  ncalls = 0; capacity = 0; calls = NULL; last_error = 0;
  GLUquadric *q = g->make();
  g->cb(q, GLU_ERROR, (_GLUfuncptr)on_error);
  g->style(q, k->style);
  g->normals(q, k->normals);
  g->orient(q, k->orient);
  g->tex(q, k->tex);
  switch (k->shape) {
  case 0: g->sphere(q, k->a, k->n1, k->n2); break;
  case 1: g->cylinder(q, k->a, k->b, k->c, k->n1, k->n2); break;
  case 2: g->disk(q, k->a, k->b, k->n1, k->n2); break;
  default: g->pdisk(q, k->a, k->b, k->n1, k->n2, k->d, k->e); break;
  }
  g->del(q);
  *n = ncalls; *err = last_error;
  Call *out = calls;
  calls = NULL;
  return out;
}

static int failures, cases;

static void check(const Case *k, const char *what) {
  size_t na, nb;
  GLenum ea, eb;
  Call *a = run(&mesa, k, &na, &ea);
  Call *b = run(&ours, k, &nb, &eb);
  ++cases;
  /* A valid shape that records nothing would make the comparison vacuous. */
  int bad = ea != eb || na != nb || (strcmp(what, "shape") == 0 && na == 0);
  size_t at = 0;
  for (; !bad && at < na; ++at)
    if (a[at].kind != b[at].kind || a[at].mode != b[at].mode || memcmp(a[at].v, b[at].v, sizeof a[at].v) != 0) bad = 1;
  if (bad) {
    ++failures;
    if (failures <= 10) {
      printf("MISMATCH %s: shape %d style %u normals %u orient %u tex %d (%g %g %g, %d %d, %g %g): "
             "libGLU %zu calls err 0x%x, fixpipe %zu calls err 0x%x", what, k->shape, k->style, k->normals,
             k->orient, k->tex, k->a, k->b, k->c, k->n1, k->n2, k->d, k->e, na, ea, nb, eb);
      if (at > 0 && at <= na && at <= nb) {
        const Call *x = &a[at - 1], *y = &b[at - 1];
        printf("; first difference at call %zu: %c(%.9g %.9g %.9g) vs %c(%.9g %.9g %.9g)", at - 1, x->kind, x->v[0],
               x->v[1], x->v[2], y->kind, y->v[0], y->v[1], y->v[2]);
      }
      printf("\n");
    }
  }
  free(a);
  free(b);
}

int main(void) {
  const GLenum styles[] = {GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
  const GLenum normals[] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE};
  const GLenum orients[] = {GLU_OUTSIDE, GLU_INSIDE};
  const Case shapes[] = {
      {0, 1.0, 0, 0, 0, 0, 16, 8, 0, 0, 0, 0},    {0, 0.75, 0, 0, 0, 0, 7, 5, 0, 0, 0, 0},
      {0, 2.5, 0, 0, 0, 0, 3, 2, 0, 0, 0, 0},     {0, 1.0, 0, 0, 0, 0, 300, 250, 0, 0, 0, 0},
      {0, 1.0, 0, 0, 0, 0, 4, 9, 0, 0, 0, 0},
      {1, 1.0, 0.5, 2.0, 0, 0, 12, 3, 0, 0, 0, 0}, {1, 0.3, 0.3, 1.7, 0, 0, 5, 1, 0, 0, 0, 0},
      {1, 1.0, 0.0, 1.0, 0, 0, 9, 4, 0, 0, 0, 0}, {1, 0.0, 0.8, 0.0, 0, 0, 6, 2, 0, 0, 0, 0},
      {2, 0.0, 1.0, 0, 0, 0, 16, 3, 0, 0, 0, 0},  {2, 0.4, 1.3, 0, 0, 0, 10, 2, 0, 0, 0, 0},
      {2, 0.7, 0.7, 0, 0, 0, 8, 2, 0, 0, 0, 0},
      {3, 0.2, 1.0, 0, 30.0, 120.0, 12, 3, 0, 0, 0, 0}, {3, 0.0, 1.0, 0, 45.0, -90.0, 7, 2, 0, 0, 0, 0},
      {3, 0.5, 0.5, 0, 10.0, 200.0, 6, 1, 0, 0, 0, 0},  {3, 0.0, 2.0, 0, -20.0, 400.0, 9, 4, 0, 0, 0, 0},
      {3, 0.1, 2.0, 0, 0.0, -500.0, 5, 2, 0, 0, 0, 0}};
  for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; ++s)
    for (int st = 0; st < 4; ++st)
      for (int nm = 0; nm < 3; ++nm)
        for (int o = 0; o < 2; ++o)
          for (int t = 0; t < 2; ++t) {
            Case k = shapes[s];
            k.style = styles[st]; k.normals = normals[nm]; k.orient = orients[o]; k.tex = (GLboolean)t;
            const int flat_garbage = (k.shape == 0 || k.shape == 1) && k.normals == GLU_FLAT &&
                                     (k.style == GLU_POINT || k.style == GLU_SILHOUETTE);
            int sl = k.n1 > 239 ? 239 : k.n1, stk = k.n2 > 239 ? 239 : k.n2;
            const int apex_garbage = k.shape == 0 && k.style == GLU_FILL && k.normals == GLU_SMOOTH && !k.tex && stk > sl;
            if (flat_garbage || apex_garbage) continue;
            check(&k, "shape");
          }
  /* Errors: invalid values reach the callback, nothing is drawn. */
  const Case invalid[] = {{0, -1.0, 0, 0, 0, 0, 8, 8, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0},
                          {0, 1.0, 0, 0, 0, 0, 1, 8, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0},
                          {0, 1.0, 0, 0, 0, 0, 8, 0, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0},
                          {1, -1.0, 1, 1, 0, 0, 8, 2, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0},
                          {1, 0.0, 0.0, 0.0, 0, 0, 8, 2, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0},
                          {2, 1.0, 0.5, 0, 0, 0, 8, 2, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0},
                          {2, 0.0, 0.0, 0, 0, 0, 8, 2, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0},
                          {3, 0.0, 1.0, 0, 0, 90, 8, 0, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, 0}};
  for (size_t i = 0; i < sizeof invalid / sizeof invalid[0]; ++i) check(&invalid[i], "invalid value");
  const Case bad_enum[] = {{0, 1.0, 0, 0, 0, 0, 8, 8, GL_TRIANGLES, GLU_SMOOTH, GLU_OUTSIDE, 0},
                           {0, 1.0, 0, 0, 0, 0, 8, 8, GLU_FILL, GLU_OUTSIDE, GLU_OUTSIDE, 0},
                           {0, 1.0, 0, 0, 0, 0, 8, 8, GLU_FILL, GLU_SMOOTH, GLU_SMOOTH, 0}};
  for (size_t i = 0; i < sizeof bad_enum / sizeof bad_enum[0]; ++i) check(&bad_enum[i], "invalid enum");
  /* The error codes themselves, on our side (check() already compared them with libGLU's). */
  size_t n;
  GLenum e;
  free(run(&ours, &invalid[0], &n, &e));
  if (e != GLU_INVALID_VALUE || n != 0) { printf("expected GLU_INVALID_VALUE and no calls, got 0x%x, %zu calls\n", e, n); ++failures; }
  free(run(&ours, &bad_enum[0], &n, &e));
  if (e != GLU_INVALID_ENUM) { printf("expected GLU_INVALID_ENUM, got 0x%x\n", e); ++failures; }
  printf("%d cases, %d mismatches\n", cases, failures);
  return failures ? 1 : 0;
}
