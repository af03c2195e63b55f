// Shared vocabulary of the rasterizers: the clip rectangle and attribute planes.
#pragma once

#include <cstdint>

namespace fixpipe::raster {

// Half-open pixel rectangle [x0, x1) x [y0, y1) in top-down rows: scissor ∩ framebuffer.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool operator==(const PixelRect&) const = default;
};

// Clipping keeps real window positions within a few viewport sizes of the window, but a vertex
// with a denormal w (1/w overflows) or one interpolated from coordinates near FLT_MAX comes back
// infinite or NaN. Primitives with a position outside +-2^22 pixels are not drawn: inside that
// range the 24.8 fixed-point set-up (products of two 31-bit differences) cannot overflow 64 bits.
inline constexpr float kMaxWindowCoordinate = 4194304.0f;  // 2^22
inline bool drawable_position(float x, float y) {
    return x > -kMaxWindowCoordinate && x < kMaxWindowCoordinate && y > -kMaxWindowCoordinate && y < kMaxWindowCoordinate;
}

// An attribute as a plane over the pixel grid, evaluated at pixel centres exactly as llvmpipe
// does: a(px, py) = dady*py + (dadx*px + a0) (rules section 2; no fused multiply-add).
struct AttributePlane {
    float dadx = 0, dady = 0, a0 = 0;
    float at(float px, float py) const { return dady * py + (dadx * px + a0); }
};

// Floor division for signed 64-bit integers (C++ division truncates toward zero).
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
    return q;
}

}  // namespace fixpipe::raster
