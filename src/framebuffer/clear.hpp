// glClear's work on the buffers: fill the scissored region, honouring the write masks.
#pragma once

#include <array>
#include <cstdint>

#include "framebuffer/framebuffer.hpp"

namespace fixpipe {

// Region in top-down rows, half-open.
struct ClearRegion { int x0, y0, x1, y1; };

void clear_color(ColorBuffer& cb, const ClearRegion& r, const std::array<float, 4>& value,
                 const std::array<bool, 4>& mask);
void clear_depth(DepthBuffer& db, const ClearRegion& r, double value);

}  // namespace fixpipe
