// Per-batch configuration of the primitive-level features of issue 6: polygon offset, user clip
// planes, line stipple, polygon stipple. Built from the GL state by api/fragment_dispatch.cpp.
#pragma once

#include <array>
#include <cmath>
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

// Derived point size (GL 1.5 section 3.3): size / sqrt(a + b*|z_eye| + c*z_eye^2), clamped to
// [min, max], evaluated in the order of Mesa's fixed-function vertex program.
struct PointSizeConfig {
    bool attenuated = false;
    float size = 1.0f;  // glPointSize, unclamped
    float min = 0.0f, max = 255.0f;
    float a = 1.0f, b = 0.0f, c = 0.0f;
    float derived(float z_eye) const {
        float s = size;
        if (attenuated) {
            const float d = z_eye < 0.0f ? -z_eye : z_eye;
            const float q = (a + d * b) + (d * d) * c;
            s = (1.0f / std::sqrt(q)) * size;
        }
        s = s > min ? s : min;
        s = s < max ? s : max;
        return s > 255.0f ? 255.0f : s;
    }
};

struct PrimitiveOpsConfig {
    PointSizeConfig point_size;
    PolygonOffsetConfig offset;
    UserClipConfig clip;
    LineStippleConfig line_stipple;
    bool point_smooth = false;  // GL_POINT_SMOOTH
    bool line_smooth = false;   // GL_LINE_SMOOTH
    bool polygon_stipple = false;
    const std::array<std::uint32_t, 32>* stipple_pattern = nullptr;
};

}  // namespace fixpipe
