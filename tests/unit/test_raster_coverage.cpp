// Triangle coverage: watertight meshes cover each pixel exactly once; the fill rule and the
// subpixel snapping follow llvmpipe (rules sections 1 and 2).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "raster/triangle.hpp"

using namespace fixpipe;

namespace {

struct CoverageCounter {
    int width, height;
    std::vector<int> count;
    CoverageCounter(int w, int h) : width(w), height(h), count(static_cast<std::size_t>(w) * h, 0) {}
    void operator()(const FragmentSpan& s) {
        for (int i = 0; i < s.length; ++i)
            if (s.mask >> i & 1) ++count[static_cast<std::size_t>(s.row) * width + s.x + i];
    }
    int at(int x, int row) const { return count[static_cast<std::size_t>(row) * width + x]; }
};

PipelineVertex at(float x, float y) {
    PipelineVertex v{};
    v.window[0] = x;
    v.window[1] = y;
    v.window[2] = 0.5f;
    v.window[3] = 1.0f;
    return v;
}

struct Rasterizer {
    VaryingSet none;
    raster::TriangleOptions opt;
    raster::PixelRect clip;
    Rasterizer(int w, int h) : clip{0, 0, w, h} { opt.varyings = &none; }
    template <class Sink>
    void tri(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, Sink& sink) {
        raster::rasterize_triangle(a, b, c, clip, opt, sink);
    }
};

// Deterministic jitter in [-0.5, 0.5), xorshift so results do not depend on the C library.
struct Jitter {
    std::uint32_t s = 2463534242u;
    float next() {
        s ^= s << 13; s ^= s >> 17; s ^= s << 5;
        return static_cast<float>(s & 0xFFFF) / 65536.0f - 0.5f;
    }
};

}  // namespace

TEST_CASE("coverage: a jittered grid of 1152 triangles covers every pixel of its area exactly once") {
    const int W = 200, H = 150, NX = 32, NY = 18;
    Jitter j;
    // Interior grid points are jittered (so edges run at all angles); the border stays straight.
    std::vector<float> gx((NX + 1) * (NY + 1)), gy((NX + 1) * (NY + 1));
    const float x0 = 10.25f, y0 = 7.75f, dx = 5.5f, dy = 7.3f;
    for (int r = 0; r <= NY; ++r)
        for (int c = 0; c <= NX; ++c) {
            const bool border = r == 0 || c == 0 || r == NY || c == NX;
            gx[r * (NX + 1) + c] = x0 + c * dx + (border ? 0 : j.next() * 2.0f);
            gy[r * (NX + 1) + c] = y0 + r * dy + (border ? 0 : j.next() * 2.0f);
        }
    Rasterizer rz(W, H);
    CoverageCounter cov(W, H);
    int triangles = 0;
    for (int r = 0; r < NY; ++r)
        for (int c = 0; c < NX; ++c) {
            auto p = [&](int rr, int cc) { return at(gx[rr * (NX + 1) + cc], gy[rr * (NX + 1) + cc]); };
            // Alternate the diagonal and the winding so both orientations and both edge
            // directions meet along shared edges.
            if ((r + c) & 1) {
                rz.tri(p(r, c), p(r, c + 1), p(r + 1, c + 1), cov);
                rz.tri(p(r + 1, c + 1), p(r + 1, c), p(r, c), cov);
            } else {
                rz.tri(p(r, c), p(r + 1, c), p(r, c + 1), cov);
                rz.tri(p(r + 1, c + 1), p(r, c + 1), p(r + 1, c), cov);
            }
            triangles += 2;
        }
    CHECK(triangles >= 1000);
    // The union is the rectangle [x0, x0+NX*dx] x [y0, y0+NY*dy]; pixel centres strictly inside it
    // are covered once, all others never (no centre lies on the boundary here).
    int covered = 0;
    for (int row = 0; row < H; ++row)
        for (int x = 0; x < W; ++x) {
            const float cx = x + 0.5f, cy = row + 0.5f;
            const bool inside = cx > x0 && cx < x0 + NX * dx && cy > y0 && cy < y0 + NY * dy;
            CAPTURE(x);
            CAPTURE(row);
            REQUIRE(cov.at(x, row) == (inside ? 1 : 0));
            covered += cov.at(x, row);
        }
    CHECK(covered > 15000);
}

TEST_CASE("coverage: a fan of 1000 thin triangles around a centre has no holes and no double hits") {
    const int W = 160, H = 160, N = 1000;
    Rasterizer rz(W, H);
    CoverageCounter cov(W, H);
    const float cx = 80.3f, cy = 79.6f, R = 70.0f;
    std::vector<PipelineVertex> ring(N);
    for (int i = 0; i < N; ++i) {
        const double a = 2.0 * M_PI * i / N;
        ring[i] = at(cx + static_cast<float>(R * std::cos(a)), cy + static_cast<float>(R * std::sin(a)));
    }
    const PipelineVertex centre = at(cx, cy);
    for (int i = 0; i < N; ++i) rz.tri(centre, ring[i], ring[(i + 1) % N], cov);
    // Inside a circle of radius R*cos(pi/N) - 1 every pixel must be covered exactly once;
    // anywhere, nothing more than once.
    const float r_in = R * static_cast<float>(std::cos(M_PI / N)) - 1.0f;
    for (int row = 0; row < H; ++row)
        for (int x = 0; x < W; ++x) {
            CAPTURE(x);
            CAPTURE(row);
            REQUIRE(cov.at(x, row) <= 1);
            const float ddx = x + 0.5f - cx, ddy = row + 0.5f - cy;
            if (ddx * ddx + ddy * ddy < r_in * r_in) REQUIRE(cov.at(x, row) == 1);
        }
}

TEST_CASE("fill rule: vertices on pixel centres; left and (GL) bottom edges inclusive") {
    // Rectangle from (2.5, 2.5) to (6.5, 5.5) in top-down window coordinates, i.e. through the
    // centres of pixels x = 2 and x = 6, rows 2 and 5. GL's bottom edge is the larger row.
    for (int order = 0; order < 2; ++order) {
        Rasterizer rz(10, 10);
        CoverageCounter cov(10, 10);
        const PipelineVertex tl = at(2.5f, 2.5f), tr = at(6.5f, 2.5f), bl = at(2.5f, 5.5f), br = at(6.5f, 5.5f);
        if (order == 0) {
            rz.tri(tl, bl, br, cov);
            rz.tri(tl, br, tr, cov);
        } else {  // opposite winding
            rz.tri(tl, br, bl, cov);
            rz.tri(tl, tr, br, cov);
        }
        for (int row = 0; row < 10; ++row)
            for (int x = 0; x < 10; ++x) {
                const bool expected = x >= 2 && x <= 5 && row >= 3 && row <= 5;
                CAPTURE(x);
                CAPTURE(row);
                CHECK(cov.at(x, row) == (expected ? 1 : 0));
            }
    }
}

TEST_CASE("fill rule: an edge through pixel centres is owned by exactly one of its two triangles") {
    // Diagonal from (1.5, 1.5) to (8.5, 8.5) passes through pixel centres (k.5, k.5).
    Rasterizer rz(10, 10);
    CoverageCounter upper(10, 10), lower(10, 10);
    rz.tri(at(1.5f, 1.5f), at(8.5f, 8.5f), at(8.5f, 1.5f), upper);
    rz.tri(at(1.5f, 1.5f), at(1.5f, 8.5f), at(8.5f, 8.5f), lower);
    for (int k = 2; k < 8; ++k) CHECK(upper.at(k, k) + lower.at(k, k) == 1);
}

TEST_CASE("snapping: positions round to 1/256 pixel, half-way cases to even") {
    CHECK(raster::snap_coordinate(0.5f) == 0);
    CHECK(raster::snap_coordinate(0.5f + 1.0f / 256) == 1);
    CHECK(raster::snap_coordinate(0.5f + 0.5f / 256) == 0);   // exactly half a step: to even (0)
    CHECK(raster::snap_coordinate(0.5f + 1.5f / 256) == 2);   // to even (2)
    CHECK(raster::snap_coordinate(0.5f + 2.5f / 256) == 2);   // to even (2)
    CHECK(raster::snap_coordinate(0.5f - 0.5f / 256) == 0);   // -0.5 -> 0
    CHECK(raster::snap_coordinate(10.5f) == 2560);
    // A vertex 0.4/256 right of a pixel centre snaps onto it, so the left-edge rule includes it.
    Rasterizer rz(8, 8);
    CoverageCounter cov(8, 8);
    rz.tri(at(2.5f + 0.4f / 256, 1.0f), at(2.5f + 0.4f / 256, 6.0f), at(6.0f, 6.0f), cov);
    CHECK(cov.at(2, 5) == 1);
    CoverageCounter cov2(8, 8);
    rz.tri(at(2.5f + 0.6f / 256, 1.0f), at(2.5f + 0.6f / 256, 6.0f), at(6.0f, 6.0f), cov2);
    CHECK(cov2.at(2, 5) == 0);
}

TEST_CASE("coverage: zero-area triangles are dropped, culling follows the winding") {
    Rasterizer rz(8, 8);
    CoverageCounter cov(8, 8);
    rz.tri(at(1, 1), at(5, 5), at(3, 3), cov);  // collinear
    int total = 0;
    for (int v : cov.count) total += v;
    CHECK(total == 0);
    // Counter-clockwise in GL window coordinates (y up) is clockwise in top-down rows.
    const PipelineVertex a = at(1, 6), b = at(6, 6), c = at(1, 1);  // GL: (1,2),(6,2),(1,7): CCW
    rz.opt.cull = raster::CullMode::Back;
    CoverageCounter front(8, 8), back(8, 8);
    rz.tri(a, b, c, front);
    rz.tri(a, c, b, back);
    int nf = 0, nb = 0;
    for (int v : front.count) nf += v;
    for (int v : back.count) nb += v;
    CHECK(nf > 0);
    CHECK(nb == 0);
}
