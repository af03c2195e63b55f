// The per-batch configuration of the fragment operations beyond the depth test: alpha test,
// stencil, fog, blending, logic op, polygon offset and polygon stipple. Built from the GL state by
// api/draw_dispatch.cpp (make_fragment_config in api/fragment_config.cpp), read by
// process_fragments. Everything is already in the form the per-fragment code uses (8-bit
// references, precomputed fog parameters).
#pragma once

#include <array>
#include <cstdint>

#include "fragment/blend.hpp"
#include "fragment/fog.hpp"
#include "state/fragment_state.hpp"
#include "state/gl_types.hpp"

namespace fixpipe {

struct StencilFaceConfig {
    CompareFunc func = CompareFunc::Always;
    std::uint8_t ref = 0;  // clamped to [0, 255]
    std::uint8_t value_mask = 0xFF, write_mask = 0xFF;
    StencilOp fail = StencilOp::Keep, zfail = StencilOp::Keep, zpass = StencilOp::Keep;
    bool operator==(const StencilFaceConfig&) const = default;
};

struct FragmentOpsConfig {
    bool alpha_test = false;
    CompareFunc alpha_func = CompareFunc::Always;
    std::uint8_t alpha_ref = 0;

    bool stencil = false;  // enabled AND the buffer has stencil bits
    StencilFaceConfig stencil_front, stencil_back;

    bool fog = false;
    FogParams fog_params;

    bool blend = false;
    BlendConfig blend_cfg;

    bool logic_op = false;  // takes precedence over blending
    LogicOp logic = LogicOp::Copy;

    // Polygon offset of the primitive being drawn, added to window z before the clamp to [0, 1]
    // (set per triangle by primitive assembly).
    float z_offset = 0.0f;

    // Polygon stipple of filled polygons (set by primitive assembly for triangles only).
    bool polygon_stipple = false;
    const std::array<std::uint32_t, 32>* stipple_pattern = nullptr;  // rows bottom-up, bit i = x % 32 == i
    int framebuffer_height = 0;
    bool operator==(const FragmentOpsConfig&) const = default;
};

}  // namespace fixpipe
