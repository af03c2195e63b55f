// Texture pixel transfer. Conversions of source components to 8-bit unsigned normalized values are
// the ones Mesa's texture store uses (so uploads give the same texels):
//   UNSIGNED_BYTE x; BYTE x < 0 ? 0 : (x << 1) | (x >> 6);
//   UNSIGNED_SHORT (x * 255 + 32767) / 65535; SHORT x < 0 ? 0 : (x * 255 + 16383) / 32767;
//   UNSIGNED_INT (x * 255 + 2^31 - 1) / (2^32 - 1); INT x < 0 ? 0 : (x * 255 + 2^30 - 1) / (2^31 - 1);
//   FLOAT clamp to [0, 1], round half to even of x * 255;
//   packed fields of n < 8 bits: bit replication to 8 bits; 10-bit fields via float x / 1023.
#include "api/gl_texture_pixels.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fixpipe::api {

namespace {

int format_components(GLenum format) {
    switch (format) {
        case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: return 1;
        case GL_LUMINANCE_ALPHA: return 2;
        case GL_RGB: case GL_BGR: return 3;
        case GL_RGBA: case GL_BGRA: return 4;
        default: return 0;
    }
}

bool is_packed(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
        case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
        case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8:
        case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
            return true;
        default: return false;
    }
}

int type_size(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
        case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
        case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
        case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
        case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
        case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
        default: return 0;
    }
}

// Field layout of a packed type: for component k (in the format's order), its shift and bit count.
struct PackedLayout { int count; int shift[4]; int bits[4]; };

PackedLayout packed_layout(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE_3_3_2: return {3, {5, 2, 0, 0}, {3, 3, 2, 0}};
        case GL_UNSIGNED_BYTE_2_3_3_REV: return {3, {0, 3, 6, 0}, {3, 3, 2, 0}};
        case GL_UNSIGNED_SHORT_5_6_5: return {3, {11, 5, 0, 0}, {5, 6, 5, 0}};
        case GL_UNSIGNED_SHORT_5_6_5_REV: return {3, {0, 5, 11, 0}, {5, 6, 5, 0}};
        case GL_UNSIGNED_SHORT_4_4_4_4: return {4, {12, 8, 4, 0}, {4, 4, 4, 4}};
        case GL_UNSIGNED_SHORT_4_4_4_4_REV: return {4, {0, 4, 8, 12}, {4, 4, 4, 4}};
        case GL_UNSIGNED_SHORT_5_5_5_1: return {4, {11, 6, 1, 0}, {5, 5, 5, 1}};
        case GL_UNSIGNED_SHORT_1_5_5_5_REV: return {4, {0, 5, 10, 15}, {5, 5, 5, 1}};
        case GL_UNSIGNED_INT_8_8_8_8: return {4, {24, 16, 8, 0}, {8, 8, 8, 8}};
        case GL_UNSIGNED_INT_8_8_8_8_REV: return {4, {0, 8, 16, 24}, {8, 8, 8, 8}};
        case GL_UNSIGNED_INT_10_10_10_2: return {4, {22, 12, 2, 0}, {10, 10, 10, 2}};
        case GL_UNSIGNED_INT_2_10_10_10_REV: return {4, {0, 10, 20, 30}, {10, 10, 10, 2}};
        default: return {0, {}, {}};
    }
}

// n-bit unsigned normalized field to 8 bits.
std::uint8_t field_to_ubyte(std::uint32_t x, int bits) {
    switch (bits) {
        case 1: return x ? 255 : 0;
        case 2: return static_cast<std::uint8_t>(x * 85);
        case 3: return static_cast<std::uint8_t>((x << 5) | (x << 2) | (x >> 1));
        case 4: return static_cast<std::uint8_t>((x << 4) | x);
        case 5: return static_cast<std::uint8_t>((x << 3) | (x >> 2));
        case 6: return static_cast<std::uint8_t>((x << 2) | (x >> 4));
        case 8: return static_cast<std::uint8_t>(x);
        case 10: {
            const float f = static_cast<float>(x) / 1023.0f;
            return static_cast<std::uint8_t>(std::nearbyint(f * 255.0f));
        }
        default: return 0;
    }
}

std::uint8_t float_to_unorm8(float f) {
    if (!(f > 0.0f)) return 0;
    if (f > 1.0f) return 255;
    return static_cast<std::uint8_t>(std::nearbyint(f * 255.0f));
}

template <class T>
T read_element(const std::uint8_t* p, bool swap) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

std::uint8_t component_to_ubyte(const std::uint8_t* p, GLenum type, bool swap) {
    switch (type) {
        case GL_UNSIGNED_BYTE: return *p;
        case GL_BYTE: {
            const int x = static_cast<std::int8_t>(*p);
            return x < 0 ? 0 : static_cast<std::uint8_t>((x << 1) | (x >> 6));
        }
        case GL_UNSIGNED_SHORT: {
            const std::uint32_t x = read_element<std::uint16_t>(p, swap);
            return static_cast<std::uint8_t>((x * 255u + 32767u) / 65535u);
        }
        case GL_SHORT: {
            const int x = read_element<std::int16_t>(p, swap);
            return x < 0 ? 0 : static_cast<std::uint8_t>((static_cast<std::uint32_t>(x) * 255u + 16383u) / 32767u);
        }
        case GL_UNSIGNED_INT: {
            const std::uint64_t x = read_element<std::uint32_t>(p, swap);
            return static_cast<std::uint8_t>((x * 255u + 2147483647u) / 4294967295u);
        }
        case GL_INT: {
            const std::int64_t x = read_element<std::int32_t>(p, swap);
            return x < 0 ? 0 : static_cast<std::uint8_t>((static_cast<std::uint64_t>(x) * 255u + 1073741823u) / 2147483647u);
        }
        case GL_FLOAT: return float_to_unorm8(read_element<float>(p, swap));
        default: return 0;
    }
}

// Where each of the format's components goes in RGBA (-1: luminance, to R, G and B).
void component_targets(GLenum format, int target[4]) {
    switch (format) {
        case GL_RED: target[0] = 0; break;
        case GL_GREEN: target[0] = 1; break;
        case GL_BLUE: target[0] = 2; break;
        case GL_ALPHA: target[0] = 3; break;
        case GL_LUMINANCE: target[0] = -1; break;
        case GL_LUMINANCE_ALPHA: target[0] = -1; target[1] = 3; break;
        case GL_RGB: target[0] = 0; target[1] = 1; target[2] = 2; break;
        case GL_BGR: target[0] = 2; target[1] = 1; target[2] = 0; break;
        case GL_RGBA: target[0] = 0; target[1] = 1; target[2] = 2; target[3] = 3; break;
        case GL_BGRA: target[0] = 2; target[1] = 1; target[2] = 0; target[3] = 3; break;
        default: break;
    }
}

// Bytes from one row to the next and from the image start to the first pixel (GL 1.5 section 3.6.4).
void image_layout(const PixelStoreState& ps, GLenum format, GLenum type, int w, std::size_t& row_stride,
                  std::size_t& start, std::size_t& group_bytes) {
    const int n = is_packed(type) ? 1 : format_components(format);
    const int s = type_size(type);
    const std::size_t l = ps.row_length > 0 ? static_cast<std::size_t>(ps.row_length) : static_cast<std::size_t>(w);
    const std::size_t a = static_cast<std::size_t>(ps.alignment);
    const std::size_t row_bytes = static_cast<std::size_t>(n) * s * l;
    row_stride = (static_cast<std::size_t>(s) >= a) ? row_bytes : ((row_bytes + a - 1) / a) * a;
    group_bytes = static_cast<std::size_t>(n) * s;
    start = static_cast<std::size_t>(ps.skip_rows) * row_stride + static_cast<std::size_t>(ps.skip_pixels) * group_bytes;
}

}  // namespace

GLenum check_format_type(GLenum format, GLenum type) {
    if (format_components(format) == 0) return GL_INVALID_ENUM;
    if (type_size(type) == 0) return GL_INVALID_ENUM;
    if (is_packed(type)) {
        const int need = packed_layout(type).count;
        if (need == 3 && format != GL_RGB) return GL_INVALID_OPERATION;
        if (need == 4 && format != GL_RGBA && format != GL_BGRA) return GL_INVALID_OPERATION;
    }
    return GL_NO_ERROR;
}

bool decode_internal_format(GLint f, TexBaseFormat& base) {
    switch (f) {
        case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
            base = TexBaseFormat::Luminance; return true;
        case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
        case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
            base = TexBaseFormat::LuminanceAlpha; return true;
        case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16:
            base = TexBaseFormat::Alpha; return true;
        case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
            base = TexBaseFormat::Intensity; return true;
        case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
        case GL_RGB16:
            base = TexBaseFormat::RGB; return true;
        case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
        case GL_RGBA12: case GL_RGBA16:
            base = TexBaseFormat::RGBA; return true;
        default: return false;
    }
}

void unpack_rgba8(const PixelStoreState& ps, GLenum format, GLenum type, int w, int h, const void* data,
                  std::vector<std::uint8_t>& rgba) {
    rgba.assign(static_cast<std::size_t>(w) * h * 4, 0);
    for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
    if (!data) return;
    std::size_t row_stride, start, group;
    image_layout(ps, format, type, w, row_stride, start, group);
    const auto* base = static_cast<const std::uint8_t*>(data) + start;
    int target[4] = {0, 0, 0, 0};
    component_targets(format, target);
    const int n = format_components(format);
    const int s = type_size(type);
    const bool packed = is_packed(type);
    const PackedLayout layout = packed_layout(type);
    for (int j = 0; j < h; ++j) {
        const std::uint8_t* row = base + static_cast<std::size_t>(j) * row_stride;
        for (int i = 0; i < w; ++i) {
            const std::uint8_t* p = row + static_cast<std::size_t>(i) * group;
            std::uint8_t* out = &rgba[(static_cast<std::size_t>(j) * w + i) * 4];
            for (int k = 0; k < n; ++k) {
                std::uint8_t v;
                if (packed) {
                    std::uint32_t word = s == 1 ? *p : s == 2 ? read_element<std::uint16_t>(p, ps.swap_bytes)
                                                               : read_element<std::uint32_t>(p, ps.swap_bytes);
                    const std::uint32_t field = (word >> layout.shift[k]) & ((1u << layout.bits[k]) - 1u);
                    v = field_to_ubyte(field, layout.bits[k]);
                } else {
                    v = component_to_ubyte(p + static_cast<std::size_t>(k) * s, type, ps.swap_bytes);
                }
                if (target[k] < 0) out[0] = out[1] = out[2] = v;
                else out[target[k]] = v;
            }
        }
    }
}

void rebase_rgba8(TexBaseFormat base, std::vector<std::uint8_t>& rgba) {
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
        std::uint8_t* p = &rgba[i];
        switch (base) {
            case TexBaseFormat::Alpha: p[0] = p[1] = p[2] = 0; break;
            case TexBaseFormat::Luminance: p[1] = p[2] = p[0]; p[3] = 255; break;
            case TexBaseFormat::LuminanceAlpha: p[1] = p[2] = p[0]; break;
            case TexBaseFormat::Intensity: p[1] = p[2] = p[3] = p[0]; break;
            case TexBaseFormat::RGB: p[3] = 255; break;
            case TexBaseFormat::RGBA: break;
        }
    }
}

namespace {

// 8-bit unsigned normalized to an n-bit field (n <= 10).
std::uint32_t ubyte_to_field(std::uint32_t x, int bits) {
    if (bits == 8) return x;
    const std::uint32_t max = (1u << bits) - 1u;
    if (bits < 8) return (x * max + 127u) / 255u;
    return (x << (bits - 8)) | (x >> (16 - bits));
}

template <class T>
void write_element(std::uint8_t* p, T v, bool swap) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    std::memcpy(p, b, sizeof(T));
}

void ubyte_to_component(std::uint8_t* p, std::uint32_t x, GLenum type, bool swap) {
    switch (type) {
        case GL_UNSIGNED_BYTE: *p = static_cast<std::uint8_t>(x); break;
        case GL_BYTE: *p = static_cast<std::uint8_t>((x * 127u + 127u) / 255u); break;
        case GL_UNSIGNED_SHORT: write_element<std::uint16_t>(p, static_cast<std::uint16_t>(x * 257u), swap); break;
        case GL_SHORT: write_element<std::int16_t>(p, static_cast<std::int16_t>((x << 7) | (x >> 1)), swap); break;
        case GL_UNSIGNED_INT: write_element<std::uint32_t>(p, x * 0x01010101u, swap); break;
        case GL_INT: write_element<std::int32_t>(p, static_cast<std::int32_t>((x << 23) | (x << 15) | (x << 7) | (x >> 1)), swap); break;
        case GL_FLOAT: write_element<float>(p, static_cast<float>(x) / 255.0f, swap); break;
        default: break;
    }
}

}  // namespace

void pack_rgba8(const PixelStoreState& ps, TexBaseFormat base, GLenum format, GLenum type, int w, int h,
                const std::uint8_t* texels, void* data) {
    std::size_t row_stride, start, group;
    image_layout(ps, format, type, w, row_stride, start, group);
    auto* out_base = static_cast<std::uint8_t*>(data) + start;
    const int n = format_components(format);
    const int s = type_size(type);
    const bool packed = is_packed(type);
    const PackedLayout layout = packed_layout(type);
    const bool rgb_base = base == TexBaseFormat::RGB || base == TexBaseFormat::RGBA;
    for (int j = 0; j < h; ++j) {
        std::uint8_t* row = out_base + static_cast<std::size_t>(j) * row_stride;
        for (int i = 0; i < w; ++i) {
            const std::uint8_t* t = texels + (static_cast<std::size_t>(j) * w + i) * 4;
            // GL 1.5 table 6.1: the texel as RGBA.
            std::uint32_t rgba[4] = {t[0], t[1], t[2], t[3]};
            if (!rgb_base) {
                rgba[1] = rgba[2] = 0;
                if (base == TexBaseFormat::Luminance || base == TexBaseFormat::Intensity) rgba[3] = 255;
                if (base == TexBaseFormat::Alpha) rgba[0] = 0;
            }
            std::uint32_t comp[4];
            const std::uint32_t lum = std::min<std::uint32_t>(255u, rgba[0] + rgba[1] + rgba[2]);
            switch (format) {
                case GL_RED: comp[0] = rgba[0]; break;
                case GL_GREEN: comp[0] = rgba[1]; break;
                case GL_BLUE: comp[0] = rgba[2]; break;
                case GL_ALPHA: comp[0] = rgba[3]; break;
                case GL_LUMINANCE: comp[0] = lum; break;
                case GL_LUMINANCE_ALPHA: comp[0] = lum; comp[1] = rgba[3]; break;
                case GL_RGB: comp[0] = rgba[0]; comp[1] = rgba[1]; comp[2] = rgba[2]; break;
                case GL_BGR: comp[0] = rgba[2]; comp[1] = rgba[1]; comp[2] = rgba[0]; break;
                case GL_RGBA: comp[0] = rgba[0]; comp[1] = rgba[1]; comp[2] = rgba[2]; comp[3] = rgba[3]; break;
                case GL_BGRA: comp[0] = rgba[2]; comp[1] = rgba[1]; comp[2] = rgba[0]; comp[3] = rgba[3]; break;
                default: return;
            }
            std::uint8_t* p = row + static_cast<std::size_t>(i) * group;
            if (packed) {
                std::uint32_t word = 0;
                for (int k = 0; k < layout.count; ++k) word |= ubyte_to_field(comp[k], layout.bits[k]) << layout.shift[k];
                if (s == 1) *p = static_cast<std::uint8_t>(word);
                else if (s == 2) write_element<std::uint16_t>(p, static_cast<std::uint16_t>(word), ps.swap_bytes);
                else write_element<std::uint32_t>(p, word, ps.swap_bytes);
            } else {
                for (int k = 0; k < n; ++k) ubyte_to_component(p + static_cast<std::size_t>(k) * s, comp[k], type, ps.swap_bytes);
            }
        }
    }
}

}  // namespace fixpipe::api
