#include "fragment/stages.hpp"

#include "fragment/blend.hpp"
#include "fragment/fog.hpp"
#include "fragment/tests.hpp"

namespace fixpipe {

std::uint64_t polygon_stipple_mask(const FragmentOpsConfig& ops, const FragmentSpan& span, std::uint64_t mask) {
    // Pattern rows count from the bottom of the window (GL window y), bits from x = 0.
    const int y_gl = ops.framebuffer_height - 1 - span.row;
    const std::uint32_t bits = (*ops.stipple_pattern)[static_cast<unsigned>(y_gl) & 31u];
    for (int i = 0; i < span.length; ++i)
        if (!((bits >> (static_cast<unsigned>(span.x + i) & 31u)) & 1u)) mask &= ~(std::uint64_t{1} << i);
    return mask;
}

void fog_stage(const FragmentOpsConfig& ops, const FragmentSpan& span, float (&rgba)[4][FragmentSpan::kMaxLength]) {
    float* const rgb[3] = {rgba[0], rgba[1], rgba[2]};
    apply_fog(ops.fog_params, rgb, span.varying[kVaryingFog], span.length);
}

std::uint64_t alpha_test_stage(const FragmentOpsConfig& ops, const std::uint8_t* alpha, std::uint64_t mask) {
    return alpha_test_span(ops.alpha_func, ops.alpha_ref, alpha, mask);
}

std::uint64_t stencil_depth_stage(const FragmentState& s, const FragmentSpan& span, std::uint64_t mask) {
    float z[FragmentSpan::kMaxLength];
    for (int i = 0; i < span.length; ++i) {
        const float v = span.z[i] + s.ops.z_offset;
        z[i] = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    }
    const StencilFaceConfig& face = span.front_facing ? s.ops.stencil_front : s.ops.stencil_back;
    return stencil_depth_test_span(face, *s.depth, s.depth_test, s.depth_func, s.depth_write, span.x, span.row, z, mask);
}

void color_ops_stage(const FragmentState& s, const FragmentSpan& span, std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength],
                     std::uint64_t mask) {
    if (s.ops.logic_op) logic_op_span(s.ops.logic, *s.color, span.x, span.row, rgba8, mask);
    else blend_span(s.ops.blend_cfg, *s.color, span.x, span.row, rgba8, mask);
}

}  // namespace fixpipe
