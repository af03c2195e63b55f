// The framebuffer: the caller's colour buffer (OSMesa renders straight into the memory the
// application handed to OSMesaMakeCurrent) and the depth buffer fixpipe owns.
//
// Coordinates: every stage below the API addresses pixels as (x, row) with row 0 at the TOP, as
// llvmpipe's rasterizer does (rules section 1); the colour buffer maps rows to memory according to
// OSMESA_Y_UP, the depth buffer stores rows top-down.
#pragma once

#include <cstddef>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "state/gl_types.hpp"

namespace fixpipe {

struct ColorBuffer {
    std::uint8_t* pixels = nullptr;  // caller's memory, or null when nothing is bound
    int width = 0, height = 0;
    int row_length = 0;  // pixels per row in memory (OSMESA_ROW_LENGTH, 0 = width)
    bool y_up = true;    // OSMESA_Y_UP: memory row 0 is the bottom row of the image
    ColorFormat format = ColorFormat::RGBA;
    int bytes_per_pixel = 4;
    int offset[4] = {0, 1, 2, 3};  // byte offset of R, G, B, A in a pixel; -1 when absent

    void set_format(ColorFormat f);
    int stride_pixels() const { return row_length > 0 ? row_length : width; }
    // Address of pixel x in top-down row `row`.
    std::uint8_t* address(int x, int row) const {
        const int memory_row = y_up ? height - 1 - row : row;
        return pixels + (static_cast<std::ptrdiff_t>(memory_row) * stride_pixels() + x) * bytes_per_pixel;
    }
    bool has_alpha() const { return offset[3] >= 0; }
};

struct DepthBuffer {
    DepthFormat format = DepthFormat::None;
    int width = 0, height = 0;
    std::vector<std::uint16_t> z16;  // Z16
    std::vector<std::uint32_t> z32;  // Z24X8 / Z24S8: depth in the low 24 bits, stencil in the top 8

    int bits() const { return format == DepthFormat::None ? 0 : format == DepthFormat::Z16 ? 16 : 24; }
    int stencil_bits() const { return format == DepthFormat::Z24S8 ? 8 : 0; }
    std::uint32_t max_value() const { return format == DepthFormat::Z16 ? 0xFFFFu : 0xFFFFFFu; }
    void resize(int w, int h);
    std::uint32_t get(int x, int row) const {
        const std::size_t i = static_cast<std::size_t>(row) * width + x;
        return format == DepthFormat::Z16 ? z16[i] : (z32[i] & 0xFFFFFFu);
    }
    void set(int x, int row, std::uint32_t z) {
        const std::size_t i = static_cast<std::size_t>(row) * width + x;
        if (format == DepthFormat::Z16) z16[i] = static_cast<std::uint16_t>(z);
        else z32[i] = (z32[i] & 0xFF000000u) | z;
    }
    void* data() { return format == DepthFormat::Z16 ? static_cast<void*>(z16.data()) : static_cast<void*>(z32.data()); }
    int bytes_per_value() const { return format == DepthFormat::Z16 ? 2 : 4; }
};

// Pick the depth/stencil layout from the bits a context asked for, as llvmpipe does.
DepthFormat choose_depth_format(int depth_bits, int stencil_bits);

// Quantization of window z (rules section 4).
// Per fragment, z already in [0, 1]: round_half_even(z * (2^bits - 1)), inline (it runs per fragment).
inline std::uint32_t quantize_depth(DepthFormat format, float z) {
    if (format == DepthFormat::Z16) {
        // Adding 128 moves the product into the binade where one float ulp is 2^-16, so the low
        // 16 mantissa bits hold round-to-nearest-even(z * 65535).
        const float biased = (z * (65535.0f / 65536.0f)) + 128.0f;
        return std::bit_cast<std::uint32_t>(biased) & 0xFFFFu;
    }
    // 24 bits: from 2^23 up the product is already an integer; below it, adding 2^23 rounds it to
    // the nearest even integer in the low mantissa bits (equal to nearbyint for every float in [0, 1]).
    const float v = z * 16777215.0f;
    if (v >= 8388608.0f) return static_cast<std::uint32_t>(v);
    return std::bit_cast<std::uint32_t>(v + 8388608.0f) - 0x4B000000u;
}
std::uint32_t quantize_depth_clear(DepthFormat format, double z);  // glClearDepth value

// Float colour to 8 bits: clamp to [0, 1], then round half to even of c * 255 (rules section 3).
// Clamped with selects (NaN goes to 0), then adding 1.5 * 2^23 leaves round_half_even(c * 255) in
// the low mantissa bits under the default rounding mode, exactly as nearbyint does (checked for
// every float in [0, 1]); without branches or a library call, so loops over spans vectorize.
inline std::uint8_t float_to_ubyte(float c) {
    float v = c > 0.0f ? c : 0.0f;
    v = v < 1.0f ? v : 1.0f;
    const float t = v * 255.0f + 12582912.0f;
    std::uint32_t bits;
    std::memcpy(&bits, &t, sizeof bits);
    return static_cast<std::uint8_t>(bits & 0xFFu);
}
inline float ubyte_to_float(std::uint8_t v) { return static_cast<float>(v) * static_cast<float>(1.0 / 255.0); }

// The accumulation buffer (GL 1.5 section 4.2.4): signed RGBA in [-1, 1] per pixel, top-down rows,
// present when the context asked for accumulation bits.
struct AccumBuffer {
    bool present = false;
    int width = 0, height = 0;
    std::vector<float> rgba;
    void resize(int w, int h) {
        width = w;
        height = h;
        if (present) rgba.assign(static_cast<std::size_t>(w) * h * 4, 0.0f);
    }
    float* at(int x, int row) { return rgba.data() + (static_cast<std::size_t>(row) * width + x) * 4; }
};

struct Framebuffer {
    ColorBuffer color;
    DepthBuffer depth;
    AccumBuffer accum;
    int width() const { return color.width; }
    int height() const { return color.height; }
};

}  // namespace fixpipe
