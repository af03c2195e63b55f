// Texture sampling (fragment/texture_sample.cpp) against the rules of llvmpipe (rules section 5):
// texel addressing for every wrap mode at and beyond the edges, 8-bit LINEAR weights and lerps,
// LOD and level choice, completeness.
#include <doctest/doctest.h>

#include "fragment/texture_sample.hpp"

using namespace fixpipe;
using namespace fixpipe::texsample;

TEST_CASE("texture addressing: NEAREST fixed-point path, REPEAT and CLAMP_TO_EDGE") {
    // Power of two REPEAT: floor(s * W) & (W - 1).
    CHECK(nearest_fixed(0.0f, 8, TexWrap::Repeat) == 0);
    CHECK(nearest_fixed(0.999f, 8, TexWrap::Repeat) == 7);
    CHECK(nearest_fixed(1.0f, 8, TexWrap::Repeat) == 0);
    CHECK(nearest_fixed(-0.01f, 8, TexWrap::Repeat) == 7);
    CHECK(nearest_fixed(-1.0f, 8, TexWrap::Repeat) == 0);
    CHECK(nearest_fixed(2.5f, 8, TexWrap::Repeat) == 4);
    // Non-power of two REPEAT: trunc(min(fract(s), 0.99999994) * W).
    CHECK(nearest_fixed(1.0f, 5, TexWrap::Repeat) == 0);
    CHECK(nearest_fixed(-0.1f, 5, TexWrap::Repeat) == 4);
    CHECK(nearest_fixed(0.99999f, 5, TexWrap::Repeat) == 4);
    // CLAMP_TO_EDGE at and beyond the edges.
    CHECK(nearest_fixed(-3.0f, 8, TexWrap::ClampToEdge) == 0);
    CHECK(nearest_fixed(1.0f, 8, TexWrap::ClampToEdge) == 7);
    CHECK(nearest_fixed(7.0f, 8, TexWrap::ClampToEdge) == 7);
    CHECK(nearest_fixed(0.5f, 8, TexWrap::ClampToEdge) == 4);
}

TEST_CASE("texture addressing: NEAREST float path, CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT") {
    CHECK(nearest_float(-0.5f, 8, TexWrap::Clamp) == 0);
    CHECK(nearest_float(1.5f, 8, TexWrap::Clamp) == 7);
    // CLAMP_TO_BORDER: indices outside [0, W-1] select the border colour.
    CHECK(nearest_float(-0.01f, 8, TexWrap::ClampToBorder) == -1);
    CHECK(nearest_float(1.0f, 8, TexWrap::ClampToBorder) == 8);
    CHECK(nearest_float(0.999f, 8, TexWrap::ClampToBorder) == 7);
    // MIRRORED_REPEAT: [1, 2) runs backwards, [-1, 0) too.
    CHECK(nearest_float(0.1f, 8, TexWrap::MirroredRepeat) == 0);
    CHECK(nearest_float(1.1f, 8, TexWrap::MirroredRepeat) == 7);
    CHECK(nearest_float(1.9f, 8, TexWrap::MirroredRepeat) == 0);
    CHECK(nearest_float(-0.1f, 8, TexWrap::MirroredRepeat) == 0);
    CHECK(nearest_float(-0.9f, 8, TexWrap::MirroredRepeat) == 7);
    CHECK(nearest_float(2.3f, 8, TexWrap::MirroredRepeat) == 2);
}

TEST_CASE("texture addressing: LINEAR fixed-point weights") {
    int i0, i1, w;
    // S = round_half_even(s * W * 256) - 128; i0 = S >> 8; w = S & 255.
    linear_fixed(0.5f / 8.0f, 8, TexWrap::Repeat, i0, i1, w);  // texel centre of texel 0
    CHECK(i0 == 0);
    CHECK(i1 == 1);
    CHECK(w == 0);
    linear_fixed(1.0f / 8.0f, 8, TexWrap::Repeat, i0, i1, w);  // between texels 0 and 1
    CHECK(i0 == 0);
    CHECK(w == 128);
    linear_fixed(0.0f, 8, TexWrap::Repeat, i0, i1, w);  // edge: texel 7 and texel 0, half each
    CHECK(i0 == 7);
    CHECK(i1 == 0);
    CHECK(w == 128);
    linear_fixed(0.0f, 8, TexWrap::ClampToEdge, i0, i1, w);
    CHECK(i0 == 0);
    CHECK(i1 == 0);
    linear_fixed(1.0f, 8, TexWrap::ClampToEdge, i0, i1, w);
    CHECK(i0 == 7);
    CHECK(i1 == 7);
    // 1/3 of a texel past the centre of texel 2: round(2.8333 * 256) = 725; 725 - 128 = 597 = 2*256 + 85.
    linear_fixed((2.5f + 1.0f / 3.0f) / 8.0f, 8, TexWrap::Repeat, i0, i1, w);
    CHECK(i0 == 2);
    CHECK(w == 85);
    // Non-power-of-two REPEAT wraps the second texel to 0 at the end.
    linear_fixed(0.99f, 5, TexWrap::Repeat, i0, i1, w);
    CHECK(i0 == 4);
    CHECK(i1 == 0);
}

TEST_CASE("texture addressing: LINEAR float path uses the border beyond CLAMP's edges") {
    int i0, i1;
    float w;
    linear_float(0.0f, 8, TexWrap::Clamp, i0, i1, w);  // half border, half texel 0
    CHECK(i0 == -1);
    CHECK(i1 == 0);
    CHECK(w == 0.5f);
    linear_float(1.0f, 8, TexWrap::Clamp, i0, i1, w);
    CHECK(i0 == 7);
    CHECK(i1 == 8);
    CHECK(w == 0.5f);
    linear_float(5.0f, 8, TexWrap::ClampToBorder, i0, i1, w);  // far outside: clamped to [-1, W]
    CHECK(i0 == 8);
    linear_float(-5.0f, 8, TexWrap::ClampToBorder, i0, i1, w);
    CHECK(i0 == -1);
    CHECK(i1 == 0);
    CHECK(w == 0.0f);
    linear_float(0.0f, 8, TexWrap::MirroredRepeat, i0, i1, w);
    CHECK(i0 == 0);
    CHECK(i1 == 0);
}

TEST_CASE("8-bit lerp: weight 255 is not 1.0, rounding +128") {
    CHECK(lerp8(0, 255, 255) == 254);
    CHECK(lerp8(0, 255, 128) == 128);
    CHECK(lerp8(255, 0, 128) == 128);
    CHECK(lerp8(10, 20, 0) == 10);
    CHECK(lerp8(200, 100, 1) == 200);  // (1 * -100 + 128) >> 8 = 0
    CHECK(lerp8(200, 100, 2) == 199);  // (2 * -100 + 128) >> 8 = -1
}

TEST_CASE("LOD: fast_log2 and level choice per mipmap filter") {
    CHECK(fast_log2(4.0f) == 2.0f);
    CHECK(fast_log2(3.0f) == 1.5f);  // piecewise linear: (1 - 1) + 1.5
    CHECK(fast_log2(1.0f) == 0.0f);
    std::vector<std::uint8_t> texels(64 * 64 * 4, 0);
    TextureObject tex;
    for (int l = 0; l < 7; ++l) {
        tex.levels[l].width = tex.levels[l].height = 64 >> l;
        tex.levels[l].texels = texels;
    }
    tex.params.min_filter = TexFilter::NearestMipmapNearest;
    int first = -1, last = -1;
    REQUIRE(texture_complete(tex, first, last));
    CHECK(first == 0);
    CHECK(last == 6);
    SamplerState s = make_sampler(tex, first, last, 0.0f);
    // NEAREST_MIPMAP_*: level = (exponent(rho^2) + 1) >> 1 = round(log2 rho).
    CHECK(select_lod(s, 16.0f).level0 == 2);        // rho = 4
    CHECK(select_lod(s, 7.9f).level0 == 1);         // exponent 2 -> 1
    CHECK(select_lod(s, 8.0f).level0 == 2);         // exponent 3 -> 2
    CHECK(select_lod(s, 1.0e12f).level0 == 6);      // clamped to the last level
    CHECK(select_lod(s, 0.5f).minify == false);
    CHECK(select_lod(s, 2.0f).minify == true);
    // LINEAR_MIPMAP_LINEAR: lambda = 0.5 * fast_log2(rho^2), weight trunc(frac * 256).
    tex.params.min_filter = TexFilter::LinearMipmapLinear;
    s = make_sampler(tex, first, last, 0.0f);
    QuadLod q = select_lod(s, 3.0f);  // lambda 0.75
    CHECK(q.level0 == 0);
    CHECK(q.level1 == 1);
    CHECK(q.weight8 == 192);
    q = select_lod(s, 0.25f);  // lambda < 0: first level, weight zeroed
    CHECK(q.level0 == 0);
    CHECK(q.weight8 == 0);
    q = select_lod(s, 1.0e12f);  // beyond the last level: last level, weight zeroed
    CHECK(q.level0 == 6);
    CHECK(q.level1 == 6);
    CHECK(q.weight8 == 0);
    // The LOD bias is rounded to 1/256 steps, as Mesa's state tracker does.
    s = make_sampler(tex, first, last, 1.3f);
    CHECK(s.lod_bias == 333.0f / 256.0f);
    CHECK(s.bias_nonzero);
}

TEST_CASE("completeness: missing or mis-sized levels, base above max") {
    TextureObject tex;
    int first = -1, last = -1;
    CHECK_FALSE(texture_complete(tex, first, last));  // no image
    tex.levels[0].width = 8;
    tex.levels[0].height = 4;
    tex.levels[0].texels.assign(8 * 4 * 4, 0);
    CHECK_FALSE(texture_complete(tex, first, last));  // default min filter needs mipmaps
    tex.params.min_filter = TexFilter::Linear;
    CHECK(texture_complete(tex, first, last));
    CHECK(last == 0);
    tex.params.min_filter = TexFilter::LinearMipmapNearest;
    tex.levels[1].width = 4;
    tex.levels[1].height = 2;
    tex.levels[2].width = 2;
    tex.levels[2].height = 1;
    CHECK_FALSE(texture_complete(tex, first, last));  // 1x1 missing
    tex.levels[3].width = 1;
    tex.levels[3].height = 1;
    CHECK(texture_complete(tex, first, last));
    CHECK(last == 3);
    tex.params.max_level = 1;  // levels beyond MAX_LEVEL are not needed
    tex.levels[3].width = 0;
    CHECK(texture_complete(tex, first, last));
    CHECK(last == 1);
    tex.params.base_level = 2;
    CHECK_FALSE(texture_complete(tex, first, last));  // base > max
}

TEST_CASE("sampling: NEAREST and LINEAR texel values, border colour rebased") {
    // 2x1 RGBA texture: black and white.
    std::vector<std::uint8_t> texels = {0, 0, 0, 255, 255, 255, 255, 255};
    TextureObject tex;
    tex.levels[0].width = 2;
    tex.levels[0].height = 1;
    tex.levels[0].texels = texels;
    tex.params.min_filter = tex.params.mag_filter = TexFilter::Linear;
    tex.params.wrap_s = tex.params.wrap_t = TexWrap::ClampToEdge;
    int first = -1, last = -1;
    REQUIRE(texture_complete(tex, first, last));
    SamplerState s = make_sampler(tex, first, last, 0.0f);
    float out[4];
    sample_texture(s, 0.5f, 0.5f, QuadLod{}, out);  // exactly between the texels: weight 128
    CHECK(out[0] == 128.0f * static_cast<float>(1.0 / 255.0));
    tex.params.mag_filter = tex.params.min_filter = TexFilter::Nearest;
    s = make_sampler(tex, first, last, 0.0f);
    sample_texture(s, 0.74f, 0.5f, QuadLod{}, out);
    CHECK(out[0] == 1.0f);
    // CLAMP_TO_BORDER on a LUMINANCE texture: the border's red is its luminance, alpha 1.
    tex.levels[0].base = TexBaseFormat::Luminance;
    tex.params.wrap_s = TexWrap::ClampToBorder;
    tex.params.border_color = {0.25f, 0.5f, 0.75f, 0.0f};
    s = make_sampler(tex, first, last, 0.0f);
    CHECK(!s.fixed_point);
    sample_texture(s, -0.5f, 0.5f, QuadLod{}, out);
    CHECK(out[0] == 0.25f);
    CHECK(out[1] == 0.25f);
    CHECK(out[3] == 1.0f);
}
