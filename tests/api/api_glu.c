/*
 * api_glu: the GLU matrix helpers, projection helpers and strings.
 *
 * Every matrix is read back with glGetFloatv and compared with a matrix this file computes on its
 * own, in double, from the definitions in the GLU 1.3 specification, rounded to float once. GLU and
 * GL round intermediate results (gluLookAt works in float, glOrtho/glTranslate/glScale take or compute
 * floats), so a bound is stated next to every comparison that is not exact. Inputs whose arithmetic
 * is exact in float (axis-aligned views, power-of-two sizes) are compared bit for bit.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "api_check.h"

#define W 64
#define H 48

static const double PI = 3.14159265358979323846;

/* Distance in units in the last place between two floats (0 for +0 and -0). */
static long long ulp_distance(float a, float b) {
    int32_t ia, ib;
    memcpy(&ia, &a, sizeof ia);
    memcpy(&ib, &b, sizeof ib);
    if (ia < 0) ia = INT32_MIN - ia;
    if (ib < 0) ib = INT32_MIN - ib;
    return llabs((long long)ia - (long long)ib);
}

/* Compares the current matrix of `pname` with `want` (column-major, double): an entry passes if it
   is within `ulps` ulp of (float)want or within the absolute tolerance of its column (abs_tol for
   columns 0-2, abs_tol_col3 for the translation column). All zero means bit-exact. */
static void check_matrix_cols(const char *what, GLenum pname, const double want[16], long long ulps, double abs_tol,
                              double abs_tol_col3) {
    GLfloat got[16];
    int i;
    char line[256];
    for (i = 0; i < 16; ++i) got[i] = -12345.0f;
    glGetFloatv(pname, got);
    for (i = 0; i < 16; ++i) {
        const float expect = (float)want[i];
        const long long d = ulp_distance(expect, got[i]);
        const double diff = fabs((double)got[i] - want[i]);
        const double tol = i >= 12 ? abs_tol_col3 : abs_tol;
        ++api_checks;
        if (d > ulps && diff > tol) {
            snprintf(line, sizeof line,
                     "%s: element [col %d][row %d]: expected %.9g (%a), got %.9g (%a), %lld ulp apart (allowed %lld "
                     "ulp or %.3g)",
                     what, i / 4, i % 4, (double)expect, (double)expect, (double)got[i], (double)got[i], d, ulps,
                     tol);
            api_fail_line(line);
        }
    }
}

static void check_matrix(const char *what, GLenum pname, const double want[16], long long ulps, double abs_tol) {
    check_matrix_cols(what, pname, want, ulps, abs_tol, abs_tol);
}

static void identity(double m[16]) {
    int i;
    for (i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0 : 0.0;
}

/* r = a * b (column-major GL matrices). */
static void mat_mul(const double a[16], const double b[16], double r[16]) {
    double t[16];
    int c, row, k;
    for (c = 0; c < 4; ++c) {
        for (row = 0; row < 4; ++row) {
            double s = 0.0;
            for (k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
            t[c * 4 + row] = s;
        }
    }
    memcpy(r, t, sizeof t);
}

static void normalize3(double v[3]) {
    const double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
}

static void cross3(const double a[3], const double b[3], double r[3]) {
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* The GLU 1.3 definition of gluLookAt: rows s, u, -f of the rotation, then a translation by -eye. */
static void reference_look_at(const double eye[3], const double centre[3], const double up[3], double m[16]) {
    double f[3], s[3], u[3], upn[3];
    int i;
    for (i = 0; i < 3; ++i) f[i] = centre[i] - eye[i];
    normalize3(f);
    memcpy(upn, up, sizeof upn);
    normalize3(upn);
    cross3(f, upn, s);
    normalize3(s);
    cross3(s, f, u);
    identity(m);
    for (i = 0; i < 3; ++i) {
        m[i * 4 + 0] = s[i];
        m[i * 4 + 1] = u[i];
        m[i * 4 + 2] = -f[i];
    }
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = (f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]);
}

static void look_at_case(const char *what, double ex, double ey, double ez, double cx, double cy, double cz, double ux,
                         double uy, double uz, double rot_tol, double trans_tol) {
    const double eye[3] = {ex, ey, ez}, centre[3] = {cx, cy, cz}, up[3] = {ux, uy, uz};
    double want[16];
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(ex, ey, ez, cx, cy, cz, ux, uy, uz);
    reference_look_at(eye, centre, up, want);
    check_matrix_cols(what, GL_MODELVIEW_MATRIX, want, 0, rot_tol, trans_tol);
}

static void check_look_at(void) {
    double want[16], pre[16];

    /* Axis-aligned views: every intermediate is exact, so the matrix is exact. */
    look_at_case("gluLookAt default view from z=5", 0, 0, 5, 0, 0, 0, 0, 1, 0, 0.0, 0.0);
    look_at_case("gluLookAt eye (1,2,3) looking down -z, long up vector", 1, 2, 3, 1, 2, -7, 0, 3, 0, 0.0, 0.0);
    look_at_case("gluLookAt looking down -x, up +z", 0, 0, 0, -2, 0, 0, 0, 0, 1, 0.0, 0.0);
    look_at_case("gluLookAt looking down +y from (4,-8,2), up -x", 4, -8, 2, 4, 8, 2, -1, 0, 0, 0.0, 0.0);

    /*
     * General views. GLU computes the rotation in float: a float normalisation of the view vector,
     * a cross product, a second normalisation and a second cross product, each entry going through
     * about 8 roundings of relative size 2^-24 (6e-8) on values of magnitude <= 1: 5e-7 bounds
     * the rotation. The translation column is then a float product of the rotation with -eye, so
     * its error is the rotation's times |eye|_1 plus three roundings of the result: 5e-7 *
     * |eye|_1 + 3 * 2^-24 * |t|, written out per case below. Measured on Mesa: rotation <= 6e-8,
     * translation <= 1.0e-6 (case 2, |eye|_1 = 20).
     */
    look_at_case("gluLookAt general view 1", 1, 2, 3, 4, -2, 8, 0.3, 1, -0.2, 5e-7, 5e-7 * 6 + 3 * 6e-8 * 4);
    look_at_case("gluLookAt general view 2", -6, 5, 9, 0.5, 0.25, -1, 0, 1, 0, 5e-7, 5e-7 * 20 + 3 * 6e-8 * 12);
    look_at_case("gluLookAt general view 3", 10, 0.5, -3, -2, 1.5, 4, 0.1, 0.2, 0.9, 5e-7, 5e-7 * 13.5 + 3 * 6e-8 * 11);

    /* gluLookAt multiplies onto the current matrix: a power-of-two scale first, exact product. */
    glLoadIdentity();
    glScalef(2.0f, 4.0f, 0.5f);
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    identity(pre);
    pre[0] = 2.0;
    pre[5] = 4.0;
    pre[10] = 0.5;
    {
        const double e[3] = {0, 0, 5}, c[3] = {0, 0, 0}, u[3] = {0, 1, 0};
        double la[16];
        reference_look_at(e, c, u, la);
        mat_mul(pre, la, want);
    }
    check_matrix("gluLookAt after glScalef(2, 4, 0.5)", GL_MODELVIEW_MATRIX, want, 0, 0.0);
    check_int("gluLookAt raises no GL error", GL_NO_ERROR, glGetError());
    glLoadIdentity();
}

/* The GLU 1.3 definition: f = cot(fovy / 2). */
static void reference_perspective(double fovy, double aspect, double zn, double zf, double m[16]) {
    const double f = 1.0 / tan(fovy * PI / 360.0);
    int i;
    for (i = 0; i < 16; ++i) m[i] = 0.0;
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (zf + zn) / (zn - zf);
    m[11] = -1.0;
    m[14] = 2.0 * zf * zn / (zn - zf);
}

static void check_perspective(void) {
    static const double cases[][4] = {{90, 1, 1, 100}, {60, 4.0 / 3.0, 0.1, 1000}, {45, 1.5, 2, 3},
                                      {120, 0.5, 0.01, 10}, {10, 2, 5, 50}};
    double want[16], before[16];
    unsigned i;
    char what[128];
    glMatrixMode(GL_PROJECTION);
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        glLoadIdentity();
        gluPerspective(cases[i][0], cases[i][1], cases[i][2], cases[i][3]);
        reference_perspective(cases[i][0], cases[i][1], cases[i][2], cases[i][3], want);
        snprintf(what, sizeof what, "gluPerspective(%g, %g, %g, %g)", cases[i][0], cases[i][1], cases[i][2],
                 cases[i][3]);
        /* GLU builds the matrix in double (cos/sin instead of 1/tan: a few double ulps apart) and GL
           stores it as float: at most 1 float ulp from the correctly rounded value. */
        check_matrix(what, GL_PROJECTION_MATRIX, want, 1, 0.0);
    }
    check_int("gluPerspective raises no GL error", GL_NO_ERROR, glGetError());

    /* Degenerate input leaves the matrix untouched and raises no GL error. */
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    identity(before);
    before[12] = 1.0;
    before[13] = 2.0;
    before[14] = 3.0;
    gluPerspective(60, 1, 5, 5);
    check_matrix("gluPerspective with zNear == zFar leaves the matrix", GL_PROJECTION_MATRIX, before, 0, 0.0);
    gluPerspective(0, 1, 1, 10);
    check_matrix("gluPerspective with fovy 0 leaves the matrix", GL_PROJECTION_MATRIX, before, 0, 0.0);
    gluPerspective(60, 0, 1, 10);
    check_matrix("gluPerspective with aspect 0 leaves the matrix", GL_PROJECTION_MATRIX, before, 0, 0.0);
    check_int("degenerate gluPerspective raises no GL error", GL_NO_ERROR, glGetError());

    /* Multiplies onto the current matrix: with a translation first, the product is exact here. */
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    gluPerspective(90, 1, 1, 3);
    reference_perspective(90, 1, 1, 3, want);
    {
        double t[16];
        identity(t);
        t[14] = -4.0;
        mat_mul(t, want, want);
    }
    check_matrix("glTranslatef(0, 0, -4) then gluPerspective(90, 1, 1, 3)", GL_PROJECTION_MATRIX, want, 1, 0.0);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void reference_ortho(double l, double r, double b, double t, double n, double f, double m[16]) {
    identity(m);
    m[0] = 2.0 / (r - l);
    m[5] = 2.0 / (t - b);
    m[10] = -2.0 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
}

static void check_ortho2d(void) {
    static const double cases[][4] = {{0, 64, 0, 48}, {-1, 1, -1, 1}, {-3.5, 10.25, 2, -6}, {100, 0.5, -7.75, 33}};
    double want[16];
    unsigned i;
    char what[128];
    glMatrixMode(GL_PROJECTION);
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        glLoadIdentity();
        gluOrtho2D(cases[i][0], cases[i][1], cases[i][2], cases[i][3]);
        reference_ortho(cases[i][0], cases[i][1], cases[i][2], cases[i][3], -1, 1, want);
        snprintf(what, sizeof what, "gluOrtho2D(%g, %g, %g, %g)", cases[i][0], cases[i][1], cases[i][2], cases[i][3]);
        /* The inputs are floats whose sums and differences are exact, so each entry is one
           division: 1 ulp allows for GL dividing in float instead of double. */
        check_matrix(what, GL_PROJECTION_MATRIX, want, 1, 0.0);
    }
    check_int("gluOrtho2D raises no GL error", GL_NO_ERROR, glGetError());

    /* left == right reaches glOrtho, which rejects it: INVALID_VALUE, matrix unchanged. */
    glLoadIdentity();
    gluOrtho2D(1, 1, 0, 1);
    check_int("gluOrtho2D(1, 1, 0, 1) -> glOrtho error", GL_INVALID_VALUE, glGetError());
    identity(want);
    check_matrix("gluOrtho2D(1, 1, 0, 1) leaves the matrix", GL_PROJECTION_MATRIX, want, 0, 0.0);
    glMatrixMode(GL_MODELVIEW);
}

static void check_pick_matrix(void) {
    GLint vp[4] = {0, 0, W, H};
    GLint vp2[4] = {10, -20, 300, 200};
    double want[16];
    glMatrixMode(GL_PROJECTION);

    /* Pick box 4x2 centred on window (16, 8) of a 64x48 viewport: scale (16, 24), translation
       ((64 - 2 * 16) / 4, (48 - 2 * 8) / 2) = (8, 16); all exact. */
    glLoadIdentity();
    gluPickMatrix(16, 8, 4, 2, vp);
    identity(want);
    want[0] = 64.0 / 4.0;
    want[5] = 48.0 / 2.0;
    want[12] = (64.0 - 2.0 * 16.0) / 4.0;
    want[13] = (48.0 - 2.0 * 8.0) / 2.0;
    check_matrix("gluPickMatrix(16, 8, 4, 2, {0, 0, 64, 48})", GL_PROJECTION_MATRIX, want, 0, 0.0);

    /* Offset viewport, non-integral centre and size: GLU computes in double and hands floats to
       glTranslatef/glScalef, so each entry is the double value rounded once (1 ulp slack for the
       double-then-float rounding of a different but equivalent formula). */
    glLoadIdentity();
    gluPickMatrix(123.25, 17.5, 3.5, 7.0, vp2);
    identity(want);
    want[0] = 300.0 / 3.5;
    want[5] = 200.0 / 7.0;
    want[12] = (300.0 + 2.0 * (10.0 - 123.25)) / 3.5;
    want[13] = (200.0 + 2.0 * (-20.0 - 17.5)) / 7.0;
    check_matrix("gluPickMatrix(123.25, 17.5, 3.5, 7, {10, -20, 300, 200})", GL_PROJECTION_MATRIX, want, 1, 0.0);

    /* What a pick matrix is for: the pick box's right/top edges (x + dx/2, y + dy/2) under the
       original projection land on the viewport's right/top edges under pick * projection. */
    {
        GLdouble proj[16], model[16];
        GLdouble wx, wy, wz;
        glLoadIdentity();
        gluPickMatrix(20, 12, 8, 4, vp);
        glOrtho(0, W, 0, H, -1, 1);
        glGetDoublev(GL_PROJECTION_MATRIX, proj);
        identity(model);
        check_int("gluProject through pick * ortho", GL_TRUE,
                  gluProject(24, 14, 0, model, proj, vp, &wx, &wy, &wz));
        /* The float matrices make this exact: all values are small powers of two and integers. */
        check_double_exact("pick box right edge -> viewport right edge", (double)W, wx);
        check_double_exact("pick box top edge -> viewport top edge", (double)H, wy);
        check_int("gluProject through pick * ortho (centre)", GL_TRUE,
                  gluProject(20, 12, 0, model, proj, vp, &wx, &wy, &wz));
        check_double_exact("pick centre -> viewport centre x", W / 2.0, wx);
        check_double_exact("pick centre -> viewport centre y", H / 2.0, wy);
    }

    /* An empty or inverted box leaves the matrix alone. */
    glLoadIdentity();
    gluPickMatrix(5, 5, 0, 3, vp);
    gluPickMatrix(5, 5, 3, -1, vp);
    identity(want);
    check_matrix("gluPickMatrix with delX 0 / delY < 0 leaves the matrix", GL_PROJECTION_MATRIX, want, 0, 0.0);
    check_int("gluPickMatrix raises no GL error", GL_NO_ERROR, glGetError());
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void check_project(void) {
    double ident[16], model[16], proj[16], m2[16];
    const GLint vp[4] = {0, 0, W, H};
    const GLint vp_off[4] = {8, -4, 32, 16};
    GLdouble x, y, z;
    int i;
    char what[160];
    identity(ident);

    /* Identity matrices: NDC (-1..1) to the viewport; z in [0, 1]. All exact. */
    check_int("gluProject identity (0,0,0)", GL_TRUE, gluProject(0, 0, 0, ident, ident, vp, &x, &y, &z));
    check_double_exact("gluProject identity (0,0,0) x", 32.0, x);
    check_double_exact("gluProject identity (0,0,0) y", 24.0, y);
    check_double_exact("gluProject identity (0,0,0) z", 0.5, z);
    check_int("gluProject identity (1,1,1)", GL_TRUE, gluProject(1, 1, 1, ident, ident, vp, &x, &y, &z));
    check_double_exact("gluProject identity (1,1,1) x", 64.0, x);
    check_double_exact("gluProject identity (1,1,1) y", 48.0, y);
    check_double_exact("gluProject identity (1,1,1) z", 1.0, z);
    check_int("gluProject offset viewport", GL_TRUE,
              gluProject(-0.5, 0.25, -1, ident, ident, vp_off, &x, &y, &z));
    check_double_exact("gluProject offset viewport x", 8.0 + 0.25 * 32.0, x);
    check_double_exact("gluProject offset viewport y", -4.0 + 0.625 * 16.0, y);
    check_double_exact("gluProject offset viewport z", 0.0, z);

    /* Model: scale 2 then translate (1, -2, 4); projection: z' = -2z - 4w, w' = -z. Both have
       power-of-two determinants, so the 4x4 inverse and everything below is exact. */
    identity(model);
    model[0] = model[5] = model[10] = 2.0;
    model[12] = 1.0;
    model[13] = -2.0;
    model[14] = 4.0;
    for (i = 0; i < 16; ++i) proj[i] = 0.0;
    proj[0] = 1.0;
    proj[5] = 1.0;
    proj[10] = -2.0;
    proj[11] = -1.0;
    proj[14] = -4.0;
    /* obj (0.5, 1.5, -3): eye (2, 1, -2), clip (2, 1, 0, 2), ndc (1, 0.5, 0). */
    check_int("gluProject perspective", GL_TRUE, gluProject(0.5, 1.5, -3, model, proj, vp, &x, &y, &z));
    check_double_exact("gluProject perspective x", 64.0, x);
    check_double_exact("gluProject perspective y", 36.0, y);
    check_double_exact("gluProject perspective z", 0.5, z);

    /* gluUnProject inverts that exactly. */
    check_int("gluUnProject perspective", GL_TRUE, gluUnProject(64, 36, 0.5, model, proj, vp, &x, &y, &z));
    check_double_exact("gluUnProject perspective x", 0.5, x);
    check_double_exact("gluUnProject perspective y", 1.5, y);
    check_double_exact("gluUnProject perspective z", -3.0, z);
    check_int("gluUnProject identity", GL_TRUE, gluUnProject(16, 30, 0, ident, ident, vp, &x, &y, &z));
    check_double_exact("gluUnProject identity x", -0.5, x);
    check_double_exact("gluUnProject identity y", 0.25, y);
    check_double_exact("gluUnProject identity z", -1.0, z);

    /* Round trips through a general modelview and perspective projection. Both directions work in
       double with a 4x4 inverse; condition numbers here are below 1e3, so 1e-9 relative to the
       coordinate's magnitude (plus 1e-9 absolute) is loose for double (2e-16). */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1, 2, 3, 4, -2, 8, 0.3, 1, -0.2);
    glRotatef(37.0f, 1.0f, 2.0f, 3.0f);
    glGetDoublev(GL_MODELVIEW_MATRIX, model);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 4.0 / 3.0, 0.5, 40);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 20; ++i) {
        const double o[3] = {-2.0 + 0.37 * i, 1.5 - 0.21 * i, 3.0 + 0.13 * i};
        GLdouble wx, wy, wz, bx, by, bz;
        snprintf(what, sizeof what, "round trip %d: gluProject", i);
        check_int(what, GL_TRUE, gluProject(o[0], o[1], o[2], model, proj, vp, &wx, &wy, &wz));
        snprintf(what, sizeof what, "round trip %d: gluUnProject", i);
        check_int(what, GL_TRUE, gluUnProject(wx, wy, wz, model, proj, vp, &bx, &by, &bz));
        snprintf(what, sizeof what, "round trip %d: (%g, %g, %g) came back as (%.17g, %.17g, %.17g)", i, o[0], o[1],
                 o[2], bx, by, bz);
        check_true(what, fabs(bx - o[0]) <= 1e-9 * (1 + fabs(o[0])) && fabs(by - o[1]) <= 1e-9 * (1 + fabs(o[1])) &&
                             fabs(bz - o[2]) <= 1e-9 * (1 + fabs(o[2])));
    }

    /* Failures: w == 0 after projection, singular matrices. The outputs are not written. */
    for (i = 0; i < 16; ++i) m2[i] = ident[i];
    m2[15] = 0.0; /* w' = 0 for points with w = 1 */
    x = y = z = -99.0;
    check_int("gluProject with clip w == 0 returns GL_FALSE", GL_FALSE,
              gluProject(1, 2, 3, ident, m2, vp, &x, &y, &z));
    check_true("gluProject failure leaves the outputs", x == -99.0 && y == -99.0 && z == -99.0);
    check_int("gluUnProject with a singular projection returns GL_FALSE", GL_FALSE,
              gluUnProject(1, 2, 0.5, ident, m2, vp, &x, &y, &z));
    for (i = 0; i < 16; ++i) m2[i] = 0.0;
    check_int("gluUnProject with a zero modelview returns GL_FALSE", GL_FALSE,
              gluUnProject(1, 2, 0.5, m2, ident, vp, &x, &y, &z));
    {
        /* Rank 3: the second column is twice the first. */
        const double rank3[16] = {1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        check_int("gluUnProject with a rank-3 modelview returns GL_FALSE", GL_FALSE,
                  gluUnProject(1, 2, 0.5, rank3, ident, vp, &x, &y, &z));
    }
    {
        /* Projection x' = x, y' = y, z' = -2z - 3w, w' = -z: its inverse sends NDC (0, 0, 2, 1)
           (window z 1.5) to w = (2 - 2) / -3 = 0, computed exactly (integer cofactors, det -3). */
        double p[16];
        for (i = 0; i < 16; ++i) p[i] = 0.0;
        p[0] = p[5] = 1.0;
        p[10] = -2.0;
        p[11] = -1.0;
        p[14] = -3.0;
        check_int("gluUnProject to object w == 0 returns GL_FALSE", GL_FALSE,
                  gluUnProject(32, 24, 1.5, ident, p, vp, &x, &y, &z));
    }
    check_true("gluUnProject failures leave the outputs", x == -99.0 && y == -99.0 && z == -99.0);
    check_int("gluProject/gluUnProject raise no GL error", GL_NO_ERROR, glGetError());
}

static void check_string(const char *what, const char *want, const GLubyte *got) {
    char line[256];
    ++api_checks;
    if (want == NULL ? got != NULL : (got == NULL || strcmp(want, (const char *)got) != 0)) {
        snprintf(line, sizeof line, "%s: expected %s%s%s, got %s%s%s", what, want ? "\"" : "", want ? want : "NULL",
                 want ? "\"" : "", got ? "\"" : "", got ? (const char *)got : "NULL", got ? "\"" : "");
        api_fail_line(line);
    }
}

static void check_strings(void) {
    check_string("gluErrorString(GL_NO_ERROR)", "no error", gluErrorString(GL_NO_ERROR));
    check_string("gluErrorString(GL_INVALID_ENUM)", "invalid enumerant", gluErrorString(GL_INVALID_ENUM));
    check_string("gluErrorString(GL_INVALID_VALUE)", "invalid value", gluErrorString(GL_INVALID_VALUE));
    check_string("gluErrorString(GL_INVALID_OPERATION)", "invalid operation", gluErrorString(GL_INVALID_OPERATION));
    check_string("gluErrorString(GL_STACK_OVERFLOW)", "stack overflow", gluErrorString(GL_STACK_OVERFLOW));
    check_string("gluErrorString(GL_STACK_UNDERFLOW)", "stack underflow", gluErrorString(GL_STACK_UNDERFLOW));
    check_string("gluErrorString(GL_OUT_OF_MEMORY)", "out of memory", gluErrorString(GL_OUT_OF_MEMORY));
    check_string("gluErrorString(GL_INVALID_FRAMEBUFFER_OPERATION)", "invalid framebuffer operation",
                 gluErrorString(0x0506));
    check_string("gluErrorString(GL_TABLE_TOO_LARGE)", "table too large", gluErrorString(0x8031));
    check_string("gluErrorString(0x0507)", NULL, gluErrorString(0x0507));
    check_string("gluErrorString(GLU_INVALID_ENUM)", "invalid enumerant", gluErrorString(GLU_INVALID_ENUM));
    check_string("gluErrorString(GLU_INVALID_VALUE)", "invalid value", gluErrorString(GLU_INVALID_VALUE));
    check_string("gluErrorString(GLU_OUT_OF_MEMORY)", "out of memory", gluErrorString(GLU_OUT_OF_MEMORY));
    check_string("gluErrorString(GLU_INCOMPATIBLE_GL_VERSION)", "incompatible gl version",
                 gluErrorString(GLU_INCOMPATIBLE_GL_VERSION));
    check_string("gluErrorString(GLU_INVALID_OPERATION)", "invalid operation", gluErrorString(GLU_INVALID_OPERATION));
    check_string("gluErrorString(0x1234)", NULL, gluErrorString(0x1234));
    check_string("gluErrorString(GLU_INVALID_OPERATION + 1)", NULL, gluErrorString(GLU_INVALID_OPERATION + 1));

    check_string("gluGetString(GLU_VERSION)", "1.3", gluGetString(GLU_VERSION));
    check_true("gluGetString(GLU_EXTENSIONS) is a string", gluGetString(GLU_EXTENSIONS) != NULL);
    check_string("gluGetString(0)", NULL, gluGetString(0));
    check_string("gluGetString(GL_VERSION) (a GL name, not a GLU one)", NULL, gluGetString(GL_VERSION));
    check_int("GLU string queries raise no GL error", GL_NO_ERROR, glGetError());
}

int main(void) {
    static unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!check_true("OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL)", ctx != NULL)) {
        return api_finish("api_glu");
    }
    check_int("OSMesaMakeCurrent", GL_TRUE, OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H));

    check_look_at();
    check_perspective();
    check_ortho2d();
    check_pick_matrix();
    check_project();
    check_strings();

    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_finish("api_glu");
}
