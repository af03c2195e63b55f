// Line stipple (issue 6): the pattern bit per step, the dashes a line is cut into, and the counter
// running on along strips but restarting for separate GL_LINES segments.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <vector>

#include "raster/line_stipple.hpp"
#include "test_support.hpp"

using namespace fixpipe;

namespace {

PipelineVertex wv(float x, float y) {
    PipelineVertex v{};
    v.window[0] = x;
    v.window[1] = y;
    v.window[3] = 1.0f;
    return v;
}

using fixpipe::test::pixel_ortho;

}  // namespace

TEST_CASE("line stipple: pattern bits with a repeat factor") {
    LineStippleConfig s;
    s.enabled = true;
    s.pattern = 0x0005;  // bits 0 and 2
    s.factor = 1;
    const bool expect1[6] = {true, false, true, false, false, false};
    for (int i = 0; i < 6; ++i) CHECK(raster::line_stipple_bit(s, i) == expect1[i]);
    s.factor = 3;  // each bit covers three steps
    const bool expect3[9] = {true, true, true, false, false, false, true, true, true};
    for (int i = 0; i < 9; ++i) CHECK(raster::line_stipple_bit(s, i) == expect3[i]);
    CHECK(raster::line_stipple_bit(s, 48) == true);  // counter 48 / 3 = 16: bit 0 again
}

TEST_CASE("line stipple: dashes of a 10-pixel line") {
    LineStippleConfig s;
    s.enabled = true;
    s.pattern = 0x0F0F;  // on 4, off 4, ...
    s.factor = 1;
    std::vector<std::pair<float, float>> dashes;
    int counter = 0;
    raster::stipple_line(wv(2.0f, 5.0f), wv(12.0f, 5.0f), s, counter,
                         [&](const PipelineVertex& p, const PipelineVertex& q) { dashes.emplace_back(p.window[0], q.window[0]); });
    REQUIRE(dashes.size() == 2);
    CHECK(dashes[0].first == 2.0f);
    CHECK(dashes[0].second == 6.0f);
    CHECK(dashes[1].first == 10.0f);
    CHECK(dashes[1].second == 12.0f);
    CHECK(counter == 10);
}

TEST_CASE("line stipple: pixels through the API; strips continue, GL_LINES restart") {
    test::OffscreenContext off(16, 2, 0);
    REQUIRE(off.ctx);
    pixel_ortho(16, 2);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0005);  // on 2, off 2, on 2, then off for 26 pixels
    glColor3f(1, 1, 1);
    glBegin(GL_LINE_STRIP);  // row 0: two segments of 3 pixels, x = 0..5
    glVertex2f(0.0f, 0.5f);
    glVertex2f(3.0f, 0.5f);
    glVertex2f(6.0f, 0.5f);
    glEnd();
    glBegin(GL_LINES);  // row 1: the same two segments as separate lines
    glVertex2f(0.0f, 1.5f);
    glVertex2f(3.0f, 1.5f);
    glVertex2f(3.0f, 1.5f);
    glVertex2f(6.0f, 1.5f);
    glEnd();
    const bool strip[6] = {true, true, false, false, true, true};
    const bool lines[6] = {true, true, false, true, true, false};
    for (int x = 0; x < 6; ++x) {
        CHECK_MESSAGE((off.at(x, 0)[0] == 255) == strip[x], "strip x = " << x);
        CHECK_MESSAGE((off.at(x, 1)[0] == 255) == lines[x], "lines x = " << x);
    }
    GLint v = 0;
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &v);
    CHECK(v == 5);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v);
    CHECK(v == 2);
    CHECK(glIsEnabled(GL_LINE_STIPPLE) == GL_TRUE);
}
