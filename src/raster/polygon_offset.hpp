// Polygon offset (GL 1.5 section 3.5.5), as llvmpipe applies it (rules section 4):
//   offset = units * 2 * mrd + factor * max(|dz/dx|, |dz/dy|), mrd = 1 / (2^depth_bits - 1),
// Filled triangles: the slopes come from the rasterizer's setup (vertices in the order the
// rasterizer uses them) and the offset is added to every fragment's interpolated z before the clamp
// to [0, 1] (FragmentOpsConfig::z_offset). Triangles drawn as lines or points (polygon mode LINE /
// POINT): Mesa's draw-module offset stage computes the slopes on the vertices as assembled and
// moves the vertices' window z (clamped to [0, 1]) before the lines or points are rasterized.
// Both were checked against llvmpipe on random triangles (docs/fragment-operations.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "primitive/primitive_ops.hpp"
#include "raster/triangle.hpp"

namespace fixpipe::raster {

inline float offset_units_term(const PolygonOffsetConfig& off) {
    return static_cast<float>(static_cast<double>(off.units) * static_cast<double>(off.mrd) * 2.0);
}

inline float clamp_depth01(float z) { return z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f; }  // NaN -> 0

// The offset of a filled triangle (a, b, c), slopes as llvmpipe's triangle setup computes them.
inline float fill_offset(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                         const PolygonOffsetConfig& off) {
    const SnappedTriangle t = snap_triangle(a, b, c);
    const PipelineVertex* v0 = &a;
    const PipelineVertex* v1 = &b;
    if (t.area < 0) std::swap(v0, v1);  // the rasterizer's reordering
    const PipelineVertex* v2 = &c;
    const float ex = v0->window[0] - v1->window[0], ey = v0->window[1] - v1->window[1], ez = v0->window[2] - v1->window[2];
    const float fx = v2->window[0] - v0->window[0], fy = v2->window[1] - v0->window[1], fz = v2->window[2] - v0->window[2];
    const float ooa = 1.0f / (ex * fy - ey * fx);
    const float dzdx = std::fabs((ez * fy - ey * fz) * ooa);
    const float dzdy = std::fabs((ex * fz - ez * fx) * ooa);
    const float max_slope = dzdx > dzdy ? dzdx : dzdy;
    return offset_units_term(off) + max_slope * off.factor;
}

// The offset of a triangle drawn in polygon mode LINE or POINT, as Mesa's draw offset stage
// computes it (e = v0 - v2, f = v1 - v2).
inline float unfilled_offset(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                             const PolygonOffsetConfig& off) {
    const float ex = a.window[0] - c.window[0], ey = a.window[1] - c.window[1], ez = a.window[2] - c.window[2];
    const float fx = b.window[0] - c.window[0], fy = b.window[1] - c.window[1], fz = b.window[2] - c.window[2];
    const float det = ex * fy - ey * fx;
    const float inv_det = 1.0f / det;
    const float pa = ey * fz - ez * fy, pb = ez * fx - ex * fz;
    const float dzdx = std::fabs(pa * inv_det), dzdy = std::fabs(pb * inv_det);
    const float max_slope = dzdx > dzdy ? dzdx : dzdy;
    return offset_units_term(off) + max_slope * off.factor;
}

inline void offset_vertex(PipelineVertex& v, float offset) { v.window[2] = clamp_depth01(v.window[2] + offset); }

}  // namespace fixpipe::raster
