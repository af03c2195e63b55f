// Aliased (non-smooth) point rasterization rule of Mesa 22.3 llvmpipe, found by experiment against
// the installed libOSMesa. Same coordinate convention as line_rules.hpp (y down, pixel centres at
// +0.5).
#pragma once

#include "raster/line_rules.hpp"

namespace fixpipe::raster {

// Side length in pixels of an aliased point of the given (clamped) size: the size is taken to
// 1/256 pixel (rounded half away from zero) and then rounded to an integer with halves going DOWN
// (1.5 -> 1, 2.5 -> 2, 1.6 -> 2), at least 1.
inline int aliased_point_width(float size)
{
    const float s = size * 256.0f;
    const int fixed = s >= 0.0f ? static_cast<int>(s + 0.5f) : 0;
    const int w = (fixed + 127) >> 8;
    return w < 1 ? 1 : w;
}

// The covered rectangle (half-open, unclipped) of an aliased point of the given size (GL point size
// after clamping to [1, 255]) centred at window (x, y).
//
// The centre is first snapped to 1/256 pixel (X = round(256*x), halves away from zero, likewise Y);
// then the GL specification's aliased point rule is applied in GL window coordinates (y up), which
// in our y-down coordinates reads, with w = aliased_point_width(size):
//   odd w:  x0 = floor(X/256) - (w-1)/2,          y0 = ceil(Y/256) - 1 - (w-1)/2
//   even w: x0 = floor(X/256 + 1/2) - w/2,        y0 = ceil(Y/256 - 1/2) - w/2
// and the rectangle is [x0, x0 + w) x [y0, y0 + w). A centre exactly on a pixel boundary therefore
// goes right in x and up (to the smaller row) in y.
inline PixelRect aliased_point_rect(float x, float y, float size)
{
    auto snap = [](float v) {
        const float s = v * 256.0f;
        return s >= 0.0f ? static_cast<int>(s + 0.5f) : -static_cast<int>(0.5f - s);
    };
    // floor(n / 256) for any sign (arithmetic shift)
    auto fl = [](int n) { return n >> 8; };
    auto ce = [](int n) { return -((-n) >> 8); };
    const int w = aliased_point_width(size);
    const int X = snap(x), Y = snap(y);
    int x0, y0;
    if (w & 1) {
        x0 = fl(X) - (w - 1) / 2;
        y0 = ce(Y) - 1 - (w - 1) / 2;
    } else {
        x0 = fl(X + 128) - w / 2;
        y0 = ce(Y - 128) - w / 2;
    }
    return {x0, y0, x0 + w, y0 + w};
}

}  // namespace fixpipe::raster
