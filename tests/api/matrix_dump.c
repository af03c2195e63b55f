/*
 * matrix_dump: prints, bit for bit (C99 hex floats), the matrices that a fixed, pseudo-random
 * sequence of GL and GLU matrix commands leaves behind, plus gluProject / gluUnProject results.
 *
 * Built against fixpipe and against Mesa (matrix_dump-mesa). `matrix_dump` prints the dump;
 * `matrix_dump REFERENCE` compares its own dump with REFERENCE line by line and fails on any
 * difference. The api_matrix_bits test writes Mesa's dump and compares fixpipe's with it. Our images are compared with Mesa's pixel for pixel, and a
 * matrix one bit off moves a vertex across a subpixel boundary now and then, so the whole matrix
 * path (GLU arithmetic, float conversion of double arguments, glRotate/glFrustum/glOrtho
 * arithmetic, matrix products) must agree exactly, not just within a tolerance.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <stdio.h>
#include <string.h>

static unsigned long long rng_state = 0x9E3779B97F4A7C15ULL;

static double rnd(double lo, double hi) {
    rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* Without an argument every line is printed; with a reference file each line is compared with the
   reference's line of the same number instead. */
static FILE *reference = NULL;
static const char *reference_name = NULL;
static long line_number = 0;
static long mismatches = 0;

static void emit(const char *line) {
    char expected[1024];
    ++line_number;
    if (!reference) {
        printf("%s\n", line);
        return;
    }
    if (!fgets(expected, sizeof expected, reference)) {
        if (++mismatches <= 15) fprintf(stderr, "%s: ends before line %ld (%s)\n", reference_name, line_number, line);
        return;
    }
    expected[strcspn(expected, "\n")] = '\0';
    if (strcmp(expected, line) != 0 && ++mismatches <= 15) {
        fprintf(stderr, "line %ld differs from Mesa:\n  fixpipe: %s\n  Mesa:    %s\n", line_number, line, expected);
    }
}

static void dump(const char *label, int n, GLenum pname) {
    GLfloat m[16];
    char line[1024];
    int i, len;
    for (i = 0; i < 16; ++i) m[i] = -12345.0f;
    glGetFloatv(pname, m);
    len = snprintf(line, sizeof line, "%s #%d:", label, n);
    for (i = 0; i < 16; ++i) len += snprintf(line + len, sizeof line - (size_t)len, " %a", (double)m[i]);
    snprintf(line + len, sizeof line - (size_t)len, " err=0x%x", glGetError());
    emit(line);
}

static void start(int n) {
    /* Alternate between the identity and a general matrix underneath the command. */
    GLfloat m[16];
    int i;
    for (i = 0; i < 16; ++i) m[i] = (n % 2) ? (GLfloat)rnd(-2, 2) : (i % 5 == 0 ? 1.0f : 0.0f);
    glLoadMatrixf(m);
}

int main(int argc, char **argv) {
    static unsigned char buffer[16 * 16 * 4];
    OSMesaContext ctx;
    int n;
    if (argc > 2) {
        fprintf(stderr, "usage: %s [reference-dump]\n", argv[0]);
        return 2;
    }
    if (argc == 2) {
        reference_name = argv[1];
        reference = fopen(reference_name, "r");
        if (!reference) {
            fprintf(stderr, "matrix_dump: cannot open the reference dump %s\n", reference_name);
            return 2;
        }
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "matrix_dump: cannot create an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_MODELVIEW);
    for (n = 0; n < 300; ++n) {
        double a[10];
        GLint vp[4];
        int i;
        for (i = 0; i < 10; ++i) a[i] = rnd(-20, 20);

        start(n);
        gluLookAt(a[0], a[1], a[2], a[3], a[4], a[5], rnd(-1, 1), rnd(-1, 1), rnd(-1, 1));
        dump("gluLookAt", n, GL_MODELVIEW_MATRIX);
        start(n);
        gluPerspective(rnd(1, 179), rnd(0.2, 4), rnd(0.01, 5), rnd(6, 1000));
        dump("gluPerspective", n, GL_MODELVIEW_MATRIX);
        start(n);
        gluOrtho2D(a[0], a[1], a[2], a[3]);
        dump("gluOrtho2D", n, GL_MODELVIEW_MATRIX);
        vp[0] = (GLint)rnd(-50, 50);
        vp[1] = (GLint)rnd(-50, 50);
        vp[2] = (GLint)rnd(1, 1000);
        vp[3] = (GLint)rnd(1, 1000);
        start(n);
        gluPickMatrix(rnd(-50, 500), rnd(-50, 500), rnd(0.5, 30), rnd(0.5, 30), vp);
        dump("gluPickMatrix", n, GL_MODELVIEW_MATRIX);

        start(n);
        glRotatef((GLfloat)rnd(-720, 720), (GLfloat)a[6], (GLfloat)a[7], (GLfloat)a[8]);
        dump("glRotatef", n, GL_MODELVIEW_MATRIX);
        start(n);
        glRotated(rnd(-720, 720), a[6], a[7], a[8]);
        dump("glRotated", n, GL_MODELVIEW_MATRIX);
        start(n);
        glRotatef((GLfloat)(90 * (n % 8)), n % 3 == 0, n % 3 == 1, n % 3 == 2);
        dump("glRotatef axis-aligned", n, GL_MODELVIEW_MATRIX);
        start(n);
        glTranslated(a[0], a[1], a[2]);
        glScaled(a[3], a[4], a[5]);
        dump("glTranslated*glScaled", n, GL_MODELVIEW_MATRIX);
        start(n);
        glFrustum(a[0], a[0] + rnd(0.1, 10), a[1], a[1] + rnd(0.1, 10), rnd(0.01, 5), rnd(6, 1000));
        dump("glFrustum", n, GL_MODELVIEW_MATRIX);
        start(n);
        glOrtho(a[0], a[1], a[2], a[3], a[4], a[5]);
        dump("glOrtho", n, GL_MODELVIEW_MATRIX);
        {
            GLdouble md[16];
            GLfloat mf[16];
            for (i = 0; i < 16; ++i) {
                md[i] = rnd(-3, 3);
                mf[i] = (GLfloat)rnd(-3, 3);
            }
            start(n);
            glMultMatrixd(md);
            dump("glMultMatrixd", n, GL_MODELVIEW_MATRIX);
            start(n);
            glMultMatrixf(mf);
            dump("glMultMatrixf", n, GL_MODELVIEW_MATRIX);
            start(n);
            glMultTransposeMatrixd(md);
            dump("glMultTransposeMatrixd", n, GL_MODELVIEW_MATRIX);
        }

        /* A typical camera, then gluProject / gluUnProject on what GL stored. */
        {
            GLdouble model[16], proj[16], wx, wy, wz, ox, oy, oz;
            GLint r1, r2;
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(rnd(20, 90), rnd(0.5, 2), rnd(0.1, 2), rnd(10, 100));
            dump("camera projection", n, GL_PROJECTION_MATRIX);
            glGetDoublev(GL_PROJECTION_MATRIX, proj);
            glLoadIdentity();
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            gluLookAt(a[0], a[1], a[2], 0, 0, 0, 0, 1, 0);
            glRotatef((GLfloat)a[9], 0.0f, 1.0f, 0.0f);
            glTranslatef((GLfloat)(a[3] / 4), 0.0f, (GLfloat)(a[4] / 4));
            dump("camera modelview", n, GL_MODELVIEW_MATRIX);
            glGetDoublev(GL_MODELVIEW_MATRIX, model);
            r1 = gluProject(a[5] / 4, a[6] / 4, a[7] / 4, model, proj, vp, &wx, &wy, &wz);
            r2 = gluUnProject(wx, wy, wz, model, proj, vp, &ox, &oy, &oz);
            {
                char line[256];
                snprintf(line, sizeof line, "gluProject #%d: %d %a %a %a", n, r1, wx, wy, wz);
                emit(line);
                snprintf(line, sizeof line, "gluUnProject #%d: %d %a %a %a", n, r2, ox, oy, oz);
                emit(line);
            }
        }
    }
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    if (reference) {
        char extra[1024];
        if (fgets(extra, sizeof extra, reference)) {
            ++mismatches;
            fprintf(stderr, "%s has more than the %ld lines produced here\n", reference_name, line_number);
        }
        fclose(reference);
        if (mismatches) {
            fprintf(stderr, "matrix_dump: %ld of %ld lines differ from %s\n", mismatches, line_number, reference_name);
            return 1;
        }
        printf("matrix_dump: all %ld lines bit-identical to %s\n", line_number, reference_name);
    }
    return 0;
}
