#include "fragment/fragment_ops.hpp"

#include "fragment/blend.hpp"
#include "fragment/stages.hpp"
#include "fragment/tests.hpp"
#include "fragment/fragment_probe.hpp"
#include "fragment/texture_env.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fixpipe {

namespace {

float clamp01(float z) { return z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f; }

// Depth test on one span; clears the mask bits of fragments that fail.
std::uint64_t depth_test_span(const FragmentState& s, const FragmentSpan& span, std::uint64_t mask) {
    DepthBuffer& db = *s.depth;
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        const int x = span.x + i;
        const std::uint32_t z = quantize_depth(db.format, clamp01(span.z[i] + s.ops.z_offset));  // + polygon offset
        if (compare(s.depth_func, z, db.get(x, span.row))) {
            if (s.depth_write) db.set(x, span.row, z);
        } else {
            mask &= ~(std::uint64_t{1} << i);
        }
    }
    return mask;
}

void write_colors(const FragmentState& s, const FragmentSpan& span, const FragmentColors& color, std::uint64_t mask) {
    const ColorBuffer& cb = *s.color;
    std::uint8_t* row = cb.address(span.x, span.row);
    // Specialised (the common case): RGBA8 in memory order, every channel writable.
    if (cb.bytes_per_pixel == 4 && cb.offset[0] == 0 && cb.offset[1] == 1 && cb.offset[2] == 2 && cb.offset[3] == 3 &&
        s.color_mask[0] && s.color_mask[1] && s.color_mask[2] && s.color_mask[3]) {
        auto write_one = [&](int k) {
            const std::uint8_t px[4] = {color.rgba8[0][k], color.rgba8[1][k], color.rgba8[2][k], color.rgba8[3][k]};
            std::memcpy(row + k * 4, px, 4);
        };
        int i = 0;
#if defined(__SSE2__)
        // Runs of four covered pixels: interleave the four channel rows into RGBA and store 16 bytes.
        for (; i + 4 <= span.length; i += 4) {
            if ((mask >> i & 0xFu) != 0xFu) {
                for (int k = i; k < i + 4; ++k)
                    if (mask >> k & 1u) write_one(k);
                continue;
            }
            auto channel = [&](int c) {
                std::int32_t v;
                std::memcpy(&v, color.rgba8[c] + i, 4);
                return _mm_cvtsi32_si128(v);
            };
            const __m128i rg = _mm_unpacklo_epi8(channel(0), channel(1)), ba = _mm_unpacklo_epi8(channel(2), channel(3));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(row + i * 4), _mm_unpacklo_epi16(rg, ba));
        }
#endif
        for (; i < span.length; ++i)
            if (mask >> i & 1u) write_one(i);
        return;
    }
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        std::uint8_t* p = row + i * cb.bytes_per_pixel;
        for (int c = 0; c < 4; ++c)
            if (cb.offset[c] >= 0 && s.color_mask[c]) p[cb.offset[c]] = color.rgba8[c][i];
    }
}

// float_to_ubyte over one channel of a span. SSE2 (every x86-64) does four at a time with the
// same arithmetic: MAXPS(c, 0) is 0 for NaN as the scalar select is, then the 1.5 * 2^23 rounding.
void quantize_channel(const float* in, std::uint8_t* out, int n) {
    int i = 0;
#if defined(__SSE2__)
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), scale = _mm_set1_ps(255.0f),
                 magic = _mm_set1_ps(12582912.0f);
    const __m128i low_byte = _mm_set1_epi32(0xFF);
    auto lanes = [&](const float* p) {
        const __m128 v = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(p), zero), one);
        return _mm_and_si128(_mm_castps_si128(_mm_add_ps(_mm_mul_ps(v, scale), magic)), low_byte);
    };
    for (; i + 8 <= n; i += 8) {  // the low bytes of eight lanes, packed to eight bytes
        const __m128i words = _mm_packs_epi32(lanes(in + i), lanes(in + i + 4));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(words, words));
    }
#endif
    for (; i < n; ++i) out[i] = float_to_ubyte(in[i]);
}

// The stored colour of one pixel as blending sees it: alpha 255 when the buffer has none.
void read_buffer_color(const ColorBuffer& cb, int x, int row, std::uint8_t out[4]) {
    const std::uint8_t* p = cb.address(x, row);
    for (int c = 0; c < 4; ++c) out[c] = cb.offset[c] >= 0 ? p[cb.offset[c]] : (c == 3 ? 255 : 0);
}

// The per-fragment operations of GL 1.5 sections 3.8 to 4.2, in the specification's order. With
// Probe, the same code also records what happens to fragment 0 of a one-pixel span (the tracer's
// view of a chosen pixel); without it, every `if constexpr (Probe)` compiles away.
template <bool Probe>
std::uint64_t run_fragment_ops(const FragmentState& s, const FragmentSpan& span, FragmentProbe* probe) {
    std::uint64_t mask = span.mask;
    FragmentColors color;
    const int n = span.length;
    for (int c = 0; c < 4; ++c) std::copy_n(span.varying[kVaryingColor + c], n, color.rgba[c]);
    auto record = [&](float (&dst)[4]) {
        if constexpr (Probe) for (int c = 0; c < 4; ++c) dst[c] = color.rgba[c][0];
    };
    if constexpr (Probe) {
        probe->z = span.z[0];
        if (s.color_sum)  // the secondary colour is interpolated only for the colour sum
            for (int c = 0; c < 4; ++c) probe->secondary[c] = span.varying[kVaryingSecondary + c][0];
        record(probe->primary);
    }
    // Polygon stipple (3.5.2) removes fragments of filled polygons (fragment/stages.hpp).
    if (s.ops.polygon_stipple) mask = polygon_stipple_mask(s.ops, span, mask);
    if constexpr (Probe) probe->stippled_out = mask == 0;

    // Float stage:
    //   texturing and texture environments (3.8.13), colour sum (3.9), fog (3.10).
    // Texturing (3.8, fragment/texture_env.cpp): every enabled unit's lookup and environment.
    if (s.texture) {
        apply_texturing(*s.texture, span, mask, color.rgba, Probe ? &probe->texturing : nullptr);
        if constexpr (Probe) { probe->textured = true; record(probe->after_texturing); }
    }
    // Colour sum (3.9): the secondary colour's RGB (separate specular) added after texturing.
    if (s.color_sum) {
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < n; ++i) color.rgba[c][i] = color.rgba[c][i] + span.varying[kVaryingSecondary + c][i];
        if constexpr (Probe) { probe->color_sum = true; record(probe->after_color_sum); }
    }
    // Fog (3.10), after texturing and colour sum (fragment/stages.hpp).
    if (s.ops.fog) {
        fog_stage(s.ops, span, color.rgba);
        if constexpr (Probe) { probe->fogged = true; probe->fog_coord = span.varying[kVaryingFog][0]; record(probe->after_fog); }
    }
    // Pixel ownership and the scissor test (4.1.1-4.1.2) are the rasterizer's clip rectangle.
    // Quantization to the 8-bit buffer format (rules section 3):
    for (int c = 0; c < 4; ++c) quantize_channel(color.rgba[c], color.rgba8[c], n);
    if constexpr (Probe) {
        for (int c = 0; c < 4; ++c) probe->quantized[c] = color.rgba8[c][0];
        if (s.color) read_buffer_color(*s.color, span.x, span.row, probe->color_before);
    }
    // Tests: alpha (4.1.4), stencil (4.1.5), depth (4.1.6).
    if (s.ops.alpha_test) {
        const std::uint64_t before = mask;
        mask = alpha_test_stage(s.ops, color.rgba8[3], mask);
        if constexpr (Probe) { probe->alpha_tested = before != 0; probe->alpha_pass = mask != 0 || before == 0; }
    }
    if constexpr (Probe) {
        if (mask && (s.ops.stencil || s.depth_test)) {
            const DepthBuffer& db = *s.depth;
            const float zc = clamp01(span.z[0] + s.ops.z_offset);
            probe->depth_fragment = quantize_depth(db.format, zc);
            probe->depth_before = db.get(span.x, span.row);
            if (s.ops.stencil) {
                const StencilFaceConfig& f = span.front_facing ? s.ops.stencil_front : s.ops.stencil_back;
                probe->stencil_tested = true;
                probe->stencil_before = stencil_get(db, span.x, span.row);
                probe->stencil_pass = compare(f.func, static_cast<std::uint32_t>(f.ref & f.value_mask),
                                              static_cast<std::uint32_t>(probe->stencil_before & f.value_mask));
            }
            probe->depth_tested = s.depth_test && probe->stencil_pass;
        }
    }
    if (s.ops.stencil) mask = stencil_depth_stage(s, span, mask);  // the depth test included
    else if (s.depth_test) mask = depth_test_span(s, span, mask);
    if constexpr (Probe) {
        if (probe->depth_tested) probe->depth_pass = mask != 0;
        if (probe->stencil_tested || probe->depth_tested) probe->depth_after = s.depth->get(span.x, span.row);
        if (probe->stencil_tested) probe->stencil_after = stencil_get(*s.depth, span.x, span.row);
    }
    // 8-bit stage: blending (4.1.7), dithering (ignored, as llvmpipe does), logic op (4.1.8),
    // then the colour mask and the write (4.2.2).
    if (mask && s.color && (s.ops.blend || s.ops.logic_op)) {
        if constexpr (Probe) {
            probe->blended = s.ops.blend && !s.ops.logic_op;
            probe->logic_op = s.ops.logic_op;
            if (probe->blended) {
                const std::uint8_t src[4] = {color.rgba8[0][0], color.rgba8[1][0], color.rgba8[2][0], color.rgba8[3][0]};
                const BlendConfig& b = s.ops.blend_cfg;
                for (int c = 0; c < 4; ++c) {
                    probe->src_factor[c] = static_cast<std::uint8_t>(
                        blend_factor_value(c < 3 ? b.src_rgb : b.src_alpha, c, src, probe->color_before, b.constant));
                    probe->dst_factor[c] = static_cast<std::uint8_t>(
                        blend_factor_value(c < 3 ? b.dst_rgb : b.dst_alpha, c, src, probe->color_before, b.constant));
                }
            }
        }
        color_ops_stage(s, span, color.rgba8, mask);
        if constexpr (Probe) for (int c = 0; c < 4; ++c) probe->blended_color[c] = color.rgba8[c][0];
    }
    if (mask && s.color) write_colors(s, span, color, mask);
    if constexpr (Probe) {
        probe->written = mask != 0 && s.color;
        if (s.color) read_buffer_color(*s.color, span.x, span.row, probe->color_after);
    }
    return mask;
}

}  // namespace

std::uint64_t process_fragments(const FragmentState& s, const FragmentSpan& span) {
    return run_fragment_ops<false>(s, span, nullptr);
}

void process_fragment_probed(const FragmentState& s, const FragmentSpan& one_pixel, FragmentProbe& probe) {
    run_fragment_ops<true>(s, one_pixel, &probe);
}

}  // namespace fixpipe
