// Blending (GL 1.5 section 4.1.7) on 8-bit colour buffers, in llvmpipe's 8-bit fixed-point
// arithmetic (rules section 3):
//   product   MULN(a, b) = (t + (t >> 8) + 128) >> 8 with t = a * b;
//   "1 - f"   255 - f;
//   ADD       min(255, s*fs + d*fd), SUBTRACT max(0, s*fs - d*fd), REVERSE_SUBTRACT max(0, d*fd - s*fs),
//   MIN/MAX   min/max(s, d) (the factors do not apply).
// Destination alpha of a buffer without alpha is 255 (the factor DST_ALPHA is ONE there).
#pragma once

#include <cstdint>

#include "fragment/fragment_span.hpp"
#include "framebuffer/framebuffer.hpp"
#include "state/fragment_state.hpp"

namespace fixpipe {

struct BlendConfig {
    BlendFactor src_rgb = BlendFactor::One, dst_rgb = BlendFactor::Zero;
    BlendFactor src_alpha = BlendFactor::One, dst_alpha = BlendFactor::Zero;
    BlendEquation eq_rgb = BlendEquation::Add, eq_alpha = BlendEquation::Add;
    std::uint8_t constant[4] = {0, 0, 0, 0};  // GL_BLEND_COLOR quantized to 8 bits
    bool operator==(const BlendConfig&) const = default;
};

// The 8-bit normalized product llvmpipe uses (exact for 0 and 255 operands).
inline std::uint32_t mul_unorm8(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t t = a * b;
    return (t + (t >> 8) + 128) >> 8;
}

// The 8-bit value of a factor for channel c (0..3) of one fragment.
std::uint32_t blend_factor_value(BlendFactor f, int c, const std::uint8_t src[4], const std::uint8_t dst[4],
                                 const std::uint8_t constant[4]);

// Blend one fragment: src is the incoming colour, dst the stored one (alpha 255 when the buffer
// has none), result into out (RGBA order).
void blend_pixel(const BlendConfig& cfg, const std::uint8_t src[4], const std::uint8_t dst[4], std::uint8_t out[4]);

// Blend constant (glBlendColor) to 8 bits, as llvmpipe converts it.
std::uint8_t blend_constant_to_ubyte(float c);

// The 8-bit colour stage of one span: blending (or, when `logic` is true, the logic op, which
// replaces it) against the stored pixels x .. x+n-1 of top-down row `row`. rgba8 is updated in
// place for the fragments in `mask`.
void blend_span(const BlendConfig& cfg, const ColorBuffer& cb, int x, int row,
                std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength], std::uint64_t mask);
void logic_op_span(LogicOp op, const ColorBuffer& cb, int x, int row, std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength],
                   std::uint64_t mask);

}  // namespace fixpipe
