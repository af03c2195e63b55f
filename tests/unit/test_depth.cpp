// Depth buffer formats, quantization (rules section 4) and the depth test through the API.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <cmath>

#include "framebuffer/framebuffer.hpp"
#include "test_support.hpp"

using namespace fixpipe;

TEST_CASE("depth: llvmpipe's format choice from the requested bits") {
    CHECK(choose_depth_format(24, 8) == DepthFormat::Z24S8);
    CHECK(choose_depth_format(32, 0) == DepthFormat::Z24X8);
    CHECK(choose_depth_format(24, 0) == DepthFormat::Z24X8);
    CHECK(choose_depth_format(16, 0) == DepthFormat::Z16);
    CHECK(choose_depth_format(23, 0) == DepthFormat::Z16);
    CHECK(choose_depth_format(15, 0) == DepthFormat::None);
    CHECK(choose_depth_format(0, 0) == DepthFormat::None);
}

TEST_CASE("depth: quantization of fragments and clears") {
    CHECK(quantize_depth(DepthFormat::Z24X8, 0.0f) == 0u);
    CHECK(quantize_depth(DepthFormat::Z24X8, 1.0f) == 0xFFFFFFu);
    CHECK(quantize_depth(DepthFormat::Z24X8, 0.5f) == 8388608u);  // 8388607.5 rounds to even
    CHECK(quantize_depth(DepthFormat::Z16, 1.0f) == 0xFFFFu);
    CHECK(quantize_depth(DepthFormat::Z16, 0.0f) == 0u);
    CHECK(quantize_depth(DepthFormat::Z16, 0.5f) == 32768u);  // 32767.5: the float trick rounds to even
    // Z16 equals round(z * 65535) away from ties.
    for (float z : {0.1f, 0.25f, 0.3333f, 0.7f, 0.999f})
        CHECK(quantize_depth(DepthFormat::Z16, z) == static_cast<std::uint32_t>(std::lround(z * 65535.0)));
    CHECK(quantize_depth_clear(DepthFormat::Z24X8, 1.0) == 0xFFFFFFu);
    CHECK(quantize_depth_clear(DepthFormat::Z24X8, 0.5) == 8388608u);
    CHECK(quantize_depth_clear(DepthFormat::Z16, 0.25) == 16384u);
    CHECK(float_to_ubyte(0.5f) == 128);  // 127.5 -> 128 (even)
    CHECK(float_to_ubyte(1.5f / 255.0f) == 2);
    CHECK(float_to_ubyte(-1.0f) == 0);
    CHECK(float_to_ubyte(NAN) == 0);
    CHECK(float_to_ubyte(2.0f) == 255);
}

TEST_CASE("depth: every comparison function decides which of two overlapping quads is seen") {
    struct Case { GLenum func; bool second_visible; };
    // First quad at z = 0 (window 0.5), second at z = -0.5 (window 0.25, nearer).
    for (Case cs : {Case{GL_NEVER, false}, Case{GL_LESS, true}, Case{GL_EQUAL, false}, Case{GL_LEQUAL, true},
                    Case{GL_GREATER, false}, Case{GL_NOTEQUAL, true}, Case{GL_GEQUAL, false}, Case{GL_ALWAYS, true}}) {
        for (int bits : {16, 24, 32}) {
            CAPTURE(cs.func);
            CAPTURE(bits);
            test::OffscreenContext c(8, 8, bits);
            glEnable(GL_DEPTH_TEST);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glDepthFunc(GL_ALWAYS);
            glColor3f(1, 0, 0);
            glRectf(-1, -1, 1, 1);
            glDepthFunc(cs.func);
            glColor3f(0, 1, 0);
            glBegin(GL_QUADS);
            glVertex3f(-1, -1, -0.5f);
            glVertex3f(1, -1, -0.5f);
            glVertex3f(1, 1, -0.5f);
            glVertex3f(-1, 1, -0.5f);
            glEnd();
            CHECK(c.at(4, 4)[1] == (cs.second_visible ? 255 : 0));
        }
    }
}

TEST_CASE("depth: glDepthMask(GL_FALSE) keeps the buffer; glDepthRange maps window z") {
    test::OffscreenContext c(4, 4, 24);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    GLint w, h, bpv;
    void* buf;
    REQUIRE(OSMesaGetDepthBuffer(c.ctx, &w, &h, &bpv, &buf));
    CHECK(bpv == 4);
    const auto* z = static_cast<const std::uint32_t*>(buf);
    CHECK((z[0] & 0xFFFFFF) == static_cast<std::uint32_t>(std::lrint(0.75 * 16777215.0)));
    glDepthMask(GL_FALSE);
    glRectf(-1, -1, 1, 1);
    glFinish();  // rendering is deferred until pixels are observable
    CHECK((z[5] & 0xFFFFFF) == static_cast<std::uint32_t>(std::lrint(0.75 * 16777215.0)));
    glDepthMask(GL_TRUE);
    glDepthRange(0.25, 0.75);
    glRectf(-1, -1, 1, 1);  // z_ndc = 0 -> window 0.5
    glFinish();
    CHECK((z[5] & 0xFFFFFF) == 8388608u);
    float d = 0;
    glReadPixels(1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    CHECK(d == doctest::Approx(0.5f).epsilon(1e-6));
}

TEST_CASE("accumulation buffer: load, accumulate, add, multiply and return (GL 1.5 section 4.2.4)") {
    std::vector<std::uint8_t> pixels(8 * 8 * 4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 16, nullptr);
    REQUIRE(ctx);
    REQUIRE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 8, 8));
    GLint bits = 0;
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    CHECK(bits == 16);
    glClearAccum(0.25f, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_ACCUM, 0.5f);  // a = 0.25 + 0.5 * (1, 0, 0, 1)
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_ACCUM, 0.25f);  // a = (0.75, 0, 0.25, 0.75)
    glAccum(GL_ADD, 0.125f);   // (0.875, 0.125, 0.375, 0.875)
    glAccum(GL_MULT, 0.5f);    // (0.4375, 0.0625, 0.1875, 0.4375)
    glAccum(GL_RETURN, 2.0f);  // colour = 2a
    const std::uint8_t* p = &pixels[(3 * 8 + 3) * 4];
    CHECK(p[0] == fixpipe::float_to_ubyte(0.875f));
    CHECK(p[1] == fixpipe::float_to_ubyte(0.125f));
    CHECK(p[2] == fixpipe::float_to_ubyte(0.375f));
    CHECK(p[3] == fixpipe::float_to_ubyte(0.875f));
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);  // RETURN honours the colour mask
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_MULT, 0.0f);
    glAccum(GL_RETURN, 1.0f);
    CHECK(p[0] == fixpipe::float_to_ubyte(0.875f));
    CHECK(p[1] == 0);
    glAccum(0x1234, 1.0f);
    CHECK(glGetError() == GL_INVALID_ENUM);
    OSMesaDestroyContext(ctx);
    test::OffscreenContext none(4, 4);
    glAccum(GL_LOAD, 1.0f);
    CHECK(glGetError() == GL_INVALID_OPERATION);  // no accumulation buffer
}
