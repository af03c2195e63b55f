// Per-fragment operations in the order of GL 1.5 chapter 4: scissor (already applied by the
// rasterizer's clip rectangle), depth test, then the colour write with the colour mask.
#pragma once

#include <array>

#include "fragment/fragment_span.hpp"
#include "framebuffer/framebuffer.hpp"

namespace fixpipe {

struct FragmentState {
    ColorBuffer* color = nullptr;
    DepthBuffer* depth = nullptr;
    bool depth_test = false;  // true only when enabled AND a depth buffer exists
    CompareFunc depth_func = CompareFunc::Less;
    bool depth_write = true;
    std::array<bool, 4> color_mask{true, true, true, true};
};

void process_fragments(const FragmentState& state, const FragmentSpan& span);

// The per-fragment stage as the rasterizer's sink.
struct FragmentSink {
    const FragmentState* state;
    void operator()(const FragmentSpan& span) const { process_fragments(*state, span); }
};

}  // namespace fixpipe
