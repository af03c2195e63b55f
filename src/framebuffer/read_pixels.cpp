#include "framebuffer/read_pixels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace fixpipe {

int components(PixelFormat f) {
    switch (f) {
        case PixelFormat::RGB: case PixelFormat::BGR: return 3;
        case PixelFormat::RGBA: case PixelFormat::BGRA: return 4;
        case PixelFormat::LuminanceAlpha: return 2;
        default: return 1;
    }
}

int type_size(PixelType t) {
    switch (t) {
        case PixelType::UnsignedByte: case PixelType::Byte: return 1;
        case PixelType::UnsignedShort: case PixelType::Short: return 2;
        default: return 4;
    }
}

std::size_t packed_row_stride(const PackLayout& p, int width, PixelFormat f, PixelType t) {
    const std::size_t s = type_size(t);
    const std::size_t l = p.row_length > 0 ? p.row_length : width;
    const std::size_t bytes = s * components(f) * l;
    const std::size_t a = p.alignment;
    if (s >= a) return bytes;
    return (bytes + a - 1) / a * a;
}

namespace {

// Store one component given as float in [0, 1] (colours) or the depth fraction.
void store(std::uint8_t* dst, PixelType t, float v) {
    const float c = std::clamp(v, 0.0f, 1.0f);
    switch (t) {
        case PixelType::UnsignedByte: *dst = float_to_ubyte(c); return;
        case PixelType::Byte: { auto b = static_cast<std::int8_t>(std::lrint(c * 127.0f)); std::memcpy(dst, &b, 1); return; }
        case PixelType::UnsignedShort: { auto u = static_cast<std::uint16_t>(std::lrint(c * 65535.0f)); std::memcpy(dst, &u, 2); return; }
        case PixelType::Short: { auto s = static_cast<std::int16_t>(std::lrint(c * 32767.0f)); std::memcpy(dst, &s, 2); return; }
        case PixelType::UnsignedInt: { auto u = static_cast<std::uint32_t>(std::llrint(static_cast<double>(c) * 4294967295.0)); std::memcpy(dst, &u, 4); return; }
        case PixelType::Int: { auto i = static_cast<std::int32_t>(std::llrint(static_cast<double>(c) * 2147483647.0)); std::memcpy(dst, &i, 4); return; }
        case PixelType::Float: std::memcpy(dst, &v, 4); return;
    }
}

// Depth values to integer types replicate the stored bits into the wider type (Mesa:
// (d << 8) | (d >> 16) for 24 bits into 32), or keep the top bits of a narrower one; float and
// signed types use the fraction d / (2^n - 1).
void store_depth(std::uint8_t* dst, PixelType t, const DepthBuffer& db, std::uint32_t d) {
    const bool z16 = db.format == DepthFormat::Z16;
    const std::uint32_t d32 = z16 ? (d << 16) | d : (d << 8) | (d >> 16);
    switch (t) {
        case PixelType::UnsignedInt: std::memcpy(dst, &d32, 4); return;
        case PixelType::UnsignedShort: { const auto v = static_cast<std::uint16_t>(d32 >> 16); std::memcpy(dst, &v, 2); return; }
        case PixelType::UnsignedByte: *dst = static_cast<std::uint8_t>(d32 >> 24); return;
        default: store(dst, t, static_cast<float>(static_cast<double>(d) / db.max_value())); return;
    }
}

}  // namespace

void read_pixels(const Framebuffer& fb, int x, int y, int width, int height, PixelFormat f, PixelType t,
                 const PackLayout& pack, void* data) {
    const ColorBuffer& cb = fb.color;
    const int fb_w = fb.width(), fb_h = fb.height();
    const int n = components(f), s = type_size(t);
    const std::size_t stride = packed_row_stride(pack, width, f, t);
    auto* base = static_cast<std::uint8_t*>(data) + pack.skip_rows * stride +
                 static_cast<std::size_t>(pack.skip_pixels) * n * s;
    for (int j = 0; j < height; ++j) {
        const long long gy = static_cast<long long>(y) + j;
        if (gy < 0 || gy >= fb_h) continue;
        const int row = fb_h - 1 - static_cast<int>(gy);  // top-down storage row
        std::uint8_t* out_row = base + j * stride;
        for (int i = 0; i < width; ++i) {
            const long long gx = static_cast<long long>(x) + i;
            if (gx < 0 || gx >= fb_w) continue;
            std::uint8_t* out = out_row + static_cast<std::size_t>(i) * n * s;
            if (f == PixelFormat::DepthComponent) {
                store_depth(out, t, fb.depth, fb.depth.get(static_cast<int>(gx), row));
                continue;
            }
            const std::uint8_t* p = cb.address(static_cast<int>(gx), row);
            std::uint8_t rgba8[4];
            for (int c = 0; c < 4; ++c) rgba8[c] = cb.offset[c] >= 0 ? p[cb.offset[c]] : 255;
            auto put = [&](int slot, int channel) {
                if (t == PixelType::UnsignedByte) out[slot] = rgba8[channel];
                else store(out + slot * s, t, ubyte_to_float(rgba8[channel]));
            };
            switch (f) {
                case PixelFormat::Red: put(0, 0); break;
                case PixelFormat::Green: put(0, 1); break;
                case PixelFormat::Blue: put(0, 2); break;
                case PixelFormat::Alpha: put(0, 3); break;
                case PixelFormat::RGB: put(0, 0); put(1, 1); put(2, 2); break;
                case PixelFormat::RGBA: put(0, 0); put(1, 1); put(2, 2); put(3, 3); break;
                case PixelFormat::BGR: put(0, 2); put(1, 1); put(2, 0); break;
                case PixelFormat::BGRA: put(0, 2); put(1, 1); put(2, 0); put(3, 3); break;
                case PixelFormat::Luminance:
                case PixelFormat::LuminanceAlpha: {
                    // GL: L = R + G + B, clamped to [0, 1].
                    const float l = ubyte_to_float(rgba8[0]) + ubyte_to_float(rgba8[1]) + ubyte_to_float(rgba8[2]);
                    store(out, t, std::min(l, 1.0f));
                    if (f == PixelFormat::LuminanceAlpha) put(1, 3);
                    break;
                }
                case PixelFormat::DepthComponent: break;
            }
        }
    }
}

}  // namespace fixpipe
