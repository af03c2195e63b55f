// Clipping in homogeneous clip space against the six frustum planes (GL 1.5 section 2.12),
// Sutherland-Hodgman one plane at a time, as Mesa's draw module does it (rules section 7).
#pragma once

#include <cstdint>

#include "primitive/primitive_ops.hpp"
#include "primitive/viewport.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

// A convex polygon has at most 3 + 6 vertices after six planes, 3 + 6 + 8 with all user clip planes.
inline constexpr int kMaxClippedVertices = 3 + 6 + limits::kMaxClipPlanes;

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

// User clip planes (GL 1.5 section 2.12), clipped after the six frustum planes as Mesa's clipper
// does. Masks are 32-bit here: bits 0-5 the frustum planes (ClipBits), bit 8 + i the i-th enabled
// user plane of `user` (a vertex is outside when dot(eye, plane) < 0).
inline constexpr int kUserClipShift = 8;
std::uint32_t user_clip_mask(const PipelineVertex& v, const UserClipConfig& user);
void clip_triangle_user(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, std::uint32_t mask,
                        const UserClipConfig& user, const ViewportTransform& vp, ClippedPolygon& out);
bool clip_line_user(const PipelineVertex& a, const PipelineVertex& b, std::uint32_t mask, const UserClipConfig& user,
                    const ViewportTransform& vp, PipelineVertex& out_a, PipelineVertex& out_b);

}  // namespace fixpipe
