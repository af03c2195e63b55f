// The per-fragment stages of issue 6 as process_fragments calls them (fragment_ops.cpp): polygon
// stipple, fog, alpha test, stencil (with the depth test), blending / logic op.
#pragma once

#include <cstdint>

#include "fragment/fragment_ops.hpp"

namespace fixpipe {

std::uint64_t polygon_stipple_mask(const FragmentOpsConfig& ops, const FragmentSpan& span, std::uint64_t mask);
void fog_stage(const FragmentOpsConfig& ops, const FragmentSpan& span, float (&rgba)[4][FragmentSpan::kMaxLength]);
std::uint64_t alpha_test_stage(const FragmentOpsConfig& ops, const std::uint8_t* alpha, std::uint64_t mask);
// Stencil test and ops and the depth test (when enabled) together; needs a Z24S8 buffer.
std::uint64_t stencil_depth_stage(const FragmentState& s, const FragmentSpan& span, std::uint64_t mask);
void color_ops_stage(const FragmentState& s, const FragmentSpan& span, std::uint8_t (&rgba8)[4][FragmentSpan::kMaxLength],
                     std::uint64_t mask);

}  // namespace fixpipe
