/*
 * api_matrices: the matrix commands (glLoadIdentity, glLoadMatrix, glMultMatrix, the transpose
 * variants, glTranslate, glRotate, glScale, glFrustum, glOrtho; float and double variants) read
 * back with glGetFloatv and glGetDoublev and compared with matrices computed here in double.
 *
 * Matrices are stored in float (as Mesa does): a double argument reads back as the double rounded
 * to float. Where the float arithmetic is exact (integers, powers of two, axis-aligned unit
 * vectors) the comparison is bit-exact; elsewhere a bound derived from the float operations
 * involved is stated next to the check.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "api_check.h"

#define W 16
#define H 16

static const double PI = 3.14159265358979323846;
static const double U = 1.0 / 16777216.0; /* 2^-24: unit roundoff of float */

static long long ulp_distance(float a, float b) {
    int32_t ia, ib;
    memcpy(&ia, &a, sizeof ia);
    memcpy(&ib, &b, sizeof ib);
    if (ia < 0) ia = INT32_MIN - ia;
    if (ib < 0) ib = INT32_MIN - ib;
    return llabs((long long)ia - (long long)ib);
}

static void identity(double m[16]) {
    int i;
    for (i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0 : 0.0;
}

/* r = a * b (column-major), in double. Also returns, in mag, sum_k |a_ik| |b_kj| per entry. */
static void mat_mul(const double a[16], const double b[16], double r[16], double mag[16]) {
    double t[16], s[16];
    int c, row, k;
    for (c = 0; c < 4; ++c) {
        for (row = 0; row < 4; ++row) {
            double sum = 0.0, abs_sum = 0.0;
            for (k = 0; k < 4; ++k) {
                sum += a[k * 4 + row] * b[c * 4 + k];
                abs_sum += fabs(a[k * 4 + row] * b[c * 4 + k]);
            }
            t[c * 4 + row] = sum;
            s[c * 4 + row] = abs_sum;
        }
    }
    memcpy(r, t, sizeof t);
    if (mag) memcpy(mag, s, sizeof s);
}

/*
 * Compares the current matrix `pname` with want: an entry passes when it is within `ulps` ulp of
 * (float)want[i] or within tol[i] (tol may be NULL: no absolute tolerance). Both glGetFloatv and
 * glGetDoublev are read; the double read-back must be exactly the float one widened.
 */
static void check_matrix_tol(const char *what, GLenum pname, const double want[16], long long ulps,
                             const double *tol) {
    GLfloat got[16];
    GLdouble got_d[16];
    int i;
    char line[320];
    for (i = 0; i < 16; ++i) {
        got[i] = -12345.0f;
        got_d[i] = -12345.0;
    }
    glGetFloatv(pname, got);
    glGetDoublev(pname, got_d);
    for (i = 0; i < 16; ++i) {
        const float expect = (float)want[i];
        const long long d = ulp_distance(expect, got[i]);
        const double diff = fabs((double)got[i] - want[i]);
        const double allowed = tol ? tol[i] : 0.0;
        ++api_checks;
        if (d > ulps && !(diff <= allowed)) {
            snprintf(line, sizeof line,
                     "%s: [col %d][row %d] expected %.9g (%a), got %.9g (%a): %lld ulp / %.3g apart (allowed %lld ulp "
                     "or %.3g)",
                     what, i / 4, i % 4, (double)expect, (double)expect, (double)got[i], (double)got[i], d, diff, ulps,
                     allowed);
            api_fail_line(line);
        }
        ++api_checks;
        if (memcmp(&got_d[i], &(double){(double)got[i]}, sizeof(double)) != 0) {
            snprintf(line, sizeof line, "%s: [col %d][row %d] glGetDoublev %.17g is not glGetFloatv's %.9g widened",
                     what, i / 4, i % 4, got_d[i], (double)got[i]);
            api_fail_line(line);
        }
    }
}

static void check_matrix(const char *what, GLenum pname, const double want[16], long long ulps) {
    check_matrix_tol(what, pname, want, ulps, NULL);
}

static const double M_A[16] = {1, 2, 3, 4, -1, 0.5, 2, -3, 4, -2, 1, 0.25, 8, -4, 2, 1};
static const double M_B[16] = {2, 0, -1, 1, 3, 1, 0.5, -2, -4, 2, 1, 0, 1, 1, -1, 2};

static void check_load_mult(void) {
    GLfloat af[16], tf[16];
    GLdouble ad[16], td[16], want[16], dec[16];
    int i, r, c;

    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 16; ++i) {
        af[i] = (GLfloat)M_A[i];
        ad[i] = M_A[i];
    }
    for (r = 0; r < 4; ++r)
        for (c = 0; c < 4; ++c) {
            tf[r * 4 + c] = (GLfloat)M_A[c * 4 + r];
            td[r * 4 + c] = M_A[c * 4 + r];
        }

    glLoadMatrixf(af);
    check_matrix("glLoadMatrixf", GL_MODELVIEW_MATRIX, M_A, 0);
    glLoadIdentity();
    identity(want);
    check_matrix("glLoadIdentity after glLoadMatrixf", GL_MODELVIEW_MATRIX, want, 0);
    glLoadMatrixd(ad);
    check_matrix("glLoadMatrixd", GL_MODELVIEW_MATRIX, M_A, 0);
    glLoadIdentity();
    glLoadTransposeMatrixf(tf);
    check_matrix("glLoadTransposeMatrixf", GL_MODELVIEW_MATRIX, M_A, 0);
    glLoadIdentity();
    glLoadTransposeMatrixd(td);
    check_matrix("glLoadTransposeMatrixd", GL_MODELVIEW_MATRIX, M_A, 0);

    /* Doubles are stored as floats: 0.1 reads back as 0.1f, through both getters. */
    for (i = 0; i < 16; ++i) dec[i] = 0.1 * (i + 1);
    glLoadMatrixd(dec);
    check_matrix("glLoadMatrixd(0.1 * k) stored as floats", GL_MODELVIEW_MATRIX, dec, 0);

    /* glMultMatrix post-multiplies: current = current * M. Small integers and halves: exact. */
    mat_mul(M_A, M_B, want, NULL);
    for (i = 0; i < 16; ++i) {
        af[i] = (GLfloat)M_B[i];
        ad[i] = M_B[i];
    }
    for (r = 0; r < 4; ++r)
        for (c = 0; c < 4; ++c) {
            tf[r * 4 + c] = (GLfloat)M_B[c * 4 + r];
            td[r * 4 + c] = M_B[c * 4 + r];
        }
    glLoadMatrixd(M_A);
    glMultMatrixf(af);
    check_matrix("glMultMatrixf (A * B)", GL_MODELVIEW_MATRIX, want, 0);
    glLoadMatrixd(M_A);
    glMultMatrixd(ad);
    check_matrix("glMultMatrixd (A * B)", GL_MODELVIEW_MATRIX, want, 0);
    glLoadMatrixd(M_A);
    glMultTransposeMatrixf(tf);
    check_matrix("glMultTransposeMatrixf (A * B)", GL_MODELVIEW_MATRIX, want, 0);
    glLoadMatrixd(M_A);
    glMultTransposeMatrixd(td);
    check_matrix("glMultTransposeMatrixd (A * B)", GL_MODELVIEW_MATRIX, want, 0);

    /* General values: each entry is a 4-term float dot product of float inputs; its error is at
       most 4 * 2^-24 * sum |a_ik b_kj| (the standard bound gamma_4 for a length-4 dot product). */
    {
        double ga[16], gb[16], mag[16], tol[16];
        GLfloat fa[16], fb[16];
        for (i = 0; i < 16; ++i) {
            fa[i] = (GLfloat)(0.37 * i - 2.1 + 1.0 / (i + 1));
            fb[i] = (GLfloat)(1.3 - 0.29 * i + 0.7 / (i + 2));
            ga[i] = fa[i];
            gb[i] = fb[i];
        }
        mat_mul(ga, gb, want, mag);
        for (i = 0; i < 16; ++i) tol[i] = 4.0 * U * mag[i] / (1.0 - 4.0 * U);
        glLoadMatrixf(fa);
        glMultMatrixf(fb);
        check_matrix_tol("glMultMatrixf general values", GL_MODELVIEW_MATRIX, want, 0, tol);
    }
    glLoadIdentity();
}

static void check_translate_scale(void) {
    double want[16], t[16], s[16];
    glMatrixMode(GL_MODELVIEW);

    glLoadIdentity();
    glTranslatef(1.5f, -2.0f, 4.0f);
    identity(want);
    want[12] = 1.5;
    want[13] = -2.0;
    want[14] = 4.0;
    check_matrix("glTranslatef(1.5, -2, 4)", GL_MODELVIEW_MATRIX, want, 0);
    glLoadIdentity();
    glTranslated(1.5, -2.0, 4.0);
    check_matrix("glTranslated(1.5, -2, 4)", GL_MODELVIEW_MATRIX, want, 0);
    glLoadIdentity();
    glTranslated(0.1, 0.2, 0.3);
    want[12] = 0.1;
    want[13] = 0.2;
    want[14] = 0.3;
    check_matrix("glTranslated(0.1, 0.2, 0.3) stored as floats", GL_MODELVIEW_MATRIX, want, 0);

    glLoadIdentity();
    glScalef(2.0f, 0.5f, -4.0f);
    identity(want);
    want[0] = 2.0;
    want[5] = 0.5;
    want[10] = -4.0;
    check_matrix("glScalef(2, 0.5, -4)", GL_MODELVIEW_MATRIX, want, 0);
    glLoadIdentity();
    glScaled(2.0, 0.5, -4.0);
    check_matrix("glScaled(2, 0.5, -4)", GL_MODELVIEW_MATRIX, want, 0);

    /* Order: scale then translate gives S * T (the translation is scaled); the reverse does not. */
    identity(s);
    s[0] = 2.0;
    s[5] = 4.0;
    s[10] = 8.0;
    identity(t);
    t[12] = 1.0;
    t[13] = -1.0;
    t[14] = 0.5;
    glLoadIdentity();
    glScalef(2.0f, 4.0f, 8.0f);
    glTranslatef(1.0f, -1.0f, 0.5f);
    mat_mul(s, t, want, NULL);
    check_matrix("glScalef(2, 4, 8) then glTranslatef(1, -1, 0.5) = S * T", GL_MODELVIEW_MATRIX, want, 0);
    glLoadIdentity();
    glTranslated(1.0, -1.0, 0.5);
    glScaled(2.0, 4.0, 8.0);
    mat_mul(t, s, want, NULL);
    check_matrix("glTranslated then glScaled = T * S", GL_MODELVIEW_MATRIX, want, 0);

    /* Onto a general matrix: translate/scale by powers of two keep every product exact here. */
    glLoadMatrixd(M_A);
    glScalef(0.5f, 2.0f, 4.0f);
    glTranslatef(2.0f, 0.25f, -1.0f);
    identity(s);
    s[0] = 0.5;
    s[5] = 2.0;
    s[10] = 4.0;
    identity(t);
    t[12] = 2.0;
    t[13] = 0.25;
    t[14] = -1.0;
    mat_mul(M_A, s, want, NULL);
    mat_mul(want, t, want, NULL);
    check_matrix("A * S * T", GL_MODELVIEW_MATRIX, want, 0);
    glLoadIdentity();
}

/* The GL definition of glRotate: rotation by `deg` about the normalised axis (x, y, z). */
static void reference_rotate(double deg, double x, double y, double z, double m[16]) {
    const double len = sqrt(x * x + y * y + z * z);
    const double a = deg * PI / 180.0, c = cos(a), s = sin(a);
    x /= len;
    y /= len;
    z /= len;
    identity(m);
    m[0] = x * x * (1 - c) + c;
    m[1] = y * x * (1 - c) + z * s;
    m[2] = x * z * (1 - c) - y * s;
    m[4] = x * y * (1 - c) - z * s;
    m[5] = y * y * (1 - c) + c;
    m[6] = y * z * (1 - c) + x * s;
    m[8] = x * z * (1 - c) + y * s;
    m[9] = y * z * (1 - c) - x * s;
    m[10] = z * z * (1 - c) + c;
}

static void rotate_case(const char *what, double deg, double x, double y, double z, int use_double, double in_plane_tol) {
    double want[16], tol[16];
    int i;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (use_double) {
        glRotated(deg, x, y, z);
    } else {
        glRotatef((GLfloat)deg, (GLfloat)x, (GLfloat)y, (GLfloat)z);
    }
    reference_rotate(deg, x, y, z, want);
    /* The upper 3x3 gets in_plane_tol; the fourth row and column (exactly 0 and 1) must be exact. */
    for (i = 0; i < 16; ++i) tol[i] = (i % 4 == 3 || i >= 12) ? 0.0 : in_plane_tol;
    check_matrix_tol(what, GL_MODELVIEW_MATRIX, want, 0, tol);
}

static void check_rotate(void) {
    double want[16];
    /*
     * Axis-aligned quarter and half turns. The unit entries and the entries off the rotation plane
     * are exact; the cosine (or sine) that should be 0 is computed from the angle in radians
     * rounded to float, and cos(float(pi/2)) = -4.4e-8, sin(float(pi)) = 8.7e-8 (Mesa returns exactly
     * these): the in-plane entries are allowed 2^-23 (1.2e-7).
     */
    rotate_case("glRotatef(90, 0, 0, 1)", 90, 0, 0, 1, 0, 2 * U);
    rotate_case("glRotatef(90, 1, 0, 0)", 90, 1, 0, 0, 0, 2 * U);
    rotate_case("glRotatef(90, 0, 2, 0) (axis of length 2)", 90, 0, 2, 0, 0, 2 * U);
    rotate_case("glRotatef(-90, 0, 0, 1)", -90, 0, 0, 1, 0, 2 * U);
    rotate_case("glRotatef(180, 0, 0, 1)", 180, 0, 0, 1, 0, 2 * U);
    rotate_case("glRotated(90, 0, 0, 1)", 90, 0, 0, 1, 1, 2 * U);
    rotate_case("glRotated(90, 0, -3, 0)", 90, 0, -3, 0, 1, 2 * U);
    /* Exact parts of a quarter turn about z, bit for bit: m[0][1] = -1, m[1][0] = 1, m[2][2] = 1. */
    {
        GLfloat m[16];
        glLoadIdentity();
        glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        check_float_exact("glRotatef(90, z): [col 0][row 1] = sin 90", 1.0f, m[1]);
        check_float_exact("glRotatef(90, z): [col 1][row 0] = -sin 90", -1.0f, m[4]);
        check_float_exact("glRotatef(90, z): [col 2][row 2]", 1.0f, m[10]);
        check_float_exact("glRotatef(90, z): [col 0][row 2]", 0.0f, m[2]);
        check_float_exact("glRotatef(90, z): [col 2][row 0]", 0.0f, m[8]);
    }
    /*
     * General axes and angles: the axis is normalised in float (a sum of squares, a square root,
     * three divisions) and every entry is x*y*(1 - c) +- z*s in float: about 8 roundings of values
     * <= 1, so 8 * 2^-24 = 4.8e-7 bounds each entry.
     */
    rotate_case("glRotatef(30, 1, 2, 3)", 30, 1, 2, 3, 0, 8 * U);
    rotate_case("glRotatef(-75.5, -0.3, 0.8, 0.1)", -75.5, -0.3, 0.8, 0.1, 0, 8 * U);
    rotate_case("glRotated(200, 2, -1, 0.5)", 200, 2, -1, 0.5, 1, 8 * U);
    /* A zero angle is the identity exactly. */
    glLoadIdentity();
    glRotatef(0.0f, 1.0f, 2.0f, 3.0f);
    identity(want);
    check_matrix("glRotatef(0, 1, 2, 3) is the identity", GL_MODELVIEW_MATRIX, want, 0);
    check_int("glRotate raises no error", GL_NO_ERROR, glGetError());
    glLoadIdentity();
}

static void reference_frustum(double l, double r, double b, double t, double n, double f, double m[16]) {
    int i;
    for (i = 0; i < 16; ++i) m[i] = 0.0;
    m[0] = 2 * n / (r - l);
    m[5] = 2 * n / (t - b);
    m[8] = (r + l) / (r - l);
    m[9] = (t + b) / (t - b);
    m[10] = -(f + n) / (f - n);
    m[11] = -1.0;
    m[14] = -2 * f * n / (f - n);
}

static void reference_ortho(double l, double r, double b, double t, double n, double f, double m[16]) {
    identity(m);
    m[0] = 2 / (r - l);
    m[5] = 2 / (t - b);
    m[10] = -2 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
}

static void check_frustum_ortho(void) {
    double want[16], before[16];
    glMatrixMode(GL_PROJECTION);

    /* Symmetric unit frustum, near 1 far 3: every entry exact. */
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 3);
    reference_frustum(-1, 1, -1, 1, 1, 3, want);
    check_matrix("glFrustum(-1, 1, -1, 1, 1, 3)", GL_PROJECTION_MATRIX, want, 0);
    /* Asymmetric: inputs are floats whose sums, differences and the product 2fn are exact, so
       each entry is one float division of exact values (1 ulp allows for float versus double). */
    glLoadIdentity();
    glFrustum(-2, 1, -0.5, 1.5, 0.5, 10);
    reference_frustum(-2, 1, -0.5, 1.5, 0.5, 10, want);
    check_matrix("glFrustum(-2, 1, -0.5, 1.5, 0.5, 10)", GL_PROJECTION_MATRIX, want, 1);

    glLoadIdentity();
    glOrtho(0, 64, 0, 32, -1, 1);
    reference_ortho(0, 64, 0, 32, -1, 1, want);
    check_matrix("glOrtho(0, 64, 0, 32, -1, 1)", GL_PROJECTION_MATRIX, want, 0);
    glLoadIdentity();
    glOrtho(-3.5, 10.25, 6, -2, 0.5, -7.5); /* flipped y and z ranges are legal */
    reference_ortho(-3.5, 10.25, 6, -2, 0.5, -7.5, want);
    check_matrix("glOrtho(-3.5, 10.25, 6, -2, 0.5, -7.5)", GL_PROJECTION_MATRIX, want, 1);
    check_int("glFrustum/glOrtho with valid input raise no error", GL_NO_ERROR, glGetError());

    /* Post-multiplication onto the current matrix: translate(0, 0, -2) * ortho, exact. */
    {
        double t[16];
        identity(t);
        t[14] = -2.0;
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -2.0f);
        glOrtho(0, 64, 0, 32, -1, 1);
        reference_ortho(0, 64, 0, 32, -1, 1, want);
        mat_mul(t, want, want, NULL);
        check_matrix("glTranslatef(0, 0, -2) then glOrtho", GL_PROJECTION_MATRIX, want, 0);
    }

    /* Invalid ranges: INVALID_VALUE and the matrix is left as it was. */
    glLoadIdentity();
    glScalef(2.0f, 2.0f, 2.0f);
    identity(before);
    before[0] = before[5] = before[10] = 2.0;
#define BAD(call)                                                                                 \
    do {                                                                                          \
        call;                                                                                     \
        check_int(#call, GL_INVALID_VALUE, glGetError());                                         \
        check_matrix(#call " leaves the matrix", GL_PROJECTION_MATRIX, before, 0);               \
    } while (0)
    BAD(glFrustum(-1, 1, -1, 1, 0, 3));
    BAD(glFrustum(-1, 1, -1, 1, -1, 3));
    BAD(glFrustum(-1, 1, -1, 1, 1, -3));
    BAD(glFrustum(-1, 1, -1, 1, 2, 2));
    BAD(glFrustum(1, 1, -1, 1, 1, 3));
    BAD(glFrustum(-1, 1, 1, 1, 1, 3));
    BAD(glOrtho(1, 1, 0, 1, 0, 1));
    BAD(glOrtho(0, 1, 1, 1, 0, 1));
    BAD(glOrtho(0, 1, 0, 1, 1, 1));
#undef BAD
    /* Reversed but non-empty ranges are legal for both (near > far for glFrustum too). */
    glFrustum(1, -1, -1, 1, 1, 3);
    check_int("glFrustum(1, -1, ...) (left > right) is legal", GL_NO_ERROR, glGetError());
    glFrustum(-1, 1, -1, 1, 3, 1);
    check_int("glFrustum(..., 3, 1) (near > far) is legal", GL_NO_ERROR, glGetError());
    glOrtho(0, 1, 0, 1, -5, -1);
    check_int("glOrtho with negative near/far is legal", GL_NO_ERROR, glGetError());
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

/* Commands act on the matrix selected by glMatrixMode only. */
static void check_modes(void) {
    double want[16], id[16];
    identity(id);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.25f, 0.0f);
    glScalef(2.0f, 2.0f, 1.0f);
    identity(want);
    want[0] = 2.0;
    want[5] = 2.0;
    want[12] = 0.5;
    want[13] = 0.25;
    check_matrix("GL_TEXTURE_MATRIX after translate and scale", GL_TEXTURE_MATRIX, want, 0);
    check_matrix("GL_MODELVIEW_MATRIX untouched by texture-mode commands", GL_MODELVIEW_MATRIX, id, 0);
    check_matrix("GL_PROJECTION_MATRIX untouched by texture-mode commands", GL_PROJECTION_MATRIX, id, 0);
    glLoadIdentity();
    check_matrix("GL_TEXTURE_MATRIX after glLoadIdentity", GL_TEXTURE_MATRIX, id, 0);
    glMatrixMode(GL_MODELVIEW);
    check_int("matrix mode commands raise no error", GL_NO_ERROR, glGetError());
}

int main(void) {
    static unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    double id[16];
    if (!check_true("OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL)", ctx != NULL)) {
        return api_finish("api_matrices");
    }
    check_int("OSMesaMakeCurrent", GL_TRUE, OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H));
    identity(id);
    check_matrix("initial GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, id, 0);
    check_matrix("initial GL_PROJECTION_MATRIX", GL_PROJECTION_MATRIX, id, 0);
    check_matrix("initial GL_TEXTURE_MATRIX", GL_TEXTURE_MATRIX, id, 0);

    check_load_mult();
    check_translate_scale();
    check_rotate();
    check_frustum_ortho();
    check_modes();
    check_int("no error pending at the end", GL_NO_ERROR, glGetError());

    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_finish("api_matrices");
}
