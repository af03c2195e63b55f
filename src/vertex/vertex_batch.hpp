// A batch of vertices as the application submitted them (object coordinates and the current
// attributes at each glVertex). Immediate mode fills one; a full batch or glEnd sends it down the
// pipeline.
#pragma once

#include <array>
#include <vector>

#include "state/limits.hpp"

namespace fixpipe {

struct SubmittedVertex {
    std::array<float, 4> position;
    std::array<float, 4> color;
    std::array<float, 3> normal;
    std::array<std::array<float, 4>, limits::kTextureUnits> texcoord;
    bool edge_flag;
};

using VertexBatch = std::vector<SubmittedVertex>;

}  // namespace fixpipe
