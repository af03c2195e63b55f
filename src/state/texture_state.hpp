// Texturing state (GL 1.5 sections 3.8 and 2.11.4, ARB_texture_env_combine): texture objects with
// their images and parameters, and the per-unit state (enables, bindings, environment, texgen).
// Everything is typed; the API layer (src/api/gl_texture*.cpp) decodes the GL enums.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "state/limits.hpp"

namespace fixpipe {

inline constexpr int kMaxTextureLevels = 15;  // 16384 = 2^14: levels 0..14

enum class TextureTarget : std::uint8_t { Tex1D, Tex2D };
enum class TexWrap : std::uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };
enum class TexFilter : std::uint8_t {
    Nearest, Linear, NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear
};
// The base internal formats of GL 1.5 table 3.15 that fixpipe stores.
enum class TexBaseFormat : std::uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, RGB, RGBA };

inline bool is_mipmap_filter(TexFilter f) { return f >= TexFilter::NearestMipmapNearest; }

// One mipmap level. Texels are always stored as RGBA8, already "rebased" to the base format the
// way a sampler returns them: LUMINANCE (L, L, L, 255), ALPHA (0, 0, 0, A), INTENSITY (I, I, I, I),
// LUMINANCE_ALPHA (L, L, L, A), RGB (R, G, B, 255). Row 0 is t = 0 (the first row of the upload).
struct TextureImage {
    int width = 0, height = 0;  // the border (if any) is stripped at upload, as Mesa does
    GLint internal_format = 1;  // as the application requested it (queries return it)
    TexBaseFormat base = TexBaseFormat::RGBA;
    std::vector<std::uint8_t> texels;
    bool defined() const { return width > 0 && height > 0; }
    const std::uint8_t* texel(int i, int j) const { return texels.data() + (static_cast<std::size_t>(j) * width + i) * 4; }
};

struct TextureParams {
    TexWrap wrap_s = TexWrap::Repeat, wrap_t = TexWrap::Repeat, wrap_r = TexWrap::Repeat;
    TexFilter min_filter = TexFilter::NearestMipmapLinear;
    TexFilter mag_filter = TexFilter::Linear;
    std::array<float, 4> border_color{0, 0, 0, 0};
    float min_lod = -1000.0f, max_lod = 1000.0f, lod_bias = 0.0f;
    int base_level = 0, max_level = 1000;
    bool generate_mipmap = false;
    float priority = 1.0f;
};

struct TextureObject {
    GLuint name = 0;
    TextureTarget target = TextureTarget::Tex2D;
    bool has_target = false;  // a name gets its target at its first glBindTexture
    TextureParams params;
    std::array<TextureImage, kMaxTextureLevels> levels;
};

enum class TexEnvMode : std::uint8_t { Modulate, Replace, Decal, Blend, Add, Combine };
enum class CombineFunc : std::uint8_t { Replace, Modulate, Add, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba };
// Texture0..3: ARB_texture_env_crossbar (core in GL 1.4).
enum class CombineSource : std::uint8_t { Texture, Constant, PrimaryColor, Previous, Texture0, Texture1, Texture2, Texture3 };
enum class CombineOperand : std::uint8_t { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };

struct TexEnvState {
    TexEnvMode mode = TexEnvMode::Modulate;
    std::array<float, 4> color{0, 0, 0, 0};
    CombineFunc combine_rgb = CombineFunc::Modulate, combine_alpha = CombineFunc::Modulate;
    std::array<CombineSource, 3> source_rgb{CombineSource::Texture, CombineSource::Previous, CombineSource::Constant};
    std::array<CombineSource, 3> source_alpha{CombineSource::Texture, CombineSource::Previous, CombineSource::Constant};
    std::array<CombineOperand, 3> operand_rgb{CombineOperand::SrcColor, CombineOperand::SrcColor, CombineOperand::SrcAlpha};
    std::array<CombineOperand, 3> operand_alpha{CombineOperand::SrcAlpha, CombineOperand::SrcAlpha, CombineOperand::SrcAlpha};
    float rgb_scale = 1.0f, alpha_scale = 1.0f;
    float lod_bias = 0.0f;  // GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS
};

enum class TexGenMode : std::uint8_t { ObjectLinear, EyeLinear, SphereMap, NormalMap, ReflectionMap };

struct TexGenCoord {
    bool enabled = false;
    TexGenMode mode = TexGenMode::EyeLinear;
    std::array<float, 4> object_plane{0, 0, 0, 0};
    std::array<float, 4> eye_plane{0, 0, 0, 0};  // already multiplied by the inverse modelview
};

struct TextureUnitState {
    bool enabled_1d = false, enabled_2d = false;
    GLuint bound_1d = 0, bound_2d = 0;
    TexEnvState env;
    std::array<TexGenCoord, 4> gen;  // S, T, R, Q
    TextureUnitState() {
        gen[0].object_plane = gen[0].eye_plane = {1, 0, 0, 0};
        gen[1].object_plane = gen[1].eye_plane = {0, 1, 0, 0};
    }
};

struct TextureState {
    std::array<TextureUnitState, limits::kTextureUnits> unit;
    int client_active = 0;
    TextureObject default_1d, default_2d;  // object 0 of each target
    TextureObject proxy_1d, proxy_2d;      // GL_PROXY_TEXTURE_1D/2D: sizes only
    std::unordered_map<GLuint, std::unique_ptr<TextureObject>> objects;
    GLuint next_name = 1;

    TextureState() {
        default_1d.target = TextureTarget::Tex1D;
        default_1d.has_target = true;
        default_2d.has_target = true;
        proxy_1d.target = TextureTarget::Tex1D;
    }
    TextureObject* find(GLuint name) {
        auto it = objects.find(name);
        return it == objects.end() ? nullptr : it->second.get();
    }
    const TextureObject* find(GLuint name) const {
        auto it = objects.find(name);
        return it == objects.end() ? nullptr : it->second.get();
    }
    // The object bound to `target` of unit u (the default object when 0 is bound).
    TextureObject& bound(int u, TextureTarget target) {
        const GLuint n = target == TextureTarget::Tex1D ? unit[u].bound_1d : unit[u].bound_2d;
        if (n != 0)
            if (TextureObject* o = find(n)) return *o;
        return target == TextureTarget::Tex1D ? default_1d : default_2d;
    }
    const TextureObject& bound(int u, TextureTarget target) const {
        return const_cast<TextureState*>(this)->bound(u, target);
    }
};

// Completeness (GL 1.5 section 3.8.10) and the levels a complete texture samples: the range
// [first, last] of absolute level numbers. Returns false when the texture is incomplete for its
// current filters (the unit then acts as if texturing were disabled).
inline bool texture_complete(const TextureObject& tex, int& first, int& last) {
    const TextureParams& p = tex.params;
    const int base = p.base_level;
    if (base < 0 || base >= kMaxTextureLevels || base > p.max_level) return false;
    const TextureImage& b = tex.levels[base];
    if (!b.defined()) return false;
    first = last = base;
    if (!is_mipmap_filter(p.min_filter)) return true;
    int size = b.width > b.height ? b.width : b.height, log2 = 0;
    while (size > 1) { size >>= 1; ++log2; }
    int top = base + log2;
    if (top > p.max_level) top = p.max_level;
    if (top >= kMaxTextureLevels) top = kMaxTextureLevels - 1;
    for (int l = base + 1; l <= top; ++l) {
        const TextureImage& im = tex.levels[l];
        const int w = (b.width >> (l - base)) > 0 ? (b.width >> (l - base)) : 1;
        const int h = (b.height >> (l - base)) > 0 ? (b.height >> (l - base)) : 1;
        if (im.width != w || im.height != h || im.base != b.base) return false;
    }
    last = top;
    return true;
}

}  // namespace fixpipe
