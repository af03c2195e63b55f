// Texture environments (GL 1.5 section 3.8.13, ARB_texture_env_combine/crossbar) in float, as Mesa's
// fixed-function fragment program computes them: the legacy modes are first rewritten into the
// equivalent combine setup for the texture's base format, then evaluated as combine.
#pragma once

#include <array>

#include "fragment/fragment_span.hpp"
#include "fragment/texture_sample.hpp"
#include "state/texture_state.hpp"

namespace fixpipe {

struct CombineSetup {
    CombineFunc rgb = CombineFunc::Modulate, alpha = CombineFunc::Modulate;
    std::array<CombineSource, 3> source_rgb{}, source_alpha{};
    std::array<CombineOperand, 3> operand_rgb{}, operand_alpha{};
    float rgb_scale = 1.0f, alpha_scale = 1.0f;
    std::array<float, 4> color{0, 0, 0, 0};  // GL_TEXTURE_ENV_COLOR
    bool operator==(const CombineSetup&) const = default;
};

// The combine setup a unit's environment amounts to for a texture of the given base format.
CombineSetup derive_combine(const TexEnvState& env, TexBaseFormat base);

// One unit's environment for one fragment. tex: this unit's texel; prev: the previous unit's
// result (the primary colour for the first); primary: the fragment's primary colour; units: the
// texels of all units (crossbar sources; null entries for disabled units).
void apply_combine(const CombineSetup& c, const float tex[4], const float prev[4], const float primary[4],
                   const float* const units[], float out[4]);

// What the fragment stage needs of the enabled, complete units of one batch, in unit order.
struct TextureUnitStage {
    int unit = 0;  // which texture unit (texcoord slots kVaryingTexcoord + 4 * unit)
    SamplerState sampler;
    CombineSetup env;
    bool operator==(const TextureUnitStage&) const = default;
};
struct TextureStage {
    int count = 0;
    TextureUnitStage units[limits::kTextureUnits];
};

// Texturing of one span (GL 1.5 section 3.8): samples every unit and applies the environments in
// unit order to rgba (float, initially the primary colour) for the fragments in mask.
// `probe`, when given (the tracer's one-pixel spans), receives fragment 0's coordinates, level of
// detail, texels and environment results.
struct TexturingProbe;  // fragment/fragment_probe.hpp
void apply_texturing(const TextureStage& stage, const FragmentSpan& span, std::uint64_t mask,
                     float rgba[4][FragmentSpan::kMaxLength], TexturingProbe* probe = nullptr);

// The mipmap level (level0 + blend weight toward level1) each fragment of the span samples from
// unit u: the tracer's mipmap-level image.
void texture_levels(const TextureUnitStage& u, const FragmentSpan& span, std::uint64_t mask, float level[]);

}  // namespace fixpipe
