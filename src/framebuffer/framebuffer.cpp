#include "framebuffer/framebuffer.hpp"

#include <bit>
#include <cmath>

namespace fixpipe {

void ColorBuffer::set_format(ColorFormat f) {
    format = f;
    switch (f) {
        case ColorFormat::RGBA: bytes_per_pixel = 4; offset[0] = 0; offset[1] = 1; offset[2] = 2; offset[3] = 3; break;
        case ColorFormat::BGRA: bytes_per_pixel = 4; offset[0] = 2; offset[1] = 1; offset[2] = 0; offset[3] = 3; break;
        case ColorFormat::ARGB: bytes_per_pixel = 4; offset[0] = 1; offset[1] = 2; offset[2] = 3; offset[3] = 0; break;
        case ColorFormat::RGB: bytes_per_pixel = 3; offset[0] = 0; offset[1] = 1; offset[2] = 2; offset[3] = -1; break;
        case ColorFormat::BGR: bytes_per_pixel = 3; offset[0] = 2; offset[1] = 1; offset[2] = 0; offset[3] = -1; break;
    }
}

void DepthBuffer::resize(int w, int h) {
    width = w;
    height = h;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    z16.clear();
    z32.clear();
    if (format == DepthFormat::Z16) z16.assign(n, 0);
    else if (format != DepthFormat::None) z32.assign(n, 0);
}

DepthFormat choose_depth_format(int depth_bits, int stencil_bits) {
    if (depth_bits > 0 && stencil_bits > 0) return DepthFormat::Z24S8;
    if (depth_bits >= 24) return DepthFormat::Z24X8;
    if (depth_bits >= 16) return DepthFormat::Z16;
    // llvmpipe gives no depth buffer below 16 bits; a stencil-only request still gets Z24S8.
    if (stencil_bits > 0) return DepthFormat::Z24S8;
    return DepthFormat::None;
}

std::uint32_t quantize_depth_clear(DepthFormat format, double z) {
    const double clamped = z < 0.0 ? 0.0 : (z > 1.0 ? 1.0 : z);
    const double max = format == DepthFormat::Z16 ? 65535.0 : 16777215.0;
    return static_cast<std::uint32_t>(std::lrint(clamped * max));
}


}  // namespace fixpipe
