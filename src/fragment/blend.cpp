#include "fragment/blend.hpp"

#include <algorithm>
#include <bit>

#include "fragment/logic_op.hpp"

namespace fixpipe {

std::uint32_t blend_factor_value(BlendFactor f, int c, const std::uint8_t src[4], const std::uint8_t dst[4],
                                 const std::uint8_t constant[4]) {
    switch (f) {
        case BlendFactor::Zero: return 0;
        case BlendFactor::One: return 255;
        case BlendFactor::SrcColor: return src[c];
        case BlendFactor::OneMinusSrcColor: return 255u - src[c];
        case BlendFactor::DstColor: return dst[c];
        case BlendFactor::OneMinusDstColor: return 255u - dst[c];
        case BlendFactor::SrcAlpha: return src[3];
        case BlendFactor::OneMinusSrcAlpha: return 255u - src[3];
        case BlendFactor::DstAlpha: return dst[3];
        case BlendFactor::OneMinusDstAlpha: return 255u - dst[3];
        case BlendFactor::SrcAlphaSaturate:
            // (f, f, f, 1) with f = min(As, 1 - Ad).
            return c == 3 ? 255u : std::min<std::uint32_t>(src[3], 255u - dst[3]);
        case BlendFactor::ConstantColor: return constant[c];
        case BlendFactor::OneMinusConstantColor: return 255u - constant[c];
        case BlendFactor::ConstantAlpha: return constant[3];
        case BlendFactor::OneMinusConstantAlpha: return 255u - constant[3];
    }
    return 0;
}

namespace {

std::uint8_t combine(BlendEquation eq, std::uint32_t s, std::uint32_t d, std::uint32_t fs, std::uint32_t fd) {
    switch (eq) {
        case BlendEquation::Min: return static_cast<std::uint8_t>(std::min(s, d));
        case BlendEquation::Max: return static_cast<std::uint8_t>(std::max(s, d));
        default: break;
    }
    const std::uint32_t st = mul_unorm8(s, fs), dt = mul_unorm8(d, fd);
    switch (eq) {
        case BlendEquation::Add: return static_cast<std::uint8_t>(std::min<std::uint32_t>(255u, st + dt));
        case BlendEquation::Subtract: return static_cast<std::uint8_t>(st > dt ? st - dt : 0u);
        case BlendEquation::ReverseSubtract: return static_cast<std::uint8_t>(dt > st ? dt - st : 0u);
        default: return 0;
    }
}

}  // namespace

void blend_pixel(const BlendConfig& cfg, const std::uint8_t src[4], const std::uint8_t dst[4], std::uint8_t out[4]) {
    for (int c = 0; c < 3; ++c)
        out[c] = combine(cfg.eq_rgb, src[c], dst[c], blend_factor_value(cfg.src_rgb, c, src, dst, cfg.constant),
                         blend_factor_value(cfg.dst_rgb, c, src, dst, cfg.constant));
    out[3] = combine(cfg.eq_alpha, src[3], dst[3], blend_factor_value(cfg.src_alpha, 3, src, dst, cfg.constant),
                     blend_factor_value(cfg.dst_alpha, 3, src, dst, cfg.constant));
}

std::uint8_t blend_constant_to_ubyte(float c) { return float_to_ubyte(c); }

namespace {
// The stored colour of a pixel in RGBA order; a channel the buffer lacks reads as 255 (alpha) or 0.
void load_dst(const ColorBuffer& cb, const std::uint8_t* p, std::uint8_t dst[4]) {
    for (int c = 0; c < 4; ++c) dst[c] = cb.offset[c] >= 0 ? p[cb.offset[c]] : (c == 3 ? 255 : 0);
}
}  // namespace

void blend_span(const BlendConfig& cfg, const ColorBuffer& cb, int x, int row,
                std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength], std::uint64_t mask) {
    const std::uint8_t* base = cb.address(x, row);
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        std::uint8_t src[4], dst[4], out[4];
        for (int c = 0; c < 4; ++c) src[c] = rgba8[c][i];
        load_dst(cb, base + i * cb.bytes_per_pixel, dst);
        blend_pixel(cfg, src, dst, out);
        for (int c = 0; c < 4; ++c) rgba8[c][i] = out[c];
    }
}

void logic_op_span(LogicOp op, const ColorBuffer& cb, int x, int row, std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength],
                   std::uint64_t mask) {
    const std::uint8_t* base = cb.address(x, row);
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        std::uint8_t dst[4];
        load_dst(cb, base + i * cb.bytes_per_pixel, dst);
        for (int c = 0; c < 4; ++c) rgba8[c][i] = apply_logic_op(op, rgba8[c][i], dst[c]);
    }
}

}  // namespace fixpipe
