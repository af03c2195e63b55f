// What the per-fragment stages did to one fragment, filled by process_fragment_probed for the
// pixel tracer (src/trace). Plain data: the trace writer turns it into text and JSON.
#pragma once

#include <cstdint>

#include "fragment/texture_sample.hpp"
#include "state/limits.hpp"

namespace fixpipe {

// Texturing of one fragment, per enabled unit in unit order.
struct TextureUnitProbe {
    int unit = 0;
    float coord[4] = {0, 0, 0, 0};  // interpolated s, t, r, q
    float s = 0, t = 0;             // s/q, t/q: where the texture is sampled
    bool has_lod = false;
    float rho2 = 0.0f;              // squared scale factor of the fragment's 2x2 quad
    QuadLod lod;                    // minify?, levels and level weight
    float texel[4] = {0, 0, 0, 0};  // the filtered texel
    TextureLookup lookup;           // the texels it was filtered from, with the weights
    float env_result[4] = {0, 0, 0, 0};  // the colour after this unit's environment
};

struct TexturingProbe {
    int count = 0;
    TextureUnitProbe unit[limits::kTextureUnits];
};

struct FragmentProbe {
    float z = 0.0f;  // window z, before polygon offset and the clamp
    float primary[4] = {0, 0, 0, 0}, secondary[4] = {0, 0, 0, 0};
    bool textured = false;
    TexturingProbe texturing;
    float after_texturing[4] = {0, 0, 0, 0};
    bool color_sum = false;
    float after_color_sum[4] = {0, 0, 0, 0};
    bool fogged = false;
    float fog_coord = 0.0f;
    float after_fog[4] = {0, 0, 0, 0};
    std::uint8_t quantized[4] = {0, 0, 0, 0};  // the colour as 8 bits, before the tests

    bool stippled_out = false;  // removed by polygon stipple
    bool alpha_tested = false, alpha_pass = true;
    bool stencil_tested = false, stencil_pass = true;
    std::uint8_t stencil_before = 0, stencil_after = 0;
    bool depth_tested = false, depth_pass = true;
    std::uint32_t depth_fragment = 0, depth_before = 0, depth_after = 0;  // quantized to the buffer's bits

    bool blended = false, logic_op = false;
    std::uint8_t color_before[4] = {0, 0, 0, 0};  // the buffer (alpha 255 without alpha bits)
    std::uint8_t src_factor[4] = {0, 0, 0, 0}, dst_factor[4] = {0, 0, 0, 0};  // blending only
    std::uint8_t blended_color[4] = {0, 0, 0, 0};  // after blend or logic op
    bool written = false;  // survived every test and reached the colour buffer
    std::uint8_t color_after[4] = {0, 0, 0, 0};
};

}  // namespace fixpipe
