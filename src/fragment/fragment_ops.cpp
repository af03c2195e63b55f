#include "fragment/fragment_ops.hpp"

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
        const std::uint32_t z = quantize_depth(db.format, clamp01(span.z[i]));
        if (compare(s.depth_func, z, db.get(x, span.row))) {
            if (s.depth_write) db.set(x, span.row, z);
        } else {
            mask &= ~(std::uint64_t{1} << i);
        }
    }
    return mask;
}

void write_colors(const FragmentState& s, const FragmentSpan& span, std::uint64_t mask) {
    const ColorBuffer& cb = *s.color;
    std::uint8_t* row = cb.address(span.x, span.row);
    const bool all_channels = s.color_mask[0] && s.color_mask[1] && s.color_mask[2] && s.color_mask[3];
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        std::uint8_t* p = row + i * cb.bytes_per_pixel;
        for (int c = 0; c < 4; ++c) {
            if (cb.offset[c] < 0 || !(all_channels || s.color_mask[c])) continue;
            p[cb.offset[c]] = float_to_ubyte(span.varying[kVaryingColor + c][i]);
        }
    }
}

}  // namespace

void process_fragments(const FragmentState& s, const FragmentSpan& span) {
    std::uint64_t mask = span.mask;
    if (s.depth_test) mask = depth_test_span(s, span, mask);
    if (mask && s.color) write_colors(s, span, mask);
}

}  // namespace fixpipe
