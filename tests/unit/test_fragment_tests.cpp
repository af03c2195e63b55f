// Alpha test, stencil test and operations, logic ops, stencil clears (issue 6): function and op
// tables against values worked out by hand, and end to end through the API.
#include <GL/gl.h>
#include <GL/glext.h>
#include <doctest/doctest.h>

#include <cstdint>

#include "fragment/logic_op.hpp"
#include "fragment/tests.hpp"
#include "test_support.hpp"

using namespace fixpipe;

namespace {

using fixpipe::test::pixel_ortho;

void point(float x, float y) {
    glBegin(GL_POINTS);
    glVertex2f(x + 0.5f, y + 0.5f);
    glEnd();
}

}  // namespace

TEST_CASE("alpha test: all eight functions compare 8-bit alpha with the 8-bit reference") {
    test::OffscreenContext off(3, 1, 0);
    REQUIRE(off.ctx);
    pixel_ortho(3, 1);
    // Reference 0.5 quantizes to 128. Fragments with alpha 127, 128, 129 (glColor4ub: exact).
    const GLubyte alphas[3] = {127, 128, 129};
    // Expected pass pattern per function, for alpha 127, 128, 129 against 128.
    const bool expect[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    glEnable(GL_ALPHA_TEST);
    for (int f = 0; f < 8; ++f) {
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glAlphaFunc(GL_NEVER + f, 0.5f);
        for (int i = 0; i < 3; ++i) {
            glColor4ub(255, 255, 255, alphas[i]);
            point(static_cast<float>(i), 0);
        }
        for (int i = 0; i < 3; ++i) CHECK_MESSAGE((off.at(i, 0)[0] == 255) == expect[f][i], "func " << f << " alpha " << i);
    }
    // The reference is quantized too: 0.5019 and 0.5 both become 128, so EQUAL passes alpha 128.
    glAlphaFunc(GL_EQUAL, 128.4f / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4ub(255, 255, 255, 128);
    point(0, 0);
    CHECK(off.at(0, 0)[0] == 255);
    GLfloat ref = 0;
    glGetFloatv(GL_ALPHA_TEST_REF, &ref);
    CHECK(ref == doctest::Approx(128.4f / 255.0f));
    glAlphaFunc(GL_ALWAYS + 1, 0);
    CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("stencil: operation table") {
    const StencilOp ops[8] = {StencilOp::Keep, StencilOp::Zero, StencilOp::Replace, StencilOp::Incr,
                              StencilOp::Decr, StencilOp::Invert, StencilOp::IncrWrap, StencilOp::DecrWrap};
    // Stored value, reference 0x5A: expected result of each op.
    const std::uint8_t stored[3] = {0, 0x81, 255};
    const std::uint8_t expect[3][8] = {{0, 0, 0x5A, 1, 0, 255, 1, 255},
                                       {0x81, 0, 0x5A, 0x82, 0x80, 0x7E, 0x82, 0x80},
                                       {255, 0, 0x5A, 255, 254, 0, 0, 254}};
    for (int s = 0; s < 3; ++s)
        for (int o = 0; o < 8; ++o) CHECK(apply_stencil_op(ops[o], stored[s], 0x5A) == expect[s][o]);
    // The write mask keeps the unmasked bits.
    StencilFaceConfig f;
    f.ref = 0xFF;
    f.write_mask = 0x0F;
    CHECK(stencil_update(f, StencilOp::Replace, 0xA0) == 0xAF);
    // The value mask applies to both sides: (ref & mask) func (stored & mask).
    f.func = CompareFunc::Equal;
    f.ref = 0x13;
    f.value_mask = 0x0F;
    CHECK(stencil_passes(f, 0xF3));
    CHECK(!stencil_passes(f, 0xF4));
    f.func = CompareFunc::Less;  // ref < stored
    CHECK(stencil_passes(f, 0x04));
    CHECK(!stencil_passes(f, 0x03));
}

TEST_CASE("stencil: masking a drawing through the API, with depth fail and pass ops") {
    test::OffscreenContext off(8, 8, 24, 8);
    REQUIRE(off.ctx);
    GLint bits = 0;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    CHECK(bits == 8);
    pixel_ortho(8, 8);
    glClearStencil(0);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    // Write 1 into the left half, colour masked off.
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRectf(0, 0, 4, 8);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // Draw red only where stencil == 1.
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1, 0, 0);
    glRectf(0, 0, 8, 8);
    CHECK(off.at(1, 3)[0] == 255);
    CHECK(off.at(5, 3)[0] == 0);
    // Depth-fail op: a far rectangle behind a near one increments where depth fails.
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_KEEP);
    glBegin(GL_QUADS);  // near: object z = 0.5 is window z 0.25 under glOrtho(..., -1, 1)
    glVertex3f(0, 0, 0.5f); glVertex3f(8, 0, 0.5f); glVertex3f(8, 4, 0.5f); glVertex3f(0, 4, 0.5f);
    glEnd();
    glBegin(GL_QUADS);  // far (window z 0.75) over the whole buffer: fails depth in the bottom half
    glVertex3f(0, 0, -0.5f); glVertex3f(8, 0, -0.5f); glVertex3f(8, 8, -0.5f); glVertex3f(0, 8, -0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    // Stencil now: left-bottom 2, right-bottom 1, left-top 1, right-top 0. Probe with EQUAL.
    const int probe[4][3] = {{1, 1, 2}, {5, 1, 1}, {1, 6, 1}, {5, 6, 0}};
    for (const auto& p : probe) {
        glClear(GL_COLOR_BUFFER_BIT);
        glStencilFunc(GL_EQUAL, p[2], 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glColor3f(0, 1, 0);
        glRectf(0, 0, 8, 8);
        CHECK_MESSAGE(off.at(p[0], p[1])[1] == 255, "stencil at " << p[0] << "," << p[1] << " is " << p[2]);
    }
}

TEST_CASE("stencil: clears honour the write mask and the scissor; wrap ops") {
    test::OffscreenContext off(4, 4, 24, 8);
    REQUIRE(off.ctx);
    pixel_ortho(4, 4);
    glClearStencil(0xF0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, 4);
    glStencilMask(0x0F);
    glClearStencil(0xFF);
    glClear(GL_STENCIL_BUFFER_BIT);  // left half: 0xFF, right: 0xF0
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRectf(0, 0, 4, 4);  // left: 0xFF -> 0x00, right: 0xF1
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 0x00, 0xFF);
    glColor3f(1, 0, 0);
    glRectf(0, 0, 4, 4);
    glStencilFunc(GL_EQUAL, 0xF1, 0xFF);
    glColor3f(0, 0, 1);
    glRectf(0, 0, 4, 4);
    CHECK(off.at(0, 0)[0] == 255);
    CHECK(off.at(0, 0)[2] == 0);
    CHECK(off.at(3, 3)[0] == 0);
    CHECK(off.at(3, 3)[2] == 255);
    GLint v = 0;
    glGetIntegerv(GL_STENCIL_CLEAR_VALUE, &v);
    CHECK(v == 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ALWAYS);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glStencilFuncSeparate(GL_LEFT, GL_ALWAYS, 0, 0);
    CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("stencil: separate front and back state selects by facing") {
    test::OffscreenContext off(8, 4, 24, 8);
    REQUIRE(off.ctx);
    pixel_ortho(8, 4);
    glClearStencil(0);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFuncSeparate(GL_FRONT, GL_ALWAYS, 3, 0xFF);
    glStencilFuncSeparate(GL_BACK, GL_ALWAYS, 7, 0xFF);
    glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_QUADS);  // left: counter-clockwise (front)
    glVertex2f(0, 0); glVertex2f(4, 0); glVertex2f(4, 4); glVertex2f(0, 4);
    glEnd();
    glBegin(GL_QUADS);  // right: clockwise (back)
    glVertex2f(4, 0); glVertex2f(4, 4); glVertex2f(8, 4); glVertex2f(8, 0);
    glEnd();
    GLint v = 0;
    glGetIntegerv(GL_STENCIL_BACK_REF, &v);
    CHECK(v == 7);
    glGetIntegerv(GL_STENCIL_REF, &v);
    CHECK(v == 3);
    glStencilFunc(GL_EQUAL, 3, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1, 0, 0);
    glRectf(0, 0, 8, 4);
    glStencilFunc(GL_EQUAL, 7, 0xFF);
    glColor3f(0, 1, 0);
    glRectf(0, 0, 8, 4);
    CHECK(off.at(1, 1)[0] == 255);
    CHECK(off.at(1, 1)[1] == 0);
    CHECK(off.at(6, 1)[0] == 0);
    CHECK(off.at(6, 1)[1] == 255);
}

TEST_CASE("stencil: without a stencil buffer the test always passes") {
    test::OffscreenContext off(2, 2, 24, 0);
    REQUIRE(off.ctx);
    pixel_ortho(2, 2);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xFF);
    glColor3f(0, 0, 1);
    glRectf(0, 0, 2, 2);
    CHECK(off.at(1, 1)[2] == 255);
}

TEST_CASE("logic op: all sixteen operations on 8-bit values, and precedence over blending") {
    const std::uint8_t s = 0xCA, d = 0x9C;
    const std::uint8_t expect[16] = {0x00, 0x88, 0x42, 0xCA, 0x14, 0x9C, 0x56, 0xDE,
                                     0x21, 0xA9, 0x63, 0xEB, 0x35, 0xBD, 0x77, 0xFF};
    for (int op = 0; op < 16; ++op) CHECK(apply_logic_op(static_cast<LogicOp>(op), s, d) == expect[op]);

    test::OffscreenContext off(1, 1, 0);
    REQUIRE(off.ctx);
    pixel_ortho(1, 1);
    for (int op = 0; op < 16; ++op) {
        glDisable(GL_COLOR_LOGIC_OP);
        glDisable(GL_BLEND);
        glColor4ub(d, d, d, d);
        point(0, 0);
        glEnable(GL_COLOR_LOGIC_OP);
        glEnable(GL_BLEND);  // ignored while the logic op is on
        glBlendFunc(GL_ZERO, GL_ZERO);
        glLogicOp(GL_CLEAR + op);
        glColor4ub(s, s, s, s);
        point(0, 0);
        for (int c = 0; c < 4; ++c) CHECK(off.at(0, 0)[c] == expect[op]);
    }
    GLint v = 0;
    glGetIntegerv(GL_LOGIC_OP_MODE, &v);
    CHECK(v == GL_SET);
    glLogicOp(GL_SET + 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
}
