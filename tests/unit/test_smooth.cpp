// GL_POINT_SMOOTH (hard-edged discs, as llvmpipe draws them) and GL_LINE_SMOOTH coverage (issue 6).
#include <GL/gl.h>
#include <doctest/doctest.h>

#include "test_support.hpp"

namespace {

using fixpipe::test::pixel_ortho;

int count_written(const fixpipe::test::OffscreenContext& off) {
    int n = 0;
    for (int y = 0; y < off.height; ++y)
        for (int x = 0; x < off.width; ++x) n += off.at(x, y)[3] != 0;
    return n;
}

}  // namespace

TEST_CASE("smooth points: discs of radius max(size, 2) / 2, no alpha ramp") {
    // Positions off the pixel grid: llvmpipe breaks exact ties (a pixel centre exactly on the
    // circle) in a way fixpipe does not reproduce (docs/fragment-operations.md), so none occur here.
    fixpipe::test::OffscreenContext off(24, 24, 0);
    REQUIRE(off.ctx);
    pixel_ortho(24, 24);
    glEnable(GL_POINT_SMOOTH);
    glColor3f(1, 1, 1);
    const float cases[4][3] = {{4.0f, 10.3f, 10.6f}, {1.0f, 10.3f, 10.6f}, {9.0f, 12.1f, 11.8f}, {13.5f, 11.7f, 12.2f}};
    for (const auto& c : cases) {
        glClear(GL_COLOR_BUFFER_BIT);
        glPointSize(c[0]);
        glBegin(GL_POINTS);
        glVertex2f(c[1], c[2]);
        glEnd();
        const double r = (c[0] > 2.0f ? c[0] : 2.0f) / 2.0;
        int expect = 0;
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                const double dx = x + 0.5 - c[1], dy = y + 0.5 - c[2];
                const bool inside = dx * dx + dy * dy < r * r;
                expect += inside;
                CHECK_MESSAGE((off.at(x, y)[3] == 255) == inside, "size " << c[0] << " pixel " << x << "," << y);
            }
        CHECK(count_written(off) == expect);
    }
    // Size 1 is drawn as size 2: the three pixel centres within distance 1 of (10.3, 10.6).
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    glVertex2f(10.3f, 10.6f);
    glEnd();
    CHECK(count_written(off) == 3);
}

TEST_CASE("smooth lines: coverage from the distance to the line and to its ends") {
    fixpipe::test::OffscreenContext off(16, 12, 0);
    REQUIRE(off.ctx);
    pixel_ortho(16, 12);
    glEnable(GL_LINE_SMOOTH);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    glVertex2f(2.0f, 5.5f);  // through the centres of row 5, from x = 2 to 12
    glVertex2f(12.0f, 5.5f);
    glEnd();
    for (int x = 0; x < 16; ++x) {
        CHECK_MESSAGE(off.at(x, 5)[3] == ((x >= 2 && x <= 11) ? 255 : 0), "x = " << x);
        CHECK(off.at(x, 4)[3] == 0);  // one pixel from the axis: coverage 0, no fragment
        CHECK(off.at(x, 6)[3] == 0);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glVertex2f(2.0f, 9.0f);  // between rows 8 and 9: half coverage on both
    glVertex2f(12.0f, 9.0f);
    glEnd();
    CHECK(off.at(6, 8)[3] == 128);  // 0.5 * 255 = 127.5 rounds to even
    CHECK(off.at(6, 9)[3] == 128);
    CHECK(off.at(6, 8)[0] == 255);  // colour itself is not scaled
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glVertex2f(2.0f, 5.5f);
    glVertex2f(12.0f, 5.5f);
    glEnd();
    CHECK(off.at(6, 4)[3] == 255);  // |d| = 1 < 1.5 + 0.5 - 1
    CHECK(off.at(6, 3)[3] == 0);    // |d| = 2: coverage 0
}

TEST_CASE("point parameters: size / sqrt(a + b*d + c*d^2), clamped to [min, max]") {
    fixpipe::test::OffscreenContext off(32, 32, 0);
    REQUIRE(off.ctx);
    pixel_ortho(32, 32);
    const GLfloat att[3] = {0.0f, 0.0f, 4.0f};  // size / sqrt(4 d^2) = size / (2 |z_eye|)
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointSize(8.0f);
    glColor3f(1, 1, 1);
    glBegin(GL_POINTS);
    glVertex3f(8.5f, 8.5f, -0.5f);  // |z_eye| = 0.5: size 8 / 1 = 8 -> 8x8 pixels
    glEnd();
    int n = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) n += off.at(x, y)[3] != 0;
    CHECK(n == 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointParameterf(GL_POINT_SIZE_MAX, 3.0f);
    glBegin(GL_POINTS);
    glVertex3f(8.5f, 8.5f, -0.5f);  // 8 clamped to 3: 3x3
    glEnd();
    n = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) n += off.at(x, y)[3] != 0;
    CHECK(n == 9);
    GLfloat v[3];
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
    CHECK(v[2] == 4.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f);
    CHECK(glGetError() == GL_INVALID_ENUM);
}
