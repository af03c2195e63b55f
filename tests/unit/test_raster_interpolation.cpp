// Exact pixels of smooth-shaded triangles drawn through the GL API, against a per-pixel model of
// llvmpipe's rules written here independently of the rasterizer (rules sections 1-3): window
// mapping, snapping, edge functions with the fill bias, float plane setup, perspective division
// and round-half-even quantization.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "test_support.hpp"

namespace {

struct Vtx { float x, y, z, w; float rgba[4]; };

struct Model {
    int W, H;
    // Window coordinates, y down, as the rules define them for a full-buffer viewport.
    void window(const Vtx& v, float& xw, float& yw, float& oow) const {
        oow = 1.0f / v.w;
        xw = v.x * oow * (W * 0.5f) + (W * 0.5f);
        yw = v.y * oow * (-H * 0.5f) + (static_cast<float>(H) - (0.0f + H * 0.5f));
    }

    // Expected RGBA8 at top-down pixel (px, py), or nothing when not covered.
    bool pixel(const std::array<Vtx, 3>& in, int px, int py, std::uint8_t out[4]) const {
        float xw[3], yw[3], oow[3];
        for (int i = 0; i < 3; ++i) window(in[i], xw[i], yw[i], oow[i]);
        long long X[3], Y[3];
        for (int i = 0; i < 3; ++i) {
            X[i] = std::llrint(std::nearbyint((xw[i] - 0.5f) * 256.0f));
            Y[i] = std::llrint(std::nearbyint((yw[i] - 0.5f) * 256.0f));
        }
        int o[3] = {0, 1, 2};
        const long long area = (X[0] - X[1]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[0] - Y[1]);
        if (area == 0) return false;
        if (area < 0) std::swap(o[0], o[1]);
        for (int e = 0; e < 3; ++e) {
            const int i = o[e], j = o[(e + 1) % 3];
            const long long dcdx = Y[i] - Y[j], dcdy = X[i] - X[j];
            long long c = dcdx * X[i] - dcdy * Y[i];
            if (dcdx < 0 || (dcdx == 0 && dcdy < 0)) c += 1;
            if (c + 256 * (dcdy * py - dcdx * px) <= 0) return false;
        }
        const int a = o[0], b = o[1], d = o[2];
        const float dx01 = xw[a] - xw[b], dy01 = yw[a] - yw[b], dx20 = xw[d] - xw[a], dy20 = yw[d] - yw[a];
        const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
        auto eval = [&](float va, float vb, float vd) {
            const float da01 = va - vb, da20 = vd - va;
            const float dadx = da01 * (dy20 * ooa) - da20 * (dy01 * ooa);
            const float dady = da20 * (dx01 * ooa) - da01 * (dx20 * ooa);
            const float a0 = va - (dadx * (xw[a] - 0.5f) + dady * (yw[a] - 0.5f));
            return dady * static_cast<float>(py) + (dadx * static_cast<float>(px) + a0);
        };
        const float w = eval(oow[a], oow[b], oow[d]);
        for (int c = 0; c < 4; ++c) {
            const float v = eval(in[a].rgba[c] * oow[a], in[b].rgba[c] * oow[b], in[d].rgba[c] * oow[d]) / w;
            const float cl = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
            out[c] = static_cast<std::uint8_t>(std::nearbyint(cl * 255.0f));
        }
        return true;
    }
};

void draw(const std::array<Vtx, 3>& t) {
    glBegin(GL_TRIANGLES);
    for (const Vtx& v : t) {
        glColor4fv(v.rgba);
        glVertex4f(v.x, v.y, v.z, v.w);
    }
    glEnd();
}

struct Rng {
    std::uint32_t s = 88172645u;
    float uniform() { s ^= s << 13; s ^= s >> 17; s ^= s << 5; return static_cast<float>(s & 0xFFFFFF) / 16777216.0f; }
};

void check_against_model(bool perspective) {
    const int W = 96, H = 72;
    fixpipe::test::OffscreenContext ctx(W, H, 0);
    const Model model{W, H};
    Rng rng;
    int checked = 0;
    for (int n = 0; n < 40; ++n) {
        std::array<Vtx, 3> t;
        for (Vtx& v : t) {
            v.w = perspective ? 0.5f + 2.0f * rng.uniform() : 1.0f;
            v.x = (rng.uniform() * 2.0f - 1.0f) * 0.95f * v.w;
            v.y = (rng.uniform() * 2.0f - 1.0f) * 0.95f * v.w;
            v.z = 0.0f;
            for (float& c : v.rgba) c = rng.uniform();
        }
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        draw(t);
        for (int py = 0; py < H; ++py)
            for (int px = 0; px < W; ++px) {
                std::uint8_t expected[4] = {0, 0, 0, 0};
                const bool covered = model.pixel(t, px, py, expected);
                const std::uint8_t* got = ctx.at_row(px, py);
                CAPTURE(n);
                CAPTURE(px);
                CAPTURE(py);
                for (int c = 0; c < 4; ++c) REQUIRE(static_cast<int>(got[c]) == static_cast<int>(expected[c]));
                checked += covered;
            }
    }
    CHECK(checked > 10000);
}

}  // namespace

TEST_CASE("interpolation: affine smooth triangles match the rules model exactly") { check_against_model(false); }

TEST_CASE("interpolation: perspective-correct colours (w != 1) match the rules model exactly") { check_against_model(true); }

TEST_CASE("interpolation: flat shading takes the provoking (last) vertex's colour") {
    fixpipe::test::OffscreenContext ctx(16, 16, 0);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-1, -1);
    glColor3f(0, 1, 0);
    glVertex2f(1, -1);
    glColor3f(0, 0, 1);
    glVertex2f(-1, 1);
    glEnd();
    const std::uint8_t* p = ctx.at(2, 2);
    CHECK(p[0] == 0);
    CHECK(p[1] == 0);
    CHECK(p[2] == 255);
    // GL_POLYGON: the first vertex is the provoking vertex.
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0);
    glVertex2f(-1, -1);
    glColor3f(0, 1, 0);
    glVertex2f(1, -1);
    glColor3f(0, 0, 1);
    glVertex2f(1, 1);
    glColor3f(1, 1, 1);
    glVertex2f(-1, 1);
    glEnd();
    p = ctx.at(8, 8);
    CHECK(p[0] == 255);
    CHECK(p[1] == 0);
    CHECK(p[2] == 0);
}
