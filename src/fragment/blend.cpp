#include "fragment/blend.hpp"

#include <algorithm>
#include <bit>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// ---- Specialised blend spans ----------------------------------------------------------------------
// The one place where blending is specialised on state: the two blend functions height plots and
// most programs use (glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) "over" and (GL_SRC_ALPHA,
// GL_ONE) "additive", GL_FUNC_ADD) on an RGBA8 buffer get a loop without per-channel dispatch; it
// computes exactly what blend_pixel computes. Every other state takes the generic loop below.
namespace {

enum class FastBlend { None, Over, Additive };

FastBlend fast_blend(const BlendConfig& cfg, const ColorBuffer& cb) {
    if (cb.bytes_per_pixel != 4 || cb.offset[0] != 0 || cb.offset[1] != 1 || cb.offset[2] != 2 || cb.offset[3] != 3)
        return FastBlend::None;
    if (cfg.eq_rgb != BlendEquation::Add || cfg.eq_alpha != BlendEquation::Add) return FastBlend::None;
    if (cfg.src_rgb != BlendFactor::SrcAlpha || cfg.src_alpha != BlendFactor::SrcAlpha) return FastBlend::None;
    if (cfg.dst_rgb == BlendFactor::OneMinusSrcAlpha && cfg.dst_alpha == BlendFactor::OneMinusSrcAlpha)
        return FastBlend::Over;
    if (cfg.dst_rgb == BlendFactor::One && cfg.dst_alpha == BlendFactor::One) return FastBlend::Additive;
    return FastBlend::None;
}

// Every pixel of [0, n) is blended, in or out of the mask (all lie inside the span's row of the
// buffer; the write stage stores only the masked ones), so that the loop has no branch and
// vectorizes.
template <FastBlend Mode>
void blend_span_rgba8(const std::uint8_t* base, std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength], int n) {
    int i = 0;
#if defined(__SSE2__)
    // Eight pixels at a time in 16-bit lanes: x * y <= 65025 and t + (t >> 8) + 128 <= 65407 fit,
    // so MULN is exact; the sum (<= 510) saturates to 255 in the final pack.
    const __m128i zero = _mm_setzero_si128(), bias = _mm_set1_epi16(128), ones = _mm_set1_epi16(255),
                  low_byte = _mm_set1_epi32(0xFF);
    auto muln = [&](__m128i x, __m128i y) {
        const __m128i t = _mm_mullo_epi16(x, y);
        return _mm_srli_epi16(_mm_add_epi16(_mm_add_epi16(t, _mm_srli_epi16(t, 8)), bias), 8);
    };
    for (; i + 8 <= n; i += 8) {
        const __m128i d0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(base + i * 4));
        const __m128i d1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(base + i * 4 + 16));
        const __m128i a = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(rgba8[3] + i)), zero);
        const __m128i fd = Mode == FastBlend::Over ? _mm_sub_epi16(ones, a) : ones;
        __m128i out[4];
        for (int c = 0; c < 4; ++c) {  // alpha last: the colour channels read the source alpha
            const __m128i src = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(rgba8[c] + i)), zero);
            const __m128i dst = _mm_packs_epi32(_mm_and_si128(_mm_srli_epi32(d0, 8 * c), low_byte),
                                                _mm_and_si128(_mm_srli_epi32(d1, 8 * c), low_byte));
            out[c] = _mm_add_epi16(muln(src, a), muln(dst, fd));
        }
        for (int c = 0; c < 4; ++c) _mm_storel_epi64(reinterpret_cast<__m128i*>(rgba8[c] + i), _mm_packus_epi16(out[c], zero));
    }
#endif
    for (; i < n; ++i) {
        const std::uint32_t a = rgba8[3][i], fd = Mode == FastBlend::Over ? 255u - a : 255u;
        for (int c = 0; c < 4; ++c) {  // alpha last: the colour channels read the source alpha
            const std::uint32_t sum = mul_unorm8(rgba8[c][i], a) + mul_unorm8(base[i * 4 + c], fd);
            rgba8[c][i] = static_cast<std::uint8_t>(sum < 255u ? sum : 255u);
        }
    }
}

}  // namespace

void blend_span(const BlendConfig& cfg, const ColorBuffer& cb, int x, int row,
                std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength], std::uint64_t mask) {
    const std::uint8_t* base = cb.address(x, row);
    const int n = 64 - std::countl_zero(mask);  // up to the last fragment of the span
    switch (fast_blend(cfg, cb)) {
        case FastBlend::Over: return blend_span_rgba8<FastBlend::Over>(base, rgba8, n);
        case FastBlend::Additive: return blend_span_rgba8<FastBlend::Additive>(base, rgba8, n);
        case FastBlend::None: break;
    }
    // Generic: any factors, equations and buffer layout.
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
