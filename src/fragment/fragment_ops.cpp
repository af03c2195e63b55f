#include "fragment/fragment_ops.hpp"

#include "fragment/stages.hpp"
#include "fragment/texture_env.hpp"

#include <algorithm>
#include <bit>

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
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        std::uint8_t* p = row + i * cb.bytes_per_pixel;
        for (int c = 0; c < 4; ++c)
            if (cb.offset[c] >= 0 && s.color_mask[c]) p[cb.offset[c]] = color.rgba8[c][i];
    }
}

}  // namespace

void process_fragments(const FragmentState& s, const FragmentSpan& span) {
    std::uint64_t mask = span.mask;
    FragmentColors color;
    const int n = span.length;
    for (int c = 0; c < 4; ++c) std::copy_n(span.varying[kVaryingColor + c], n, color.rgba[c]);
    // Polygon stipple (3.5.2) removes fragments of filled polygons (fragment/stages.hpp).
    if (s.ops.polygon_stipple) mask = polygon_stipple_mask(s.ops, span, mask);

    // The per-fragment operations of GL 1.5 sections 3.8 to 4.2, in the specification's order.
    // Float stage:
    //   texturing and texture environments (3.8.13), colour sum (3.9), fog (3.10).
    // Texturing (3.8, fragment/texture_env.cpp): every enabled unit's lookup and environment.
    if (s.texture) apply_texturing(*s.texture, span, mask, color.rgba);
    // Colour sum (3.9): the secondary colour's RGB (separate specular) added after texturing.
    if (s.color_sum)
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < n; ++i) color.rgba[c][i] = color.rgba[c][i] + span.varying[kVaryingSecondary + c][i];
    // Fog (3.10), after texturing and colour sum (fragment/stages.hpp).
    if (s.ops.fog) fog_stage(s.ops, span, color.rgba);
    // Pixel ownership and the scissor test (4.1.1-4.1.2) are the rasterizer's clip rectangle.
    // Quantization to the 8-bit buffer format (rules section 3):
    for (int c = 0; c < 4; ++c)
        for (int i = 0; i < n; ++i) color.rgba8[c][i] = float_to_ubyte(color.rgba[c][i]);
    // Tests: alpha (4.1.4), stencil (4.1.5), depth (4.1.6).
    if (s.ops.alpha_test) mask = alpha_test_stage(s.ops, color.rgba8[3], mask);
    if (s.ops.stencil) mask = stencil_depth_stage(s, span, mask);  // the depth test included
    else if (s.depth_test) mask = depth_test_span(s, span, mask);
    // 8-bit stage: blending (4.1.7), dithering (ignored, as llvmpipe does), logic op (4.1.8),
    // then the colour mask and the write (4.2.2).
    if (mask && s.color && (s.ops.blend || s.ops.logic_op)) color_ops_stage(s, span, color.rgba8, mask);
    if (mask && s.color) write_colors(s, span, color, mask);
}

}  // namespace fixpipe
