// Texture sampling as llvmpipe does it (rules section 5): texel addressing per wrap mode, NEAREST and
// LINEAR filtering, level of detail per 2x2 quad and mipmap level choice.
//
// Two paths, chosen per texture as llvmpipe chooses them: when every wrap mode in use is REPEAT or
// CLAMP_TO_EDGE the "fixed-point" path (8-bit weights, 8-bit lerps); otherwise (CLAMP,
// CLAMP_TO_BORDER, MIRRORED_REPEAT on s or t) the float path (float weights and lerps, border
// colour for texels outside the image).
#pragma once

#include <array>
#include <cstdint>

#include "state/texture_state.hpp"

namespace fixpipe {

struct SamplerLevel {
    const std::uint8_t* texels = nullptr;  // RGBA8, rebased (see TextureImage)
    int width = 0, height = 0;
    bool operator==(const SamplerLevel&) const = default;
};

// A texture as one batch samples it (pointers into the texture object, valid during the draw).
struct SamplerState {
    bool is_2d = true;
    TexWrap wrap_s = TexWrap::Repeat, wrap_t = TexWrap::Repeat;
    TexFilter min_filter = TexFilter::Nearest;  // as set; the mip part is dropped when max_lod <= 0
    TexFilter mag_filter = TexFilter::Nearest;
    bool fixed_point = true;
    int first = 0, last = 0;  // absolute levels
    SamplerLevel level[kMaxTextureLevels];
    float lod_bias = 0.0f, min_lod = 0.0f, max_lod = 1000.0f;
    bool bias_nonzero = false, apply_min_lod = false, apply_max_lod = false;
    std::array<float, 4> border{0, 0, 0, 0};  // rebased to the base format, clamped to [0, 1]
    bool operator==(const SamplerState&) const = default;
};

// Builds the sampler of a complete texture with levels [first, last]; unit_lod_bias is the texture
// unit's GL_TEXTURE_LOD_BIAS (added to the object's).
SamplerState make_sampler(const TextureObject& tex, int first, int last, float unit_lod_bias);

// The mipmap decision for one 2x2 quad.
struct QuadLod {
    bool minify = false;
    int level0 = 0, level1 = 0;
    float weight = 0.0f;  // float path: level blend weight
    int weight8 = 0;      // fixed-point path: trunc(weight * 256)
};

// rho^2 of a quad from the (projected) texture coordinates of its top-left, top-right and
// bottom-left pixels.
float quad_rho2(const SamplerState& s, float s_tl, float t_tl, float s_tr, float t_tr, float s_bl, float t_bl);
QuadLod select_lod(const SamplerState& s, float rho2);
// Whether the sampler needs a LOD at all (mipmapping, or different min and mag filters).
bool sampler_needs_lod(const SamplerState& s);

// One texture lookup; out is RGBA in [0, 1].
void sample_texture(const SamplerState& s, float sc, float tc, const QuadLod& lod, float out[4]);

// What that lookup reads, for the tracer: per level used, the texels (column i, row j, value) and
// the filter weights toward the second column and row (LINEAR; NEAREST reads one texel), and the
// weight between the two levels. Texel order: (i0, j0), (i1, j0), (i0, j1), (i1, j1).
struct TexelFetch {
    int i = 0, j = 0;
    float rgba[4] = {0, 0, 0, 0};
};
struct LevelLookup {
    int level = 0;
    int count = 0;
    float weight_s = 0, weight_t = 0;
    TexelFetch texel[4];
};
struct TextureLookup {
    bool fixed_point = true, linear = false;
    int levels = 0;
    float level_weight = 0;
    LevelLookup level[2];
};
void describe_texture_lookup(const SamplerState& s, float sc, float tc, const QuadLod& lod, TextureLookup& out);

// Exposed for the unit tests.
namespace texsample {
float fast_log2(float x);
int float_exponent(float x);
std::uint8_t lerp8(std::uint8_t v0, std::uint8_t v1, int w);
int nearest_fixed(float s, int size, TexWrap wrap);
void linear_fixed(float s, int size, TexWrap wrap, int& i0, int& i1, int& weight);
int nearest_float(float s, int size, TexWrap wrap);
void linear_float(float s, int size, TexWrap wrap, int& i0, int& i1, float& weight);
}  // namespace texsample

}  // namespace fixpipe
