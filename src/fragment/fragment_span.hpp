// What rasterization hands to the per-fragment stage: a run of pixels in one row with their
// window z and interpolated varyings, stored per attribute (structure of arrays) so the
// per-fragment loops vectorize.
#pragma once

#include <cstdint>

#include "raster/raster_common.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

struct FragmentSpan {
    static constexpr int kMaxLength = 64;
    int x = 0, row = 0, length = 0;  // pixels x .. x+length-1 of top-down row `row`
    std::uint64_t mask = 0;          // bit i set: pixel x+i has a fragment
    bool front_facing = true;
    float z[kMaxLength];             // window z, before clamping to [0, 1]
    float varying[kMaxVaryings][kMaxLength];
    // The primitive's planes (premultiplied by 1/w, indexed by slot), so later stages can evaluate
    // a varying at other pixels, e.g. texture LOD over a 2x2 quad; null for constant varyings.
    const raster::AttributePlane* planes = nullptr;
    raster::AttributePlane w_plane;

    void begin(int x0, int row0, int n) {
        x = x0;
        row = row0;
        length = n;
        mask = n >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1);
    }
};

// Slots in `constant_slots` take their constant value even when planes are given.
// Fill z and the live varyings of a span from planes (perspective-correct: each varying plane is
// premultiplied by 1/w and multiplied back by the reciprocal of the interpolated 1/w), or from
// constant values when `planes` is null.
inline void interpolate_span(FragmentSpan& span, const raster::AttributePlane& z_plane,
                             const raster::AttributePlane& w_plane, const VaryingSet& vs,
                             const raster::AttributePlane* planes, const float* constant,
                             std::uint32_t constant_slots = 0) {
    const int n = span.length;
    const float fy = static_cast<float>(span.row);
    // w = 1 / (interpolated 1/w), one true division per pixel; each varying is then multiplied
    // by it, as llvmpipe's interpolator does.
    // (Only when some varying is interpolated: constant colours, as in most blended quads, need
    // no division at all.)
    bool perspective = false;
    for (int j = 0; j < vs.count; ++j) perspective = perspective || (planes && !(constant_slots >> vs.slot[j] & 1u));
    float w[FragmentSpan::kMaxLength];
    for (int i = 0; i < n; ++i) span.z[i] = z_plane.at(static_cast<float>(span.x + i), fy);
    if (perspective)
        for (int i = 0; i < n; ++i) w[i] = 1.0f / w_plane.at(static_cast<float>(span.x + i), fy);
    for (int j = 0; j < vs.count; ++j) {
        const int k = vs.slot[j];
        float* out = span.varying[k];
        if (!planes || (constant_slots >> k & 1u)) {
            for (int i = 0; i < n; ++i) out[i] = constant[k];
        } else {
            const raster::AttributePlane p = planes[k];
            for (int i = 0; i < n; ++i) out[i] = p.at(static_cast<float>(span.x + i), fy) * w[i];
        }
    }
}

}  // namespace fixpipe
