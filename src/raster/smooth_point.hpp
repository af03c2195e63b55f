// GL_POINT_SMOOTH as llvmpipe draws it (found by experiment, docs/fragment-operations.md): a disc
// with hard edges and no alpha coverage: pixel (px, py) is covered when its centre lies strictly
// inside the circle of radius max(size, 2) / 2 around the point's window position.
#pragma once

#include <cmath>
#include <cstdint>

#include "raster/raster_common.hpp"

namespace fixpipe::raster {

inline float smooth_point_radius(float size) { return (size > 2.0f ? size : 2.0f) * 0.5f; }

// Half-open bounding box of the disc's pixels.
inline PixelRect smooth_point_rect(float x, float y, float size) {
    const float r = smooth_point_radius(size);
    PixelRect b;
    b.x0 = static_cast<int>(std::floor(x - r));
    b.y0 = static_cast<int>(std::floor(y - r));
    b.x1 = static_cast<int>(std::ceil(x + r)) + 1;
    b.y1 = static_cast<int>(std::ceil(y + r)) + 1;
    return b;
}

// Mask bits of pixels x0 .. x0+n-1 of row py inside the disc.
inline std::uint64_t smooth_point_mask(float x, float y, float size, int x0, int py, int n) {
    const float r = smooth_point_radius(size);
    const float dy = static_cast<float>(py) + 0.5f - y;
    std::uint64_t m = 0;
    for (int i = 0; i < n; ++i) {
        const float dx = static_cast<float>(x0 + i) + 0.5f - x;
        if (dx * dx + dy * dy < r * r) m |= std::uint64_t{1} << i;
    }
    return m;
}

}  // namespace fixpipe::raster
