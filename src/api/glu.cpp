// GLU 1.3 matrix helpers, projection helpers and strings, written against the public GL C API only.
//
// fixpipe's images are compared pixel for pixel with Mesa's, whose programs use Mesa's libGLU 9.
// A matrix that differs in the last bit moves vertices by a subpixel now and then, so every
// function below reproduces libGLU's arithmetic exactly: the same precision (float or double) for
// every intermediate, the same operation order, and the same GL entry point at the end (e.g.
// gluLookAt multiplies a float matrix and then calls glTranslated; gluPickMatrix goes through
// glTranslatef/glScalef). This was established by experiment: tests/api/api_glu and the comparison
// harness described in its header compare our matrices with libGLU's bit for bit on Mesa.
//
// The entry points can be renamed at compile time (FIXPIPE_GLU_ENTRY) so the same source can be
// linked next to Mesa's libGLU in a comparison program.

#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>

#ifndef FIXPIPE_GLU_ENTRY
#define FIXPIPE_GLU_ENTRY(name) name
#endif

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- float vector helpers (gluLookAt) ---------------------------------------------------------------

// Scales v to unit length; a zero vector is left as it is. The squared length is summed in float,
// left to right; the square root of a float rounds the same whether taken in float or in double.
void normalize_f(float v[3]) {
    const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len == 0.0f) {
        return;
    }
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
}

// out = a x b, each component one float product difference.
void cross_f(const float a[3], const float b[3], float out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

// ---- double 4x4 helpers (gluProject / gluUnProject), column-major like GL -----------------------------

// out = m * v, each row summed left to right over the columns.
void mul_mat_vec(const double m[16], const double v[4], double out[4]) {
    for (int row = 0; row < 4; ++row) {
        out[row] = v[0] * m[0 * 4 + row] + v[1] * m[1 * 4 + row] + v[2] * m[2 * 4 + row] + v[3] * m[3 * 4 + row];
    }
}

// out = b * a as GL matrices (a applied first): out[c][r] = sum_k a[c][k] * b[k][r], k ascending.
void mul_mat_mat(const double a[16], const double b[16], double out[16]) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            out[c * 4 + r] = a[c * 4 + 0] * b[0 * 4 + r] + a[c * 4 + 1] * b[1 * 4 + r] +
                             a[c * 4 + 2] * b[2 * 4 + r] + a[c * 4 + 3] * b[3 * 4 + r];
        }
    }
}

// Cofactor of the element in column `col`, row `row` of the column-major matrix m, signed.
// The 3x3 minor is expanded along its first remaining row: for each remaining column j (ascending)
// the term is m[j][p] * (m[a][q] * m[b][s] - m[a][s] * m[b][q]) written as two triple products,
// where p < q < s are the remaining rows and a < b the other two remaining columns. The six triple
// products are accumulated left to right, each evaluated left to right, which is the evaluation
// order libGLU's inverse uses (bit-identical results were checked on random matrices).
double cofactor(const double m[16], int col, int row) {
    int cols[3];
    int rows[3];
    for (int i = 0, n = 0; i < 4; ++i) {
        if (i != col) {
            cols[n++] = i;
        }
    }
    for (int i = 0, n = 0; i < 4; ++i) {
        if (i != row) {
            rows[n++] = i;
        }
    }
    const bool negate = ((col + row) & 1) != 0;
    auto at = [m](int c, int r) { return m[c * 4 + r]; };
    const int p = rows[0], q = rows[1], s = rows[2];
    double sum = 0.0;
    bool first = true;
    for (int k = 0; k < 3; ++k) {
        const int j = cols[k];
        const int a = cols[k == 0 ? 1 : 0];
        const int b = cols[k == 2 ? 1 : 2];
        // Sign of this outer element in the 3x3 expansion, combined with the cofactor sign.
        const bool minus = ((k & 1) != 0) != negate;
        const double t1 = at(j, p) * at(a, q) * at(b, s);
        const double t2 = at(j, p) * at(a, s) * at(b, q);
        if (first) {
            sum = minus ? -t1 : t1;
            first = false;
        } else {
            sum = minus ? sum - t1 : sum + t1;
        }
        sum = minus ? sum + t2 : sum - t2;
    }
    return sum;
}

// inverse = m^-1 by the adjugate; false (and inverse untouched) when the determinant is exactly 0.
bool invert(const double m[16], double inverse[16]) {
    double adj[16];
    // adj[c][r] is the cofactor of m's element at column r, row c (the transpose of the cofactors).
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            adj[c * 4 + r] = cofactor(m, r, c);
        }
    }
    double det = m[0] * adj[0] + m[1] * adj[4] + m[2] * adj[8] + m[3] * adj[12];
    if (det == 0.0) {
        return false;
    }
    det = 1.0 / det;
    for (int i = 0; i < 16; ++i) {
        inverse[i] = adj[i] * det;
    }
    return true;
}

const GLubyte *as_glubyte(const char *text) { return reinterpret_cast<const GLubyte *>(text); }

} // namespace

extern "C" {

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluLookAt)(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX,
                                                  GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY,
                                                  GLdouble upZ) {
    // The differences are taken in double and rounded to float once; everything after is float.
    float forward[3] = {static_cast<float>(centerX - eyeX), static_cast<float>(centerY - eyeY),
                        static_cast<float>(centerZ - eyeZ)};
    float up[3] = {static_cast<float>(upX), static_cast<float>(upY), static_cast<float>(upZ)};
    float side[3];

    normalize_f(forward);
    cross_f(forward, up, side);
    normalize_f(side);
    cross_f(side, forward, up);

    // Rows of the rotation: side, recomputed up, -forward (column-major storage).
    const GLfloat m[16] = {side[0], up[0], -forward[0], 0.0f,  //
                           side[1], up[1], -forward[1], 0.0f,  //
                           side[2], up[2], -forward[2], 0.0f,  //
                           0.0f,    0.0f,  0.0f,        1.0f};
    glMultMatrixf(m);
    glTranslated(-eyeX, -eyeY, -eyeZ);
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluPerspective)(GLdouble fovy, GLdouble aspect, GLdouble zNear,
                                                       GLdouble zFar) {
    const double half_angle = fovy / 2 * kPi / 180;
    const double depth = zFar - zNear;
    const double sine = std::sin(half_angle);
    // Degenerate input (no depth range, zero field of view, zero aspect) leaves the matrix alone.
    if (depth == 0.0 || sine == 0.0 || aspect == 0.0) {
        return;
    }
    const double cotangent = std::cos(half_angle) / sine;
    const GLdouble m[16] = {cotangent / aspect, 0.0, 0.0, 0.0,                     //
                            0.0, cotangent, 0.0, 0.0,                              //
                            0.0, 0.0, -(zFar + zNear) / depth, -1.0,               //
                            0.0, 0.0, -2 * zNear * zFar / depth, 0.0};
    glMultMatrixd(m);
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluOrtho2D)(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
    glOrtho(left, right, bottom, top, -1.0, 1.0);
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluPickMatrix)(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY,
                                                      GLint *viewport) {
    // An empty or inverted pick region leaves the matrix alone.
    if (delX <= 0 || delY <= 0) {
        return;
    }
    // Computed in double, handed to GL in float.
    const double vx = viewport[0], vy = viewport[1], vw = viewport[2], vh = viewport[3];
    glTranslatef(static_cast<GLfloat>((vw - 2 * (x - vx)) / delX), static_cast<GLfloat>((vh - 2 * (y - vy)) / delY),
                 0.0f);
    glScalef(static_cast<GLfloat>(vw / delX), static_cast<GLfloat>(vh / delY), 1.0f);
}

GLAPI GLint GLAPIENTRY FIXPIPE_GLU_ENTRY(gluProject)(GLdouble objX, GLdouble objY, GLdouble objZ,
                                                    const GLdouble *model, const GLdouble *proj, const GLint *view,
                                                    GLdouble *winX, GLdouble *winY, GLdouble *winZ) {
    const double obj[4] = {objX, objY, objZ, 1.0};
    double eye[4];
    double clip[4];
    mul_mat_vec(model, obj, eye);
    mul_mat_vec(proj, eye, clip);
    if (clip[3] == 0.0) {
        return GL_FALSE;
    }
    double ndc[3] = {clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]};
    // [-1, 1] to [0, 1], then to the viewport; z stays in [0, 1] (no depth range applied).
    for (double &c : ndc) {
        c = c * 0.5 + 0.5;
    }
    *winX = ndc[0] * view[2] + view[0];
    *winY = ndc[1] * view[3] + view[1];
    *winZ = ndc[2];
    return GL_TRUE;
}

GLAPI GLint GLAPIENTRY FIXPIPE_GLU_ENTRY(gluUnProject)(GLdouble winX, GLdouble winY, GLdouble winZ,
                                                      const GLdouble *model, const GLdouble *proj, const GLint *view,
                                                      GLdouble *objX, GLdouble *objY, GLdouble *objZ) {
    double combined[16];
    double inverse[16];
    mul_mat_mat(model, proj, combined);
    if (!invert(combined, inverse)) {
        return GL_FALSE;
    }
    double ndc[4] = {(winX - view[0]) / view[2], (winY - view[1]) / view[3], winZ, 1.0};
    for (int i = 0; i < 3; ++i) {
        ndc[i] = ndc[i] * 2 - 1;
    }
    double obj[4];
    mul_mat_vec(inverse, ndc, obj);
    if (obj[3] == 0.0) {
        return GL_FALSE;
    }
    *objX = obj[0] / obj[3];
    *objY = obj[1] / obj[3];
    *objZ = obj[2] / obj[3];
    return GL_TRUE;
}

GLAPI const GLubyte *GLAPIENTRY FIXPIPE_GLU_ENTRY(gluErrorString)(GLenum error) {
    switch (error) {
    case GL_NO_ERROR: return as_glubyte("no error");
    case GL_INVALID_ENUM: return as_glubyte("invalid enumerant");
    case GL_INVALID_VALUE: return as_glubyte("invalid value");
    case GL_INVALID_OPERATION: return as_glubyte("invalid operation");
    case GL_STACK_OVERFLOW: return as_glubyte("stack overflow");
    case GL_STACK_UNDERFLOW: return as_glubyte("stack underflow");
    case GL_OUT_OF_MEMORY: return as_glubyte("out of memory");
    case 0x0506: return as_glubyte("invalid framebuffer operation"); // GL_INVALID_FRAMEBUFFER_OPERATION
    case 0x8031: return as_glubyte("table too large");               // GL_TABLE_TOO_LARGE (imaging subset)
    case GLU_INVALID_ENUM: return as_glubyte("invalid enumerant");
    case GLU_INVALID_VALUE: return as_glubyte("invalid value");
    case GLU_OUT_OF_MEMORY: return as_glubyte("out of memory");
    case GLU_INCOMPATIBLE_GL_VERSION: return as_glubyte("incompatible gl version");
    case GLU_INVALID_OPERATION: return as_glubyte("invalid operation");
    default: return nullptr; // unknown codes (tessellator/NURBS texts arrive with those issues)
    }
}

GLAPI const GLubyte *GLAPIENTRY FIXPIPE_GLU_ENTRY(gluGetString)(GLenum name) {
    switch (name) {
    case GLU_VERSION: return as_glubyte("1.3");
    // No GLU extension is implemented yet (Mesa's libGLU lists the NURBS tessellator and object-space
    // tessellation, which fixpipe does not have).
    case GLU_EXTENSIONS: return as_glubyte("");
    default: return nullptr;
    }
}

} // extern "C"
