// Per-fragment operations, in the order of GL 1.5 sections 3.8 to 4.2 (see process_fragments).
#pragma once

#include <array>

#include "fragment/fragment_config.hpp"
#include "fragment/fragment_span.hpp"
#include "framebuffer/framebuffer.hpp"

namespace fixpipe {

struct TextureStage;  // fragment/texture_env.hpp

struct FragmentState {
    ColorBuffer* color = nullptr;
    DepthBuffer* depth = nullptr;
    bool depth_test = false;  // true only when enabled AND a depth buffer exists
    CompareFunc depth_func = CompareFunc::Less;
    bool depth_write = true;
    std::array<bool, 4> color_mask{true, true, true, true};
    bool color_sum = false;  // colour sum (3.9): add the secondary colour's RGB (separate specular)
    // Alpha/stencil tests, fog, blending, logic op, polygon offset and stipple (fragment_config.hpp).
    FragmentOpsConfig ops;
    // Texturing (3.8): the batch's enabled units, samplers and environments; null when none.
    const TextureStage* texture = nullptr;
    bool operator==(const FragmentState&) const = default;
};

// Colours of the fragments of one span as they move through the stages: float RGBA until the
// quantization to the buffer's 8 bits, then 8-bit RGBA.
struct FragmentColors {
    float rgba[4][FragmentSpan::kMaxLength];
    std::uint8_t rgba8[4][FragmentSpan::kMaxLength];
};

// Runs the per-fragment operations on a span; returns the mask of the fragments written.
std::uint64_t process_fragments(const FragmentState& state, const FragmentSpan& span);

// The same for a one-pixel span, recording every stage's values in `probe` (the pixel tracer).
struct FragmentProbe;  // fragment/fragment_probe.hpp
void process_fragment_probed(const FragmentState& state, const FragmentSpan& one_pixel, FragmentProbe& probe);

// The per-fragment stage as the rasterizer's sink.
struct FragmentSink {
    const FragmentState* state;
    static constexpr bool kTraced = false;
    void operator()(const FragmentSpan& span) const { process_fragments(*state, span); }
};

}  // namespace fixpipe
