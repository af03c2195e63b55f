// Texture environments (fragment/texture_env.cpp) for every mode and base format against GL 1.5
// tables 3.22 and 3.23, in the float arithmetic of Mesa's fixed-function fragment shader.
#include <doctest/doctest.h>

#include "fragment/texture_env.hpp"

using namespace fixpipe;

namespace {

struct EnvCase {
    float out[4];
};

EnvCase run(TexEnvMode mode, TexBaseFormat base, const float tex[4], const float prev[4]) {
    TexEnvState env;
    env.mode = mode;
    env.color = {0.25f, 0.5f, 0.75f, 0.125f};
    const CombineSetup c = derive_combine(env, base);
    const float* units[4] = {};
    EnvCase r;
    apply_combine(c, tex, prev, prev, units, r.out);
    return r;
}

}  // namespace

TEST_CASE("texenv: REPLACE, MODULATE, DECAL, BLEND, ADD for each base format (GL 1.5 table 3.22/3.23)") {
    const float f[4] = {0.8f, 0.6f, 0.4f, 0.9f};  // incoming fragment
    const float cc[4] = {0.25f, 0.5f, 0.75f, 0.125f};
    // Texels as a sampler returns them: L (L, L, L, 1), A (0, 0, 0, A), I (I, I, I, I), LA (L, L, L, A).
    const float rgba[4] = {0.2f, 0.4f, 0.6f, 0.5f}, rgb[4] = {0.2f, 0.4f, 0.6f, 1.0f};
    const float lum[4] = {0.3f, 0.3f, 0.3f, 1.0f}, alpha[4] = {0.0f, 0.0f, 0.0f, 0.7f};
    const float inten[4] = {0.3f, 0.3f, 0.3f, 0.3f}, la[4] = {0.3f, 0.3f, 0.3f, 0.7f};

    // REPLACE
    EnvCase r = run(TexEnvMode::Replace, TexBaseFormat::RGBA, rgba, f);
    for (int c = 0; c < 4; ++c) CHECK(r.out[c] == rgba[c]);
    r = run(TexEnvMode::Replace, TexBaseFormat::RGB, rgb, f);
    CHECK(r.out[0] == rgb[0]);
    CHECK(r.out[3] == f[3]);  // RGB keeps the fragment's alpha
    r = run(TexEnvMode::Replace, TexBaseFormat::Alpha, alpha, f);
    CHECK(r.out[0] == f[0]);  // ALPHA keeps the fragment's colour
    CHECK(r.out[3] == alpha[3]);
    r = run(TexEnvMode::Replace, TexBaseFormat::Luminance, lum, f);
    CHECK(r.out[1] == lum[1]);
    CHECK(r.out[3] == f[3]);
    r = run(TexEnvMode::Replace, TexBaseFormat::Intensity, inten, f);
    CHECK(r.out[3] == inten[3]);

    // MODULATE: C = Cf Ct, A = Af At (alpha untouched for RGB/L, colour untouched for ALPHA).
    r = run(TexEnvMode::Modulate, TexBaseFormat::RGBA, rgba, f);
    for (int c = 0; c < 4; ++c) CHECK(r.out[c] == rgba[c] * f[c]);
    r = run(TexEnvMode::Modulate, TexBaseFormat::Luminance, lum, f);
    CHECK(r.out[0] == lum[0] * f[0]);
    CHECK(r.out[3] == f[3]);
    r = run(TexEnvMode::Modulate, TexBaseFormat::Alpha, alpha, f);
    CHECK(r.out[2] == f[2]);
    CHECK(r.out[3] == alpha[3] * f[3]);
    r = run(TexEnvMode::Modulate, TexBaseFormat::LuminanceAlpha, la, f);
    CHECK(r.out[1] == la[1] * f[1]);
    CHECK(r.out[3] == la[3] * f[3]);

    // DECAL: RGB replaces the colour, RGBA blends by At; alpha is the fragment's; others pass through.
    r = run(TexEnvMode::Decal, TexBaseFormat::RGB, rgb, f);
    CHECK(r.out[0] == rgb[0]);
    CHECK(r.out[3] == f[3]);
    r = run(TexEnvMode::Decal, TexBaseFormat::RGBA, rgba, f);
    for (int c = 0; c < 3; ++c) CHECK(r.out[c] == rgba[c] * rgba[3] + f[c] * (1.0f - rgba[3]));
    CHECK(r.out[3] == f[3]);
    r = run(TexEnvMode::Decal, TexBaseFormat::Luminance, lum, f);
    for (int c = 0; c < 4; ++c) CHECK(r.out[c] == f[c]);

    // BLEND: C = Cf (1 - Ct) + Cc Ct; A = Af At, INTENSITY: A = Af (1 - It) + Ac It.
    r = run(TexEnvMode::Blend, TexBaseFormat::RGBA, rgba, f);
    for (int c = 0; c < 3; ++c) CHECK(r.out[c] == cc[c] * rgba[c] + f[c] * (1.0f - rgba[c]));
    CHECK(r.out[3] == rgba[3] * f[3]);
    r = run(TexEnvMode::Blend, TexBaseFormat::Intensity, inten, f);
    CHECK(r.out[3] == cc[3] * inten[3] + f[3] * (1.0f - inten[3]));
    r = run(TexEnvMode::Blend, TexBaseFormat::Alpha, alpha, f);
    CHECK(r.out[0] == f[0]);
    CHECK(r.out[3] == alpha[3] * f[3]);
    r = run(TexEnvMode::Blend, TexBaseFormat::Luminance, lum, f);
    CHECK(r.out[1] == cc[1] * lum[1] + f[1] * (1.0f - lum[1]));
    CHECK(r.out[3] == f[3]);

    // ADD: C = Cf + Ct clamped; A = Af At, INTENSITY: A = Af + It clamped.
    r = run(TexEnvMode::Add, TexBaseFormat::RGBA, rgba, f);
    CHECK(r.out[0] == rgba[0] + f[0]);
    CHECK(r.out[2] == 1.0f);  // 0.6 + 0.4 saturates
    CHECK(r.out[3] == rgba[3] * f[3]);
    r = run(TexEnvMode::Add, TexBaseFormat::Intensity, inten, f);
    CHECK(r.out[3] == 1.0f);  // 0.9 + 0.3 saturates
    r = run(TexEnvMode::Add, TexBaseFormat::Alpha, alpha, f);
    CHECK(r.out[0] == f[0]);
    CHECK(r.out[3] == alpha[3] * f[3]);
}

TEST_CASE("texenv: COMBINE functions, operands, scales, crossbar") {
    TexEnvState env;
    env.mode = TexEnvMode::Combine;
    env.combine_rgb = CombineFunc::AddSigned;
    env.combine_alpha = CombineFunc::Subtract;
    env.source_rgb = {CombineSource::Texture, CombineSource::PrimaryColor, CombineSource::Constant};
    env.source_alpha = {CombineSource::Texture, CombineSource::Texture1, CombineSource::Constant};
    env.rgb_scale = 2.0f;
    const float tex[4] = {0.75f, 0.25f, 0.5f, 0.5f}, prim[4] = {0.5f, 0.5f, 0.125f, 1.0f};
    const float unit1[4] = {0, 0, 0, 0.25f};
    const float* units[4] = {nullptr, unit1, nullptr, nullptr};
    float out[4];
    apply_combine(derive_combine(env, TexBaseFormat::RGBA), tex, prim, prim, units, out);
    CHECK(out[0] == 1.0f);   // (0.75 - 0.5 + 0.5) * 2 = 1.5, saturated
    CHECK(out[1] == 0.5f);   // (0.25 - 0.5 + 0.5) * 2
    CHECK(out[2] == 0.25f);  // (0.5 - 0.5 + 0.125) * 2
    CHECK(out[3] == 0.25f);  // 0.5 - 0.25 (GL_TEXTURE1's alpha)
    // ONE_MINUS_SRC_COLOR on the first ADD_SIGNED argument: (0.5 - x) + y.
    env.operand_rgb[0] = CombineOperand::OneMinusSrcColor;
    env.rgb_scale = 1.0f;
    apply_combine(derive_combine(env, TexBaseFormat::RGBA), tex, prim, prim, units, out);
    CHECK(out[0] == (0.5f - 0.75f) + 0.5f);
    // DOT3_RGBA: 4 * sum((a - 0.5)(b - 0.5)) into all four channels, saturated.
    env.operand_rgb[0] = CombineOperand::SrcColor;
    env.combine_rgb = CombineFunc::Dot3Rgba;
    apply_combine(derive_combine(env, TexBaseFormat::RGBA), tex, prim, prim, units, out);
    const float d = (0.5f * 0.0f + -0.5f * 0.0f) + 0.0f * -0.75f;
    CHECK(out[0] == d);
    CHECK(out[3] == d);
    // INTERPOLATE with ONE_MINUS_SRC_ALPHA weight.
    env.combine_rgb = CombineFunc::Interpolate;
    env.operand_rgb[2] = CombineOperand::OneMinusSrcAlpha;
    env.source_rgb[2] = CombineSource::Texture;
    apply_combine(derive_combine(env, TexBaseFormat::RGBA), tex, prim, prim, units, out);
    CHECK(out[0] == 0.75f * 0.5f + 0.5f * (1.0f - 0.5f));
}
