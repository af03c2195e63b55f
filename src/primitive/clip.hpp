// Clipping in homogeneous clip space against the six frustum planes (GL 1.5 section 2.12),
// Sutherland-Hodgman one plane at a time, as Mesa's draw module does it (rules section 7).
#pragma once

#include <cstdint>

#include "primitive/viewport.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

// A convex polygon has at most 3 + 6 vertices after six planes.
inline constexpr int kMaxClippedVertices = 3 + 6;

struct ClippedPolygon {
    PipelineVertex v[kMaxClippedVertices + 1];
    int count = 0;
};

// Clip the triangle (a, b, c); `mask` is the OR of the three clip masks. The result keeps `c`
// (the provoking vertex under GL's last-vertex rule) as vertex 0 so that a fan from vertex 0
// reproduces the triangle order Mesa emits. New vertices are projected with `vp`.
// Every varying, back colour and eye coordinate is interpolated with the position.
void clip_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, std::uint8_t mask,
                   const ViewportTransform& vp, ClippedPolygon& out);

// Clip a line segment; returns false when nothing remains.
bool clip_line(const PipelineVertex& a, const PipelineVertex& b, const ViewportTransform& vp, PipelineVertex& out_a,
               PipelineVertex& out_b);

}  // namespace fixpipe
