// What rasterization hands to the per-fragment stage: a run of pixels in one row with their
// window z and interpolated varyings, stored per attribute (structure of arrays) so the
// per-fragment loops vectorize.
#pragma once

#include <cstdint>

#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

struct FragmentSpan {
    static constexpr int kMaxLength = 64;
    int x = 0, row = 0, length = 0;  // pixels x .. x+length-1 of top-down row `row`
    std::uint64_t mask = 0;          // bit i set: pixel x+i has a fragment
    bool front_facing = true;
    float z[kMaxLength];             // window z, before clamping to [0, 1]
    float varying[kMaxVaryings][kMaxLength];
};

}  // namespace fixpipe
