/*
 * api_errors: exact glGetError codes, that a failing command changes no state, the matrix stack
 * limits, commands between glBegin and glEnd, and GL calls made with no current context.
 *
 * Where the GL 1.5 specification leaves a choice the expectation is what Mesa 22.3 does (this file
 * is also built against Mesa as api_errors-mesa), e.g.: only the first error is kept until glGetError
 * reads it; an invalid command inside glBegin/glEnd reports GL_INVALID_OPERATION even when its
 * arguments are also invalid; glGetError inside glBegin/glEnd returns 0 and itself records
 * GL_INVALID_OPERATION.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include "api_check.h"

#define W 32
#define H 16

#define BAD_ENUM 0x1234

static unsigned char buffer[W * H * 4];

/* Runs a command and checks the one error it must raise (or GL_NO_ERROR), then that the error flag
   is clear again. */
#define EXPECT_ERROR(expected, command)                                                               \
    do {                                                                                              \
        command;                                                                                      \
        check_int(#command " -> glGetError", expected, glGetError());                                 \
        check_int(#command " -> second glGetError", GL_NO_ERROR, glGetError());                       \
    } while (0)

static GLint get_int(GLenum pname) {
    GLint v[4] = {-777, -777, -777, -777};
    glGetIntegerv(pname, v);
    return v[0];
}

static void check_bad_enums(void) {
    GLint v[4];

    EXPECT_ERROR(GL_INVALID_ENUM, glEnable(BAD_ENUM));
    EXPECT_ERROR(GL_INVALID_ENUM, glDisable(BAD_ENUM));
    EXPECT_ERROR(GL_INVALID_ENUM, glIsEnabled(BAD_ENUM));

    glMatrixMode(GL_PROJECTION);
    EXPECT_ERROR(GL_INVALID_ENUM, glMatrixMode(BAD_ENUM));
    check_int("GL_MATRIX_MODE unchanged by glMatrixMode(bad)", GL_PROJECTION, get_int(GL_MATRIX_MODE));
    glMatrixMode(GL_MODELVIEW);

    glDepthFunc(GL_GEQUAL);
    EXPECT_ERROR(GL_INVALID_ENUM, glDepthFunc(BAD_ENUM));
    EXPECT_ERROR(GL_INVALID_ENUM, glDepthFunc(GL_NEVER - 1));
    check_int("GL_DEPTH_FUNC unchanged by glDepthFunc(bad)", GL_GEQUAL, get_int(GL_DEPTH_FUNC));
    glDepthFunc(GL_LESS);

    glShadeModel(GL_FLAT);
    EXPECT_ERROR(GL_INVALID_ENUM, glShadeModel(BAD_ENUM));
    check_int("GL_SHADE_MODEL unchanged by glShadeModel(bad)", GL_FLAT, get_int(GL_SHADE_MODEL));
    glShadeModel(GL_SMOOTH);

    EXPECT_ERROR(GL_INVALID_ENUM, glPolygonMode(BAD_ENUM, GL_LINE));
    EXPECT_ERROR(GL_INVALID_ENUM, glPolygonMode(GL_FRONT, BAD_ENUM));
    EXPECT_ERROR(GL_NO_ERROR, glPolygonMode(GL_FRONT, GL_LINE));
    v[0] = v[1] = -777;
    glGetIntegerv(GL_POLYGON_MODE, v);
    check_int("GL_POLYGON_MODE front after glPolygonMode(GL_FRONT, GL_LINE)", GL_LINE, v[0]);
    check_int("GL_POLYGON_MODE back after glPolygonMode(GL_FRONT, GL_LINE)", GL_FILL, v[1]);
    EXPECT_ERROR(GL_INVALID_ENUM, glPolygonMode(GL_FRONT_AND_BACK, GL_POINT + 3));
    glGetIntegerv(GL_POLYGON_MODE, v);
    check_int("GL_POLYGON_MODE front unchanged by a bad mode", GL_LINE, v[0]);
    check_int("GL_POLYGON_MODE back unchanged by a bad mode", GL_FILL, v[1]);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    glFrontFace(GL_CW);
    EXPECT_ERROR(GL_INVALID_ENUM, glFrontFace(BAD_ENUM));
    check_int("GL_FRONT_FACE unchanged by glFrontFace(bad)", GL_CW, get_int(GL_FRONT_FACE));
    glFrontFace(GL_CCW);

    glCullFace(GL_FRONT);
    EXPECT_ERROR(GL_INVALID_ENUM, glCullFace(BAD_ENUM));
    EXPECT_ERROR(GL_INVALID_ENUM, glCullFace(GL_LEFT));
    check_int("GL_CULL_FACE_MODE unchanged by glCullFace(bad)", GL_FRONT, get_int(GL_CULL_FACE_MODE));
    glCullFace(GL_BACK);

    /* An invalid primitive mode is rejected and does not start a primitive: glEnd then fails. */
    EXPECT_ERROR(GL_INVALID_ENUM, glBegin(0x20));
    EXPECT_ERROR(GL_INVALID_OPERATION, glEnd());

    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    EXPECT_ERROR(GL_INVALID_ENUM, glHint(BAD_ENUM, GL_NICEST));
    EXPECT_ERROR(GL_INVALID_ENUM, glHint(GL_PERSPECTIVE_CORRECTION_HINT, BAD_ENUM));
    check_int("GL_PERSPECTIVE_CORRECTION_HINT unchanged by glHint(bad)", GL_NICEST,
              get_int(GL_PERSPECTIVE_CORRECTION_HINT));
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE);
}

static void check_viewport(const char *what, GLenum pname, GLint x, GLint y, GLint w, GLint h) {
    GLint v[4] = {-777, -777, -777, -777};
    char line[160];
    glGetIntegerv(pname, v);
    snprintf(line, sizeof line, "%s x", what);
    check_int(line, x, v[0]);
    snprintf(line, sizeof line, "%s y", what);
    check_int(line, y, v[1]);
    snprintf(line, sizeof line, "%s width", what);
    check_int(line, w, v[2]);
    snprintf(line, sizeof line, "%s height", what);
    check_int(line, h, v[3]);
}

static void check_bad_values(void) {
    float f = -1.0f;
    unsigned char pixel[4] = {0, 0, 0, 0};

    /* A negative origin is legal; a negative size is not. */
    EXPECT_ERROR(GL_NO_ERROR, glViewport(-1, -2, 10, 12));
    check_viewport("GL_VIEWPORT after glViewport(-1, -2, 10, 12)", GL_VIEWPORT, -1, -2, 10, 12);
    EXPECT_ERROR(GL_INVALID_VALUE, glViewport(0, 0, -1, 10));
    EXPECT_ERROR(GL_INVALID_VALUE, glViewport(0, 0, 10, -1));
    check_viewport("GL_VIEWPORT unchanged by glViewport(negative size)", GL_VIEWPORT, -1, -2, 10, 12);
    /* Sizes above GL_MAX_VIEWPORT_DIMS are clamped silently. */
    EXPECT_ERROR(GL_NO_ERROR, glViewport(0, 0, 20000, 30000));
    check_viewport("GL_VIEWPORT clamped to GL_MAX_VIEWPORT_DIMS", GL_VIEWPORT, 0, 0, 16384, 16384);
    glViewport(0, 0, W, H);

    EXPECT_ERROR(GL_NO_ERROR, glScissor(-3, -4, 5, 6));
    check_viewport("GL_SCISSOR_BOX after glScissor(-3, -4, 5, 6)", GL_SCISSOR_BOX, -3, -4, 5, 6);
    EXPECT_ERROR(GL_INVALID_VALUE, glScissor(0, 0, -1, 5));
    EXPECT_ERROR(GL_INVALID_VALUE, glScissor(0, 0, 5, -1));
    check_viewport("GL_SCISSOR_BOX unchanged by glScissor(negative size)", GL_SCISSOR_BOX, -3, -4, 5, 6);
    glScissor(0, 0, W, H);

    glPointSize(3.0f);
    EXPECT_ERROR(GL_INVALID_VALUE, glPointSize(0.0f));
    EXPECT_ERROR(GL_INVALID_VALUE, glPointSize(-1.0f));
    glGetFloatv(GL_POINT_SIZE, &f);
    check_float_exact("GL_POINT_SIZE unchanged by glPointSize(<= 0)", 3.0f, f);
    glPointSize(1.0f);

    glLineWidth(2.0f);
    EXPECT_ERROR(GL_INVALID_VALUE, glLineWidth(-1.0f));
    EXPECT_ERROR(GL_INVALID_VALUE, glLineWidth(0.0f));
    glGetFloatv(GL_LINE_WIDTH, &f);
    check_float_exact("GL_LINE_WIDTH unchanged by glLineWidth(<= 0)", 2.0f, f);
    glLineWidth(1.0f);

    /* glClear with an unknown bit fails as a whole: the colour buffer keeps its old contents. */
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    EXPECT_ERROR(GL_INVALID_VALUE, glClear(0x1));
    EXPECT_ERROR(GL_INVALID_VALUE, glClear(GL_COLOR_BUFFER_BIT | 0x80000000u));
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    check_int("red after the failed glClear (buffer unchanged)", 0, pixel[0]);
    check_int("green after the failed glClear (buffer unchanged)", 255, pixel[1]);
    /* Bits of buffers the context lacks (accumulation, stencil) are legal and ignored. */
    EXPECT_ERROR(GL_NO_ERROR, glClear(GL_ACCUM_BUFFER_BIT));
    EXPECT_ERROR(GL_NO_ERROR, glClear(GL_STENCIL_BUFFER_BIT));

    /* Only the first error is kept until glGetError reads it. */
    glEnable(BAD_ENUM);
    glPointSize(0.0f);
    check_int("first of two errors (INVALID_ENUM then INVALID_VALUE)", GL_INVALID_ENUM, glGetError());
    check_int("second of two errors is dropped", GL_NO_ERROR, glGetError());
    glPointSize(0.0f);
    glEnable(BAD_ENUM);
    check_int("first of two errors (INVALID_VALUE then INVALID_ENUM)", GL_INVALID_VALUE, glGetError());
    check_int("second of two errors is dropped (reversed)", GL_NO_ERROR, glGetError());
}

/* Pushes until the stack is full, checks overflow and underflow leave matrix and depth alone. */
static void check_stack(GLenum mode, GLenum depth_pname, GLenum matrix_pname, GLint max_depth, const char *name) {
    GLfloat m[16], before[16];
    GLint i;
    char what[160];

    glMatrixMode(mode);
    glLoadIdentity();
    for (i = 1; i < max_depth; ++i) {
        glPushMatrix();
        glTranslatef(1.0f, 0.0f, 0.0f);
    }
    snprintf(what, sizeof what, "%s: %d pushes raise no error", name, max_depth - 1);
    check_int(what, GL_NO_ERROR, glGetError());
    snprintf(what, sizeof what, "%s: stack depth when full", name);
    check_int(what, max_depth, get_int(depth_pname));
    glGetFloatv(matrix_pname, before);
    snprintf(what, sizeof what, "%s: top matrix x translation when full", name);
    check_float_exact(what, (float)(max_depth - 1), before[12]);

    glPushMatrix();
    snprintf(what, sizeof what, "%s: glPushMatrix on a full stack", name);
    check_int(what, GL_STACK_OVERFLOW, glGetError());
    snprintf(what, sizeof what, "%s: depth unchanged by the overflow", name);
    check_int(what, max_depth, get_int(depth_pname));
    glGetFloatv(matrix_pname, m);
    snprintf(what, sizeof what, "%s: matrix unchanged by the overflow", name);
    check_true(what, memcmp(m, before, sizeof m) == 0);

    for (i = 1; i < max_depth; ++i) {
        glPopMatrix();
    }
    snprintf(what, sizeof what, "%s: %d pops raise no error", name, max_depth - 1);
    check_int(what, GL_NO_ERROR, glGetError());
    glGetFloatv(matrix_pname, before);
    snprintf(what, sizeof what, "%s: bottom matrix is the identity again", name);
    check_float_exact(what, 0.0f, before[12]);

    glTranslatef(0.0f, 5.0f, 0.0f);
    glGetFloatv(matrix_pname, before);
    glPopMatrix();
    snprintf(what, sizeof what, "%s: glPopMatrix at depth 1", name);
    check_int(what, GL_STACK_UNDERFLOW, glGetError());
    snprintf(what, sizeof what, "%s: depth stays 1 after the underflow", name);
    check_int(what, 1, get_int(depth_pname));
    glGetFloatv(matrix_pname, m);
    snprintf(what, sizeof what, "%s: matrix unchanged by the underflow", name);
    check_true(what, memcmp(m, before, sizeof m) == 0);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void check_limits(void) {
    GLint v[2] = {-777, -777};
    check_int("GL_MAX_MODELVIEW_STACK_DEPTH", 32, get_int(GL_MAX_MODELVIEW_STACK_DEPTH));
    check_int("GL_MAX_PROJECTION_STACK_DEPTH", 32, get_int(GL_MAX_PROJECTION_STACK_DEPTH));
    check_int("GL_MAX_TEXTURE_STACK_DEPTH", 10, get_int(GL_MAX_TEXTURE_STACK_DEPTH));
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, v);
    check_int("GL_MAX_VIEWPORT_DIMS width", 16384, v[0]);
    check_int("GL_MAX_VIEWPORT_DIMS height", 16384, v[1]);
    /* Mesa's llvmpipe snaps to 1/256 pixel and reports 8. */
    check_int("GL_SUBPIXEL_BITS", 8, get_int(GL_SUBPIXEL_BITS));
    check_int("initial GL_MODELVIEW_STACK_DEPTH", 1, get_int(GL_MODELVIEW_STACK_DEPTH));
    check_int("initial GL_PROJECTION_STACK_DEPTH", 1, get_int(GL_PROJECTION_STACK_DEPTH));
    check_int("initial GL_TEXTURE_STACK_DEPTH", 1, get_int(GL_TEXTURE_STACK_DEPTH));

    check_stack(GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_MATRIX, 32, "modelview");
    check_stack(GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_PROJECTION_MATRIX, 32, "projection");
    check_stack(GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_TEXTURE_MATRIX, 10, "texture");
}

static void check_begin_end(void) {
    GLint v[4];

    /* Commands not allowed between glBegin and glEnd: INVALID_OPERATION, read after glEnd. */
    glBegin(GL_TRIANGLES);
    glMatrixMode(GL_PROJECTION);
    glEnd();
    check_int("glMatrixMode inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());
    check_int("GL_MATRIX_MODE unchanged by glMatrixMode inside glBegin/glEnd", GL_MODELVIEW,
              get_int(GL_MATRIX_MODE));

    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnd();
    check_int("glClear inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());
    {
        unsigned char pixel[4] = {0, 0, 0, 0};
        glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
        check_int("glClear inside glBegin/glEnd cleared nothing (red)", 0, pixel[0]);
        check_int("glClear inside glBegin/glEnd cleared nothing (blue)", 255, pixel[2]);
    }

    glBegin(GL_TRIANGLES);
    glEnable(GL_DEPTH_TEST);
    glEnd();
    check_int("glEnable inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());
    check_int("GL_DEPTH_TEST still disabled", GL_FALSE, glIsEnabled(GL_DEPTH_TEST));

    /* Invalid arguments inside glBegin/glEnd: the Begin/End error wins. */
    glBegin(GL_TRIANGLES);
    glEnable(BAD_ENUM);
    glEnd();
    check_int("glEnable(bad) inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());

    /* glGetError itself is not allowed there: it returns 0 and records INVALID_OPERATION. */
    glBegin(GL_TRIANGLES);
    {
        GLenum inside = glGetError();
        glEnd();
        check_int("glGetError inside glBegin/glEnd returns", 0, inside);
    }
    check_int("glGetError inside glBegin/glEnd -> error after glEnd", GL_INVALID_OPERATION, glGetError());

    glBegin(GL_TRIANGLES);
    v[0] = v[1] = v[2] = v[3] = -777;
    glGetIntegerv(GL_VIEWPORT, v);
    glEnd();
    check_int("glGetIntegerv inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());
    check_int("glGetIntegerv inside glBegin/glEnd writes nothing", -777, v[0]);

    glBegin(GL_TRIANGLES);
    glViewport(1, 1, 2, 2);
    glEnd();
    check_int("glViewport inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());
    check_viewport("GL_VIEWPORT unchanged by glViewport inside glBegin/glEnd", GL_VIEWPORT, 0, 0, W, H);

    glBegin(GL_TRIANGLES);
    glPushMatrix();
    glEnd();
    check_int("glPushMatrix inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());
    check_int("GL_MODELVIEW_STACK_DEPTH unchanged", 1, get_int(GL_MODELVIEW_STACK_DEPTH));

    glBegin(GL_TRIANGLES);
    glLoadIdentity();
    glEnd();
    check_int("glLoadIdentity inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());

    glBegin(GL_TRIANGLES);
    glFinish();
    glEnd();
    check_int("glFinish inside glBegin/glEnd", GL_INVALID_OPERATION, glGetError());

    /* Per-vertex commands are allowed. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    check_int("glColor/glNormal/glTexCoord/glVertex inside glBegin/glEnd", GL_NO_ERROR, glGetError());

    /* Nesting and unmatched glEnd. */
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    glEnd();
    check_int("nested glBegin", GL_INVALID_OPERATION, glGetError());
    glBegin(GL_TRIANGLES);
    glBegin(0x20);
    glEnd();
    check_int("nested glBegin with a bad mode (Begin/End error wins)", GL_INVALID_OPERATION, glGetError());
    EXPECT_ERROR(GL_INVALID_OPERATION, glEnd());
    glBegin(GL_POINTS);
    glEnd();
    check_int("matched glBegin/glEnd", GL_NO_ERROR, glGetError());
    EXPECT_ERROR(GL_INVALID_OPERATION, glEnd());
}

/* GL commands with no current context do nothing, and leave nothing behind for a later context. */
static void check_no_context(const char *when) {
    GLint v[4] = {-777, -777, -777, -777};
    GLfloat f[16];
    GLdouble d[16];
    GLboolean b[4] = {7, 7, 7, 7};
    unsigned char pixels[4 * 4 * 4];
    const GLfloat fv[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    const GLdouble dv[4] = {0.5, 0.25, 0.125, 1.0};
    const GLint iv[4] = {1, 2, 3, 4};
    const GLubyte ubv[4] = {1, 2, 3, 4};
    const GLfloat m[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1};
    const GLdouble md[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1};
    char what[160];
    int i;
    for (i = 0; i < 16; ++i) {
        f[i] = -7.0f;
        d[i] = -7.0;
    }
    memset(pixels, 0xEE, sizeof pixels);

    /* State, including invalid arguments that would raise errors with a context. */
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(0.25);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClear(0x1);
    glEnable(GL_DEPTH_TEST);
    glEnable(BAD_ENUM);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_GREATER);
    glDepthRange(0.25, 0.75);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glPointSize(0.0f);
    glLineWidth(4.0f);
    glViewport(0, 0, -1, -1);
    glViewport(1, 2, 3, 4);
    glScissor(1, 2, 3, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStoref(GL_PACK_ROW_LENGTH, 3.0f);
    glEdgeFlag(GL_FALSE);
    /* Matrices. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glLoadMatrixf(m);
    glLoadMatrixd(md);
    glLoadTransposeMatrixf(m);
    glLoadTransposeMatrixd(md);
    glMultMatrixf(m);
    glMultMatrixd(md);
    glMultTransposeMatrixf(m);
    glMultTransposeMatrixd(md);
    glTranslatef(1.0f, 2.0f, 3.0f);
    glTranslated(1.0, 2.0, 3.0);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glRotated(30.0, 0.0, 0.0, 1.0);
    glScalef(2.0f, 2.0f, 2.0f);
    glScaled(2.0, 2.0, 2.0);
    glFrustum(-1, 1, -1, 1, 1, 3);
    glFrustum(-1, 1, -1, 1, 0, 3);
    glOrtho(0, 1, 0, 1, -1, 1);
    glPushMatrix();
    glPopMatrix();
    glPopMatrix();
    /* Immediate mode. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glColor4fv(fv);
    glColor4ub(1, 2, 3, 4);
    glColor4ubv(ubv);
    glColor3dv(dv);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glNormal3dv(dv);
    glTexCoord2f(0.5f, 0.5f);
    glTexCoord4dv(dv);
    glVertex2f(0.0f, 0.0f);
    glVertex3fv(fv);
    glVertex4dv(dv);
    glVertex2iv(iv);
    glEnd();
    glEnd();
    glBegin(0x20);
    glFlush();
    glFinish();
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

    snprintf(what, sizeof what, "%s: glGetError with no current context", when);
    check_int(what, GL_NO_ERROR, glGetError());
    glGetIntegerv(GL_VIEWPORT, v);
    snprintf(what, sizeof what, "%s: glGetIntegerv with no current context writes nothing", when);
    check_int(what, -777, v[0]);
    glGetFloatv(GL_MODELVIEW_MATRIX, f);
    snprintf(what, sizeof what, "%s: glGetFloatv with no current context writes nothing", when);
    check_float_exact(what, -7.0f, f[0]);
    glGetDoublev(GL_MODELVIEW_MATRIX, d);
    snprintf(what, sizeof what, "%s: glGetDoublev with no current context writes nothing", when);
    check_double_exact(what, -7.0, d[0]);
    glGetBooleanv(GL_DEPTH_TEST, b);
    snprintf(what, sizeof what, "%s: glGetBooleanv with no current context writes nothing", when);
    check_int(what, 7, b[0]);
    snprintf(what, sizeof what, "%s: glIsEnabled with no current context", when);
    check_int(what, GL_FALSE, glIsEnabled(GL_DEPTH_TEST));
    snprintf(what, sizeof what, "%s: glGetString with no current context is NULL", when);
    check_true(what, glGetString(GL_VENDOR) == NULL);
    {
        int untouched = 1;
        for (i = 0; i < (int)sizeof pixels; ++i) untouched = untouched && pixels[i] == 0xEE;
        snprintf(what, sizeof what, "%s: glReadPixels with no current context writes nothing", when);
        check_true(what, untouched);
    }
}

/* The state check_no_context tried to change is still the default in a context made current. */
static void check_defaults_untouched(const char *when) {
    GLfloat f[16];
    GLboolean mask[4] = {7, 7, 7, 7};
    char what[160];
    int i;
    snprintf(what, sizeof what, "%s: no error left over from the context-less calls", when);
    check_int(what, GL_NO_ERROR, glGetError());
    snprintf(what, sizeof what, "%s: GL_MATRIX_MODE", when);
    check_int(what, GL_MODELVIEW, get_int(GL_MATRIX_MODE));
    snprintf(what, sizeof what, "%s: GL_DEPTH_TEST disabled", when);
    check_int(what, GL_FALSE, glIsEnabled(GL_DEPTH_TEST));
    snprintf(what, sizeof what, "%s: GL_DEPTH_FUNC", when);
    check_int(what, GL_LESS, get_int(GL_DEPTH_FUNC));
    snprintf(what, sizeof what, "%s: GL_SHADE_MODEL", when);
    check_int(what, GL_SMOOTH, get_int(GL_SHADE_MODEL));
    snprintf(what, sizeof what, "%s: GL_CULL_FACE_MODE", when);
    check_int(what, GL_BACK, get_int(GL_CULL_FACE_MODE));
    snprintf(what, sizeof what, "%s: GL_FRONT_FACE", when);
    check_int(what, GL_CCW, get_int(GL_FRONT_FACE));
    snprintf(what, sizeof what, "%s: GL_PACK_ALIGNMENT", when);
    check_int(what, 4, get_int(GL_PACK_ALIGNMENT));
    snprintf(what, sizeof what, "%s: GL_PROJECTION_STACK_DEPTH", when);
    check_int(what, 1, get_int(GL_PROJECTION_STACK_DEPTH));
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    snprintf(what, sizeof what, "%s: GL_COLOR_WRITEMASK red", when);
    check_int(what, GL_TRUE, mask[0]);
    f[0] = -1.0f;
    glGetFloatv(GL_LINE_WIDTH, f);
    snprintf(what, sizeof what, "%s: GL_LINE_WIDTH", when);
    check_float_exact(what, 1.0f, f[0]);
    for (i = 0; i < 16; ++i) f[i] = -1.0f;
    glGetFloatv(GL_PROJECTION_MATRIX, f);
    for (i = 0; i < 16; ++i) {
        snprintf(what, sizeof what, "%s: GL_PROJECTION_MATRIX[%d] is the identity", when, i);
        check_float_exact(what, i % 5 == 0 ? 1.0f : 0.0f, f[i]);
    }
    check_viewport(when, GL_VIEWPORT, 0, 0, W, H);
}

int main(void) {
    OSMesaContext ctx;
    check_no_context("before any context");

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!check_true("OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL)", ctx != NULL)) {
        return api_finish("api_errors");
    }
    check_int("OSMesaMakeCurrent", GL_TRUE, OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H));
    check_defaults_untouched("fresh context");

    check_bad_enums();
    check_bad_values();
    check_limits();
    check_begin_end();
    check_int("no error pending at the end", GL_NO_ERROR, glGetError());

    /* Released: calls are no-ops again, and the context is unaffected when made current again. */
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    check_no_context("after release");
    check_int("OSMesaMakeCurrent again", GL_TRUE, OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H));
    check_defaults_untouched("context made current again");
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_finish("api_errors");
}
