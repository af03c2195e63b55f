// Per-batch configuration of the primitive-level features of issue 6: polygon offset, user clip
// planes, line stipple, polygon stipple. Built from the GL state by api/fragment_dispatch.cpp.
#pragma once

#include <array>
#include <cstdint>

#include "state/limits.hpp"

namespace fixpipe {

struct PolygonOffsetConfig {
    bool fill = false, line = false, point = false;  // GL_POLYGON_OFFSET_FILL / LINE / POINT
    float factor = 0.0f, units = 0.0f;
    float mrd = 0.0f;  // minimum resolvable depth difference: 1 / (2^bits - 1)
    bool any() const { return fill || line || point; }
};

struct UserClipConfig {
    int count = 0;                                      // enabled planes, in plane order
    float plane[limits::kMaxClipPlanes][4] = {};        // eye-space plane equations
};

struct LineStippleConfig {
    bool enabled = false;
    int factor = 1;
    std::uint16_t pattern = 0xFFFF;
};

struct PrimitiveOpsConfig {
    PolygonOffsetConfig offset;
    UserClipConfig clip;
    LineStippleConfig line_stipple;
    bool polygon_stipple = false;
    const std::array<std::uint32_t, 32>* stipple_pattern = nullptr;
};

}  // namespace fixpipe
