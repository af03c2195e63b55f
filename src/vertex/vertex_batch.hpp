// A batch of vertices as the application submitted them (object coordinates and the current
// attributes at each glVertex). Immediate mode fills one; a full batch or glEnd sends it down the
// pipeline.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "state/limits.hpp"

namespace fixpipe {

struct SubmittedVertex {
    std::array<float, 4> position;
    std::array<float, 4> color;
    std::array<float, 3> normal;
    std::array<std::array<float, 4>, limits::kTextureUnits> texcoord;
    bool edge_flag;
    float fog_coord = 0.0f;  // glFogCoord's current value at this vertex
    std::array<float, 4> secondary_color{0, 0, 0, 1};
    // Index into LightingState::vertex_materials when glMaterial was called inside glBegin/glEnd.
    std::uint32_t material = 0;
    // The array element glDrawElements took this vertex from (kNoElement otherwise): the vertex
    // stage computes a repeated element once per batch (api/draw_dispatch.cpp).
    static constexpr std::uint32_t kNoElement = 0xFFFFFFFFu;
    std::uint32_t element = kNoElement;

    bool operator==(const SubmittedVertex&) const = default;
};

using VertexBatch = std::vector<SubmittedVertex>;

}  // namespace fixpipe
