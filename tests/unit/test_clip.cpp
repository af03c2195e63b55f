// Clipping in homogeneous clip space: new vertices lie on the plane, attributes are interpolated
// with the same t, and nothing outside the view volume survives.
#include <doctest/doctest.h>

#include <cmath>

#include "primitive/clip.hpp"
#include "vertex/transform.hpp"

using namespace fixpipe;

namespace {

PipelineVertex vertex(float x, float y, float z, float w, float red) {
    PipelineVertex v{};
    v.clip[0] = x; v.clip[1] = y; v.clip[2] = z; v.clip[3] = w;
    v.varying[kVaryingColor] = red;
    v.clip_mask = compute_clip_mask(v.clip);
    v.edge_flag = true;
    return v;
}

const ViewportTransform kViewport = ViewportTransform::make(0, 0, 100, 100, 100, 0.0, 1.0);

bool inside(const PipelineVertex& v) {
    const float w = v.clip[3], eps = 1e-6f + 1e-5f * std::fabs(w);  // float rounding of the t-lerp
    for (int i = 0; i < 3; ++i)
        if (v.clip[i] > w + eps || v.clip[i] < -w - eps) return false;
    return true;
}

}  // namespace

TEST_CASE("clip: a triangle crossing the right plane gains a vertex on x = w with interpolated colour") {
    const PipelineVertex a = vertex(0, 0, 0, 1, 0.0f), b = vertex(3, 0, 0, 1, 1.0f), c = vertex(0, 0.5f, 0, 1, 0.0f);
    REQUIRE(b.clip_mask == kClipRight);
    ClippedPolygon p;
    clip_triangle(a, b, c, a.clip_mask | b.clip_mask | c.clip_mask, kViewport, p);
    REQUIRE(p.count == 4);
    int on_plane = 0;
    for (int i = 0; i < p.count; ++i) {
        CHECK(inside(p.v[i]));
        if (p.v[i].clip[0] == doctest::Approx(1.0f)) {
            ++on_plane;
            // Colour is linear along the edge it came from: x/3 along a->b, 0 along b->c's x=1 point
            // has t = 2/3 from b: red = 1 - 2/3 = 1/3.
            CHECK(p.v[i].varying[kVaryingColor] == doctest::Approx(1.0f / 3.0f).epsilon(1e-6));
        }
    }
    CHECK(on_plane == 2);
    // Vertex 0 of the result is the triangle's provoking (last) vertex, so the fan keeps it first.
    CHECK(p.v[0].clip[1] == 0.5f);
}

TEST_CASE("clip: each frustum plane alone") {
    struct Case { float x, y, z; std::uint8_t bit; int axis; float sign; };
    for (Case cs : {Case{3, 0, 0, kClipRight, 0, 1}, Case{-3, 0, 0, kClipLeft, 0, -1}, Case{0, 3, 0, kClipTop, 1, 1},
                    Case{0, -3, 0, kClipBottom, 1, -1}, Case{0, 0, -3, kClipNear, 2, -1}, Case{0, 0, 3, kClipFar, 2, 1}}) {
        CAPTURE(cs.bit);
        const PipelineVertex out = vertex(cs.x, cs.y, cs.z, 1, 1.0f);
        CHECK(out.clip_mask == cs.bit);
        // Two vertices inside, near the centre, offset so the triangle is not degenerate.
        PipelineVertex a = vertex(0.1f, 0.2f, 0.1f, 1, 0.0f), b = vertex(-0.2f, 0.1f, -0.1f, 1, 0.0f);
        ClippedPolygon p;
        clip_triangle(a, b, out, out.clip_mask, kViewport, p);
        REQUIRE(p.count == 4);
        float extreme = 0;
        for (int i = 0; i < p.count; ++i) {
            CHECK(inside(p.v[i]));
            extreme = std::max(extreme, cs.sign * p.v[i].clip[cs.axis]);
        }
        CHECK(extreme == doctest::Approx(1.0f));
    }
}

TEST_CASE("clip: a triangle enclosing the whole volume is cut by all six planes") {
    // In the plane z = 2x: near/far cut at x = -/+0.5, top/bottom at y = +/-1; left/right are
    // crossed by the edges too, so all six planes are visited.
    const PipelineVertex a = vertex(-10, -10, -20, 1, 0.0f), b = vertex(10, -10, 20, 1, 0.5f), c = vertex(0, 20, 0, 1, 1.0f);
    const std::uint8_t mask = a.clip_mask | b.clip_mask | c.clip_mask;
    CHECK((mask & 0x3F) == 0x3F);
    ClippedPolygon p;
    clip_triangle(a, b, c, mask, kViewport, p);
    REQUIRE(p.count >= 3);
    REQUIRE(p.count <= kMaxClippedVertices);
    for (int i = 0; i < p.count; ++i) {
        CHECK(inside(p.v[i]));
        // Window coordinates were recomputed for the new vertices and are inside the viewport.
        CHECK(p.v[i].window[0] >= -1e-3f);
        CHECK(p.v[i].window[0] <= 100.001f);
        CHECK(std::isfinite(p.v[i].varying[kVaryingColor]));
    }
}

TEST_CASE("clip: w close to zero and negative w produce finite vertices inside the volume") {
    const PipelineVertex a = vertex(0, 0, 0, 1, 0.0f), b = vertex(1e-7f, 0, 0, 1e-8f, 1.0f), c = vertex(0, 1, 0, -1, 0.5f);
    ClippedPolygon p;
    clip_triangle(a, b, c, a.clip_mask | b.clip_mask | c.clip_mask, kViewport, p);
    for (int i = 0; i < p.count; ++i) {
        CHECK(p.v[i].clip[3] > 0.0f);
        CHECK(inside(p.v[i]));
        for (int k = 0; k < 4; ++k) CHECK(std::isfinite(p.v[i].window[k]));
    }
}

TEST_CASE("clip: non-finite coordinates mark the vertex invalid") {
    CHECK(vertex(NAN, 0, 0, 1, 0).clip_mask == kClipInvalid);
    CHECK(vertex(INFINITY, 0, 0, 1, 0).clip_mask == kClipInvalid);
    CHECK(vertex(0, 0, 0, 0, 0).clip_mask == kClipInvalid);
}

TEST_CASE("clip: lines are cut at both ends with matching t") {
    const PipelineVertex a = vertex(-3, 0, 0, 1, 0.0f), b = vertex(3, 0, 0, 1, 1.0f);
    PipelineVertex ca, cb;
    REQUIRE(clip_line(a, b, kViewport, ca, cb));
    CHECK(ca.clip[0] == doctest::Approx(-1.0f));
    CHECK(cb.clip[0] == doctest::Approx(1.0f));
    CHECK(ca.varying[kVaryingColor] == doctest::Approx(1.0f / 3.0f));
    CHECK(cb.varying[kVaryingColor] == doctest::Approx(2.0f / 3.0f));
    CHECK_FALSE(clip_line(vertex(2, 0, 0, 1, 0), vertex(2, 5, 0, 1, 0), kViewport, ca, cb));
}
