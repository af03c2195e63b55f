// Blending (issue 6): every factor x equation at pixel level, through the GL API, against an
// independent statement of llvmpipe's 8-bit arithmetic (rules section 3) written here in double
// precision; and the arithmetic's known deviations from exact rounding.
#include <GL/gl.h>
#include <GL/glext.h>
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fragment/blend.hpp"
#include "test_support.hpp"

using namespace fixpipe;

namespace {

const GLenum kFactors[15] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                             GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                             GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR,
                             GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};
const GLenum kEquations[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};

// The independent model: x*f/255 with llvmpipe's rounding written as floor divisions in double.
double muln(double x, double f) {
    const double t = x * f;
    return std::floor((t + std::floor(t / 256.0) + 128.0) / 256.0);
}

double factor(GLenum f, int c, const int s[4], const int d[4], const int k[4]) {
    switch (f) {
        case GL_ZERO: return 0;
        case GL_ONE: return 255;
        case GL_SRC_COLOR: return s[c];
        case GL_ONE_MINUS_SRC_COLOR: return 255 - s[c];
        case GL_DST_COLOR: return d[c];
        case GL_ONE_MINUS_DST_COLOR: return 255 - d[c];
        case GL_SRC_ALPHA: return s[3];
        case GL_ONE_MINUS_SRC_ALPHA: return 255 - s[3];
        case GL_DST_ALPHA: return d[3];
        case GL_ONE_MINUS_DST_ALPHA: return 255 - d[3];
        case GL_SRC_ALPHA_SATURATE: return c == 3 ? 255 : (s[3] < 255 - d[3] ? s[3] : 255 - d[3]);
        case GL_CONSTANT_COLOR: return k[c];
        case GL_ONE_MINUS_CONSTANT_COLOR: return 255 - k[c];
        case GL_CONSTANT_ALPHA: return k[3];
        default: return 255 - k[3];  // GL_ONE_MINUS_CONSTANT_ALPHA
    }
}

int expected_channel(GLenum eq, GLenum sf, GLenum df, int c, const int s[4], const int d[4], const int k[4]) {
    if (eq == GL_MIN) return s[c] < d[c] ? s[c] : d[c];
    if (eq == GL_MAX) return s[c] > d[c] ? s[c] : d[c];
    const double a = muln(s[c], factor(sf, c, s, d, k)), b = muln(d[c], factor(df, c, s, d, k));
    double r = eq == GL_FUNC_ADD ? a + b : eq == GL_FUNC_SUBTRACT ? a - b : b - a;
    if (r < 0) r = 0;
    if (r > 255) r = 255;
    return static_cast<int>(r);
}

std::uint32_t next(std::uint32_t& x) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return x;
}

constexpr int kW = 32, kH = 32;

void point_grid(const int (*colors)[4]) {
    glBegin(GL_POINTS);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const int* c = colors[y * kW + x];
            glColor4ub(static_cast<GLubyte>(c[0]), static_cast<GLubyte>(c[1]), static_cast<GLubyte>(c[2]),
                       static_cast<GLubyte>(c[3]));
            glVertex2f(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        }
    glEnd();
}

}  // namespace

TEST_CASE("blend: the 8-bit product and its deviation from exact rounding") {
    CHECK(mul_unorm8(255, 255) == 255);
    CHECK(mul_unorm8(0, 200) == 0);
    for (unsigned x = 0; x < 256; ++x) {
        CHECK(mul_unorm8(x, 255) == x);  // ONE is exact
        CHECK(mul_unorm8(x, 0) == 0);
    }
    // Exact rounding would give round(128*179/255) = round(89.85) = 90; MULN agrees here ...
    CHECK(mul_unorm8(128, 179) == 90);
    // ... and for all but 24 operand pairs, e.g. 152*229/255 = 136.502 rounds to 137, MULN gives 136.
    CHECK(mul_unorm8(152, 229) == 136);
    int differ = 0;
    for (unsigned a = 0; a < 256; ++a)
        for (unsigned b = 0; b < 256; ++b)
            if (mul_unorm8(a, b) != static_cast<unsigned>(std::lround(a * b / 255.0))) ++differ;
    CHECK(differ == 24);
    // Standard alpha blending rounds each product separately: about a quarter of (s, d, a)
    // combinations differ from round((s*a + d*(255-a)) / 255) (rules section 3).
    int blend_differ = 0, total = 0;
    for (unsigned sv = 0; sv < 256; sv += 3)
        for (unsigned dv = 0; dv < 256; dv += 5)
            for (unsigned av = 0; av < 256; av += 7, ++total)
                if (std::min(255u, mul_unorm8(sv, av) + mul_unorm8(dv, 255 - av)) !=
                    static_cast<unsigned>(std::lround((sv * av + dv * (255.0 - av)) / 255.0)))
                    ++blend_differ;
    CHECK(blend_differ > total / 5);
    CHECK(blend_differ < total / 3);
}

TEST_CASE("blend: every factor x every equation, per pixel, through the API") {
    test::OffscreenContext off(kW, kH, 0);
    REQUIRE(off.ctx);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kW, 0, kH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static int dst[kW * kH][4], src[kW * kH][4];
    std::uint32_t rng = 0x1234567u;
    int mismatches = 0, checked = 0;
    for (GLenum eq : kEquations)
        for (GLenum sf : kFactors)
            for (GLenum df : kFactors) {
                for (int i = 0; i < kW * kH; ++i)
                    for (int c = 0; c < 4; ++c) {
                        dst[i][c] = static_cast<int>(next(rng) & 255u);
                        src[i][c] = static_cast<int>(next(rng) & 255u);
                    }
                // Include the corner values 0 and 255 in every channel.
                for (int c = 0; c < 4; ++c) { src[0][c] = 0; src[1][c] = 255; dst[2][c] = 0; dst[3][c] = 255; }
                const int k[4] = {static_cast<int>(next(rng) & 255u), static_cast<int>(next(rng) & 255u),
                                  static_cast<int>(next(rng) & 255u), static_cast<int>(next(rng) & 255u)};
                glDisable(GL_BLEND);
                point_grid(dst);
                glEnable(GL_BLEND);
                glBlendColor(k[0] / 255.0f, k[1] / 255.0f, k[2] / 255.0f, k[3] / 255.0f);
                glBlendEquation(eq);
                glBlendFunc(sf, df);
                point_grid(src);
                for (int y = 0; y < kH; ++y)
                    for (int x = 0; x < kW; ++x) {
                        const int i = y * kW + x;
                        const std::uint8_t* p = off.at(x, y);
                        for (int c = 0; c < 4; ++c) {
                            ++checked;
                            if (p[c] != expected_channel(eq, sf, df, c, src[i], dst[i], k)) ++mismatches;
                        }
                    }
            }
    CHECK(checked == 5 * 15 * 15 * kW * kH * 4);
    CHECK(mismatches == 0);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("blend: separate RGB and alpha functions and equations") {
    test::OffscreenContext off(4, 1, 0);
    REQUIRE(off.ctx);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 4, 0, 1, -1, 1);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);  // quantized: 51, 102, 153, 204
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_MAX);
    glBegin(GL_POINTS);
    glColor4ub(200, 100, 0, 128);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    const std::uint8_t* p = off.at(0, 0);
    CHECK(p[0] == muln(200, 128) + muln(51, 127));
    CHECK(p[1] == muln(100, 128) + muln(102, 127));
    CHECK(p[2] == muln(0, 128) + muln(153, 127));
    CHECK(p[3] == 204);  // MAX(128, 204): the factors do not apply
    GLint v = 0;
    glGetIntegerv(GL_BLEND_SRC_RGB, &v);
    CHECK(v == GL_SRC_ALPHA);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &v);
    CHECK(v == GL_ZERO);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &v);
    CHECK(v == GL_MAX);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &v);
    CHECK(v == GL_FUNC_ADD);
}

TEST_CASE("blend: a buffer without alpha reads destination alpha as 1") {
    std::uint8_t src[4] = {100, 150, 200, 77}, dst[4] = {10, 20, 30, 255}, out[4];
    BlendConfig cfg;
    cfg.src_rgb = cfg.src_alpha = BlendFactor::OneMinusDstAlpha;  // 0 when Ad = 255
    cfg.dst_rgb = cfg.dst_alpha = BlendFactor::DstAlpha;          // 1
    blend_pixel(cfg, src, dst, out);
    CHECK(out[0] == 10);
    CHECK(out[1] == 20);
    CHECK(out[2] == 30);
}

TEST_CASE("blend: errors and state") {
    test::OffscreenContext off(2, 2, 0);
    REQUIRE(off.ctx);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    CHECK(glGetError() == GL_NO_ERROR);
    glBlendFunc(GL_SRC_ALPHA, GL_ALWAYS);
    CHECK(glGetError() == GL_INVALID_ENUM);
    GLint v = 0;
    glGetIntegerv(GL_BLEND_DST, &v);
    CHECK(v == GL_ONE);  // unchanged by the failed call
    glBlendEquation(GL_ADD);  // GL_ADD is an accumulation op, not a blend equation
    CHECK(glGetError() == GL_INVALID_ENUM);
    glBlendColor(2.0f, -1.0f, 0.25f, 0.5f);
    GLfloat c[4];
    glGetFloatv(GL_BLEND_COLOR, c);
    CHECK(c[0] == 1.0f);
    CHECK(c[1] == 0.0f);
    CHECK(c[2] == 0.25f);
    glBegin(GL_TRIANGLES);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    CHECK(glIsEnabled(GL_BLEND) == GL_FALSE);
    glEnable(GL_BLEND);
    CHECK(glIsEnabled(GL_BLEND) == GL_TRUE);
}
