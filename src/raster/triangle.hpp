// Triangle rasterization, exactly as llvmpipe does it (rules sections 1 and 2):
//   1. snap window x, y to 8 subpixel bits, round half to even, pixel centres at integers;
//   2. signed area in 64-bit integers: zero drops the triangle, negative swaps v0 and v1;
//   3. three edge functions with the fill-rule bias; a pixel is covered when all are > 0;
//   4. attribute planes set up in float on the unsnapped positions, evaluated per pixel, with
//      perspective-correct varyings divided by the interpolated 1/w.
// Covered pixels of each row are found by solving the edge inequalities for x (exact integer
// arithmetic), and handed to the fragment sink as spans of at most FragmentSpan::kMaxLength.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fragment/fragment_span.hpp"
#include "pipeline/float_round.hpp"
#include "raster/raster_common.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe::raster {

enum class CullMode : std::uint8_t { None, Front, Back, FrontAndBack };

struct TriangleOptions {
    const VaryingSet* varyings = nullptr;  // the slots to interpolate
    const PipelineVertex* flat = nullptr;  // flat shading: the provoking vertex, whose values are constant
    CullMode cull = CullMode::None;
    bool front_face_ccw = true;
    bool two_sided = false;  // back-facing triangles take their colours from back_color
    std::uint32_t constant_slots = 0;  // slots that are constant over the batch: not interpolated
};

// The value of varying slot k that a primitive of the given facing uses at vertex v.
inline float varying_value(const PipelineVertex& v, int k, bool use_back) {
    return (use_back && k < 8) ? v.back_color[k] : v.varying[k];
}

struct SnappedTriangle {
    std::int64_t X[3], Y[3];
    std::int64_t area;  // > 0 counter-clockwise in GL window coordinates (y up)
};

// Fixed-point position of one window coordinate: round_half_even((v - 0.5) * 256), for the
// drawable positions (raster_common.hpp), whose products stay far below 2^62.
inline std::int64_t snap_coordinate(float v) { return round_to_int64((v - 0.5f) * 256.0f); }

inline SnappedTriangle snap_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c) {
    SnappedTriangle t;
    const PipelineVertex* v[3] = {&a, &b, &c};
    for (int i = 0; i < 3; ++i) {
        t.X[i] = snap_coordinate(v[i]->window[0]);
        t.Y[i] = snap_coordinate(v[i]->window[1]);
    }
    const std::int64_t dx01 = t.X[0] - t.X[1], dy01 = t.Y[0] - t.Y[1];
    const std::int64_t dx20 = t.X[2] - t.X[0], dy20 = t.Y[2] - t.Y[0];
    t.area = dx01 * dy20 - dx20 * dy01;
    return t;
}

struct EdgeFunction {
    std::int64_t c, dcdx, dcdy;  // covered iff c + 256*(dcdy*py - dcdx*px) > 0
};

inline EdgeFunction make_edge(std::int64_t Xi, std::int64_t Yi, std::int64_t Xj, std::int64_t Yj) {
    EdgeFunction e;
    e.dcdx = Yi - Yj;
    e.dcdy = Xi - Xj;
    e.c = e.dcdx * Xi - e.dcdy * Yi;
    if (e.dcdx < 0 || (e.dcdx == 0 && e.dcdy < 0)) e.c += 1;  // fill rule: left/bottom edges inclusive
    return e;
}

// Narrow [lo, hi] to the pixels of row py where the edge function is positive.
inline void clip_run_to_edge(const EdgeFunction& e, std::int64_t py, std::int64_t& lo, std::int64_t& hi) {
    const std::int64_t A = e.c + 256 * e.dcdy * py;  // E(px) = A - B*px
    const std::int64_t B = 256 * e.dcdx;
    if (B == 0) {
        if (A <= 0) { lo = 1; hi = 0; }
    } else if (B > 0) {
        hi = std::min(hi, floor_div(A - 1, B));
    } else {
        lo = std::max(lo, floor_div(-A, -B) + 1);
    }
}

// Plane through three vertex values, as llvmpipe's setup computes it.
struct PlaneSetup {
    float dx01, dy01, dx20, dy20;  // unsnapped window deltas of the (reordered) vertices
    float x0, y0;
    float dy20_ooa, dy01_ooa, dx01_ooa, dx20_ooa;

    PlaneSetup(const PipelineVertex& v0, const PipelineVertex& v1, const PipelineVertex& v2) {
        x0 = v0.window[0];
        y0 = v0.window[1];
        dx01 = v0.window[0] - v1.window[0];
        dy01 = v0.window[1] - v1.window[1];
        dx20 = v2.window[0] - v0.window[0];
        dy20 = v2.window[1] - v0.window[1];
        const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
        dy20_ooa = dy20 * ooa;
        dy01_ooa = dy01 * ooa;
        dx01_ooa = dx01 * ooa;
        dx20_ooa = dx20 * ooa;
    }
    AttributePlane plane(float a0v, float a1v, float a2v) const {
        const float da01 = a0v - a1v, da20 = a2v - a0v;
        AttributePlane p;
        p.dadx = da01 * dy20_ooa - da20 * dy01_ooa;
        p.dady = da20 * dx01_ooa - da01 * dx20_ooa;
        p.a0 = a0v - (p.dadx * (x0 - 0.5f) + p.dady * (y0 - 0.5f));
        return p;
    }
};

// Culling decision and facing from the fixed-point area; returns false when the triangle is
// culled or degenerate.
inline bool triangle_facing(std::int64_t area, const TriangleOptions& opt, bool& front) {
    if (area == 0) return false;
    const bool ccw = area > 0;
    front = (ccw == opt.front_face_ccw);
    switch (opt.cull) {
        case CullMode::None: return true;
        case CullMode::Front: return !front;
        case CullMode::Back: return front;
        case CullMode::FrontAndBack: return false;
    }
    return true;
}

// What triangle set-up decides before any pixel: the snapped, oriented vertices, the three edge
// functions, facing, and the pixel bounds within the clip rectangle. The tracer reads the same.
enum class TriangleFate : std::uint8_t { Rasterized, ZeroArea, Culled, NoPixels };
struct TriangleSetup {
    SnappedTriangle t;
    const PipelineVertex* v[3];
    EdgeFunction e[3];
    bool front = true;
    std::int64_t bx0 = 0, bx1 = -1, by0 = 0, by1 = -1;  // inclusive pixel bounds, top-down rows
};

inline TriangleFate setup_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                                   const PixelRect& clip, const TriangleOptions& opt, TriangleSetup& ts) {
    SnappedTriangle& t = ts.t;
    if (!drawable_position(a.window[0], a.window[1]) || !drawable_position(b.window[0], b.window[1]) ||
        !drawable_position(c.window[0], c.window[1]))
        return TriangleFate::ZeroArea;  // not finite, or too far out to snap (raster_common.hpp)
    t = snap_triangle(a, b, c);
    if (t.area == 0) return TriangleFate::ZeroArea;
    if (!triangle_facing(t.area, opt, ts.front)) return TriangleFate::Culled;
    ts.v[0] = &a;
    ts.v[1] = &b;
    ts.v[2] = &c;
    if (t.area < 0) {  // llvmpipe keeps the last vertex and swaps the first two
        std::swap(ts.v[0], ts.v[1]);
        std::swap(t.X[0], t.X[1]);
        std::swap(t.Y[0], t.Y[1]);
    }
    ts.e[0] = make_edge(t.X[0], t.Y[0], t.X[1], t.Y[1]);
    ts.e[1] = make_edge(t.X[1], t.Y[1], t.X[2], t.Y[2]);
    ts.e[2] = make_edge(t.X[2], t.Y[2], t.X[0], t.Y[0]);

    const std::int64_t min_x = std::min({t.X[0], t.X[1], t.X[2]}), max_x = std::max({t.X[0], t.X[1], t.X[2]});
    const std::int64_t min_y = std::min({t.Y[0], t.Y[1], t.Y[2]}), max_y = std::max({t.Y[0], t.Y[1], t.Y[2]});
    ts.bx0 = std::max<std::int64_t>(clip.x0, -floor_div(-min_x, 256));
    ts.bx1 = std::min<std::int64_t>(clip.x1 - 1, floor_div(max_x, 256));
    ts.by0 = std::max<std::int64_t>(clip.y0, -floor_div(-min_y, 256));
    ts.by1 = std::min<std::int64_t>(clip.y1 - 1, floor_div(max_y, 256));
    if (ts.bx0 > ts.bx1 || ts.by0 > ts.by1) return TriangleFate::NoPixels;
    return TriangleFate::Rasterized;
}

template <class Sink>
void rasterize_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                        const PixelRect& clip, const TriangleOptions& opt, Sink&& sink) {
    TriangleSetup ts;
    if (setup_triangle(a, b, c, clip, opt, ts) != TriangleFate::Rasterized) return;
    const PipelineVertex* const* v = ts.v;
    const bool front = ts.front;
    const EdgeFunction &e0 = ts.e[0], &e1 = ts.e[1], &e2 = ts.e[2];
    const std::int64_t bx0 = ts.bx0, bx1 = ts.bx1, by0 = ts.by0, by1 = ts.by1;

    // Attribute planes: z and 1/w linear in screen space; varyings premultiplied by 1/w.
    const PlaneSetup setup(*v[0], *v[1], *v[2]);
    const AttributePlane z_plane = setup.plane(v[0]->window[2], v[1]->window[2], v[2]->window[2]);
    const AttributePlane w_plane = setup.plane(v[0]->window[3], v[1]->window[3], v[2]->window[3]);
    const VaryingSet& vs = *opt.varyings;
    const bool back = opt.two_sided && !front;
    // Flat shading makes the colours (slots 0-7) the provoking vertex's; other varyings, texture
    // coordinates among them, are still interpolated (GL 1.5 section 2.14.7).
    const std::uint32_t constant = opt.constant_slots | (opt.flat ? kFlatShadedSlots : 0u);
    AttributePlane planes[kMaxVaryings];
    float flat_value[kMaxVaryings];
    for (int j = 0; j < vs.count; ++j) {
        const int k = vs.slot[j];
        // Constant and flat slots keep one value exactly (the third vertex is the provoking one).
        flat_value[k] = varying_value(opt.flat ? *opt.flat : *v[2], k, back);
        planes[k] = (constant >> k & 1u)
                        ? AttributePlane{0.0f, 0.0f, flat_value[k] * w_plane.a0}
                        : setup.plane(varying_value(*v[0], k, back) * v[0]->window[3],
                                      varying_value(*v[1], k, back) * v[1]->window[3],
                                      varying_value(*v[2], k, back) * v[2]->window[3]);
    }

    FragmentSpan span;
    span.front_facing = front;
    span.planes = planes;
    span.w_plane = w_plane;
    for (std::int64_t py = by0; py <= by1; ++py) {
        std::int64_t lo = bx0, hi = bx1;
        clip_run_to_edge(e0, py, lo, hi);
        clip_run_to_edge(e1, py, lo, hi);
        clip_run_to_edge(e2, py, lo, hi);
        for (std::int64_t x = lo; x <= hi; x += FragmentSpan::kMaxLength) {
            const int n = static_cast<int>(std::min<std::int64_t>(FragmentSpan::kMaxLength, hi - x + 1));
            span.begin(static_cast<int>(x), static_cast<int>(py), n);
            interpolate_span(span, z_plane, w_plane, vs, planes, flat_value, constant);
            sink(span);
        }
    }
}

}  // namespace fixpipe::raster
