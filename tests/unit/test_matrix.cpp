// Matrix arithmetic and the matrix entry points, against hand-computed matrices.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <cmath>

#include "state/matrix.hpp"
#include "test_support.hpp"

using fixpipe::Matrix;

namespace {

Matrix from_rows(std::initializer_list<float> rows) {
    Matrix m;
    int i = 0;
    for (float v : rows) {
        m.at(i / 4, i % 4) = v;
        ++i;
    }
    return m;
}

Matrix read_matrix(GLenum which) {
    Matrix m;
    glGetFloatv(which, m.m.data());
    return m;
}

}  // namespace

TEST_CASE("matrix: product is row-by-column with GL's column-major storage") {
    const Matrix a = from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
    const Matrix b = from_rows({2, 0, 0, 1, 0, 3, 0, 2, 0, 0, 4, 3, 0, 0, 0, 1});
    const Matrix p = fixpipe::multiply(a, b);
    // Row 0 of a times the columns of b, by hand.
    CHECK(p.at(0, 0) == 2.0f);
    CHECK(p.at(0, 1) == 6.0f);
    CHECK(p.at(0, 2) == 12.0f);
    CHECK(p.at(0, 3) == 1 + 4 + 9 + 4.0f);
    CHECK(p.at(3, 3) == 13 + 28 + 45 + 16.0f);
    CHECK(fixpipe::multiply(Matrix::identity(), a) == a);
    CHECK(fixpipe::multiply(a, Matrix::identity()) == a);
}

TEST_CASE("matrix: glTranslate, glScale, glRotate, glFrustum, glOrtho build the spec's matrices") {
    fixpipe::test::OffscreenContext c(4, 4);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 4, 8);
    CHECK(read_matrix(GL_MODELVIEW_MATRIX) == from_rows({2, 0, 0, 1, 0, 4, 0, 2, 0, 0, 8, 3, 0, 0, 0, 1}));

    glLoadIdentity();
    glRotatef(90, 0, 0, 1);
    const Matrix r = read_matrix(GL_MODELVIEW_MATRIX);
    // Mesa's rule: radians rounded to float, then cosf: cos(90 degrees) is -4.37e-8, not 0.
    const float c90 = std::cos(static_cast<float>(90.0 * M_PI / 180.0));
    CHECK(c90 == doctest::Approx(-4.371139e-08f).epsilon(1e-6));
    CHECK(r.at(0, 0) == c90);
    CHECK(r.at(0, 1) == -1.0f);
    CHECK(r.at(1, 0) == 1.0f);
    CHECK(r.at(2, 2) == 1.0f);
    CHECK(r.at(3, 3) == 1.0f);

    glLoadIdentity();
    glRotatef(180, 1, 0, 0);  // about +x: y and z flip
    const Matrix rx = read_matrix(GL_MODELVIEW_MATRIX);
    CHECK(rx.at(1, 1) == -1.0f);
    CHECK(rx.at(2, 2) == -1.0f);
    CHECK(rx.at(0, 0) == 1.0f);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -2, 2, 1, 3);
    const Matrix f = read_matrix(GL_PROJECTION_MATRIX);
    CHECK(f.at(0, 0) == 1.0f);
    CHECK(f.at(1, 1) == 0.5f);
    CHECK(f.at(2, 2) == -2.0f);  // -(f+n)/(f-n)
    CHECK(f.at(2, 3) == -3.0f);  // -2fn/(f-n)
    CHECK(f.at(3, 2) == -1.0f);
    CHECK(f.at(3, 3) == 0.0f);

    glLoadIdentity();
    glOrtho(0, 4, 0, 8, -1, 1);
    CHECK(read_matrix(GL_PROJECTION_MATRIX) == from_rows({0.5f, 0, 0, -1, 0, 0.25f, 0, -1, 0, 0, -1, 0, 0, 0, 0, 1}));
}

TEST_CASE("matrix: transpose loads and multiplies") {
    fixpipe::test::OffscreenContext c(4, 4);
    const float rows[16] = {1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadTransposeMatrixf(rows);
    Matrix m = read_matrix(GL_MODELVIEW_MATRIX);
    CHECK(m.m[12] == 5.0f);
    CHECK(m.m[13] == 6.0f);
    CHECK(m.m[14] == 7.0f);
    glMultTransposeMatrixf(rows);
    m = read_matrix(GL_MODELVIEW_MATRIX);
    CHECK(m.m[12] == 10.0f);
    float t[16];
    glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, t);
    CHECK(t[3] == 10.0f);
}

TEST_CASE("matrix: stack depths, overflow and underflow leave the matrix unchanged") {
    fixpipe::test::OffscreenContext c(4, 4);
    struct Stack { GLenum mode, depth_query; int max; };
    for (Stack s : {Stack{GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, 32}, Stack{GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, 32},
                    Stack{GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, 10}}) {
        CAPTURE(s.mode);
        glMatrixMode(s.mode);
        glLoadIdentity();
        glPopMatrix();
        CHECK(glGetError() == GL_STACK_UNDERFLOW);
        for (int i = 1; i < s.max; ++i) glPushMatrix();
        CHECK(glGetError() == GL_NO_ERROR);
        GLint depth = 0;
        glGetIntegerv(s.depth_query, &depth);
        CHECK(depth == s.max);
        glTranslatef(1, 2, 3);
        glPushMatrix();
        CHECK(glGetError() == GL_STACK_OVERFLOW);
        glGetIntegerv(s.depth_query, &depth);
        CHECK(depth == s.max);
        float m[16];
        glGetFloatv(s.mode == GL_MODELVIEW ? GL_MODELVIEW_MATRIX : s.mode == GL_PROJECTION ? GL_PROJECTION_MATRIX : GL_TEXTURE_MATRIX, m);
        CHECK(m[12] == 1.0f);
        for (int i = 1; i < s.max; ++i) glPopMatrix();
        CHECK(glGetError() == GL_NO_ERROR);
    }
    GLint v = 0;
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &v);
    CHECK(v == 32);
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &v);
    CHECK(v == 32);
    glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &v);
    CHECK(v == 10);
}

TEST_CASE("matrix: glFrustum and glOrtho reject degenerate volumes without changing the matrix") {
    fixpipe::test::OffscreenContext c(4, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 0, 10);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, 1, 1);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glFrustum(1, 1, -1, 1, 1, 2);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glOrtho(0, 1, 2, 2, -1, 1);
    CHECK(glGetError() == GL_INVALID_VALUE);
    CHECK(read_matrix(GL_PROJECTION_MATRIX) == Matrix::identity());
}
