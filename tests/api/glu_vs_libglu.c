/*
 * glu_vs_libglu: fixpipe's GLU source (src/api/glu.cpp, compiled with its entry points renamed to
 * fp_glu*) against Mesa's libGLU, both running on Mesa's OSMesa. Every matrix that reaches GL and
 * every gluProject / gluUnProject result must be bit-identical, for thousands of pseudo-random
 * inputs and a set of degenerate ones. Built only when Mesa's OSMesa and GLU are found.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The renamed copies of our implementation (see tests/api/CMakeLists.txt). */
void fp_gluLookAt(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
void fp_gluPerspective(GLdouble, GLdouble, GLdouble, GLdouble);
void fp_gluOrtho2D(GLdouble, GLdouble, GLdouble, GLdouble);
void fp_gluPickMatrix(GLdouble, GLdouble, GLdouble, GLdouble, GLint *);
GLint fp_gluProject(GLdouble, GLdouble, GLdouble, const GLdouble *, const GLdouble *, const GLint *, GLdouble *,
                    GLdouble *, GLdouble *);
GLint fp_gluUnProject(GLdouble, GLdouble, GLdouble, const GLdouble *, const GLdouble *, const GLint *, GLdouble *,
                      GLdouble *, GLdouble *);
const GLubyte *fp_gluErrorString(GLenum);
const GLubyte *fp_gluGetString(GLenum);

static int failures = 0;
static unsigned long long rng_state = 0x2545F4914F6CDD1DULL;

static double rnd(double lo, double hi) {
    rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static GLfloat start_matrix[16];

static void random_start(int identity) {
    int i;
    for (i = 0; i < 16; ++i) {
        start_matrix[i] = identity ? (i % 5 == 0 ? 1.0f : 0.0f) : (GLfloat)rnd(-2.0, 2.0);
    }
}

/* Applies one GLU call via `lib` (Mesa) and via `ours`, compares the resulting modelview bits. */
#define COMPARE_MATRIX(what, lib_call, our_call)                                                        \
    do {                                                                                                \
        GLfloat lib_m_[16], our_m_[16];                                                                           \
        glLoadMatrixf(start_matrix);                                                                    \
        lib_call;                                                                                       \
        glGetFloatv(GL_MODELVIEW_MATRIX, lib_m_);                                                            \
        glLoadMatrixf(start_matrix);                                                                    \
        our_call;                                                                                       \
        glGetFloatv(GL_MODELVIEW_MATRIX, our_m_);                                                            \
        if (memcmp(lib_m_, our_m_, sizeof lib_m_) != 0) {                                              \
            int k;                                                                                      \
            if (++failures <= 10) {                                                                     \
                fprintf(stderr, "FAIL %s (case %d): matrix differs from libGLU\n", what, n);            \
                for (k = 0; k < 16; ++k) {                                                              \
                    if (memcmp(&lib_m_[k], &our_m_[k], sizeof lib_m_[k]) != 0)                           \
                        fprintf(stderr, "  [%d] libGLU %.9g ours %.9g\n", k, lib_m_[k], our_m_[k]);     \
                }                                                                                       \
            }                                                                                           \
        }                                                                                               \
    } while (0)

static void random_matrix_d(double m[16], int perspective) {
    int i;
    for (i = 0; i < 16; ++i) {
        m[i] = rnd(-3.0, 3.0);
    }
    if (!perspective) {
        m[3] = m[7] = m[11] = 0.0;
        m[15] = 1.0;
    }
}

static void compare_project(int n, double ox, double oy, double oz, const double *mv, const double *pr,
                            const GLint *vp) {
    double a[3] = {-7, -7, -7}, b[3] = {-7, -7, -7};
    GLint ra = gluProject(ox, oy, oz, mv, pr, vp, &a[0], &a[1], &a[2]);
    GLint rb = fp_gluProject(ox, oy, oz, mv, pr, vp, &b[0], &b[1], &b[2]);
    if (ra != rb || (ra && memcmp(a, b, sizeof a) != 0)) {
        if (++failures <= 10)
            fprintf(stderr, "FAIL gluProject (case %d): libGLU %d (%.17g %.17g %.17g) ours %d (%.17g %.17g %.17g)\n", n,
                    ra, a[0], a[1], a[2], rb, b[0], b[1], b[2]);
    }
    ra = gluUnProject(ox, oy, oz, mv, pr, vp, &a[0], &a[1], &a[2]);
    rb = fp_gluUnProject(ox, oy, oz, mv, pr, vp, &b[0], &b[1], &b[2]);
    if (ra != rb || (ra && memcmp(a, b, sizeof a) != 0)) {
        if (++failures <= 10)
            fprintf(stderr, "FAIL gluUnProject (case %d): libGLU %d (%.17g %.17g %.17g) ours %d (%.17g %.17g %.17g)\n",
                    n, ra, a[0], a[1], a[2], rb, b[0], b[1], b[2]);
    }
}

static void compare_string(const char *what, const GLubyte *a, const GLubyte *b) {
    if ((a == NULL) != (b == NULL) || (a && strcmp((const char *)a, (const char *)b) != 0)) {
        ++failures;
        fprintf(stderr, "FAIL %s: libGLU \"%s\" ours \"%s\"\n", what, a ? (const char *)a : "(null)",
                b ? (const char *)b : "(null)");
    }
}

int main(void) {
    static unsigned char buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int n;
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "FAIL: cannot create a Mesa OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_MODELVIEW);

    for (n = 0; n < 4000; ++n) {
        double e[3], c[3], u[3], fovy, aspect, zn, zf, l, r, b, t;
        GLint vp[4];
        random_start(n % 2);
        e[0] = rnd(-50, 50); e[1] = rnd(-50, 50); e[2] = rnd(-50, 50);
        c[0] = rnd(-50, 50); c[1] = rnd(-50, 50); c[2] = rnd(-50, 50);
        u[0] = rnd(-1, 1); u[1] = rnd(-1, 1); u[2] = rnd(-1, 1);
        COMPARE_MATRIX("gluLookAt", gluLookAt(e[0], e[1], e[2], c[0], c[1], c[2], u[0], u[1], u[2]),
                       fp_gluLookAt(e[0], e[1], e[2], c[0], c[1], c[2], u[0], u[1], u[2]));
        fovy = rnd(1, 179); aspect = rnd(0.1, 4); zn = rnd(0.01, 10); zf = zn + rnd(0.1, 1000);
        COMPARE_MATRIX("gluPerspective", gluPerspective(fovy, aspect, zn, zf), fp_gluPerspective(fovy, aspect, zn, zf));
        l = rnd(-100, 100); r = rnd(-100, 100); b = rnd(-100, 100); t = rnd(-100, 100);
        COMPARE_MATRIX("gluOrtho2D", gluOrtho2D(l, r, b, t), fp_gluOrtho2D(l, r, b, t));
        vp[0] = (GLint)rnd(-100, 100); vp[1] = (GLint)rnd(-100, 100);
        vp[2] = (GLint)rnd(1, 2000); vp[3] = (GLint)rnd(1, 2000);
        l = rnd(-100, 1000); r = rnd(-100, 1000); b = rnd(0.01, 50); t = rnd(0.01, 50);
        COMPARE_MATRIX("gluPickMatrix", gluPickMatrix(l, r, b, t, vp), fp_gluPickMatrix(l, r, b, t, vp));
        {
            double mv[16], pr[16];
            random_matrix_d(mv, 0);
            random_matrix_d(pr, n % 3 != 0);
            compare_project(n, rnd(-10, 10), rnd(-10, 10), rnd(-10, 10), mv, pr, vp);
        }
    }

    /* Degenerate input: eye == centre, up parallel to the view direction, zero fields and ranges. */
    n = -1;
    random_start(0);
    COMPARE_MATRIX("gluLookAt eye==centre", gluLookAt(1, 2, 3, 1, 2, 3, 0, 1, 0), fp_gluLookAt(1, 2, 3, 1, 2, 3, 0, 1, 0));
    COMPARE_MATRIX("gluLookAt up parallel", gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 1), fp_gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 1));
    COMPARE_MATRIX("gluLookAt up zero", gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 0), fp_gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 0));
    COMPARE_MATRIX("gluPerspective fovy 0", gluPerspective(0, 1, 1, 10), fp_gluPerspective(0, 1, 1, 10));
    COMPARE_MATRIX("gluPerspective fovy 360", gluPerspective(360, 1, 1, 10), fp_gluPerspective(360, 1, 1, 10));
    COMPARE_MATRIX("gluPerspective fovy 180", gluPerspective(180, 1, 1, 10), fp_gluPerspective(180, 1, 1, 10));
    COMPARE_MATRIX("gluPerspective aspect 0", gluPerspective(60, 0, 1, 10), fp_gluPerspective(60, 0, 1, 10));
    COMPARE_MATRIX("gluPerspective near==far", gluPerspective(60, 1, 5, 5), fp_gluPerspective(60, 1, 5, 5));
    COMPARE_MATRIX("gluPerspective near 0", gluPerspective(60, 1, 0, 5), fp_gluPerspective(60, 1, 0, 5));
    COMPARE_MATRIX("gluPerspective negative", gluPerspective(-60, -2, -1, -5), fp_gluPerspective(-60, -2, -1, -5));
    {
        GLint vp[4] = {0, 0, 100, 100};
        COMPARE_MATRIX("gluPickMatrix del 0", gluPickMatrix(5, 5, 0, 3, vp), fp_gluPickMatrix(5, 5, 0, 3, vp));
        COMPARE_MATRIX("gluPickMatrix del <0", gluPickMatrix(5, 5, 3, -1, vp), fp_gluPickMatrix(5, 5, 3, -1, vp));
    }
    glMatrixMode(GL_PROJECTION);
    COMPARE_MATRIX("gluOrtho2D left==right (GL error path)", gluOrtho2D(1, 1, 0, 1), fp_gluOrtho2D(1, 1, 0, 1));
    glMatrixMode(GL_MODELVIEW);
    while (glGetError() != GL_NO_ERROR) {
    }
    {
        /* Singular matrices and w == 0. */
        const double zero[16] = {0};
        const double ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        const double w0[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0};
        const double rank3[16] = {1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        const GLint vp[4] = {0, 0, 64, 48};
        compare_project(-2, 1, 2, 3, zero, ident, vp);
        compare_project(-3, 1, 2, 3, ident, w0, vp);
        compare_project(-4, 0, 0, 0, ident, w0, vp);
        compare_project(-5, 1, 2, 3, rank3, ident, vp);
        compare_project(-6, 1, 2, 3, ident, ident, vp);
    }

    {
        static const GLenum codes[] = {GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION,
                                       GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY, 0x0506, 0x0507,
                                       0x8031, 0x1234, GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY,
                                       GLU_INCOMPATIBLE_GL_VERSION, GLU_INVALID_OPERATION, GLU_INVALID_OPERATION + 1};
        unsigned i;
        char what[64];
        for (i = 0; i < sizeof codes / sizeof codes[0]; ++i) {
            snprintf(what, sizeof what, "gluErrorString(0x%x)", codes[i]);
            compare_string(what, gluErrorString(codes[i]), fp_gluErrorString(codes[i]));
        }
        compare_string("gluGetString(GLU_VERSION)", gluGetString(GLU_VERSION), fp_gluGetString(GLU_VERSION));
        compare_string("gluGetString(0)", gluGetString(0), fp_gluGetString(0));
    }

    OSMesaDestroyContext(ctx);
    if (failures) {
        fprintf(stderr, "glu_vs_libglu: %d mismatches\n", failures);
        return 1;
    }
    printf("glu_vs_libglu: all matrices and projections bit-identical to libGLU\n");
    return 0;
}
