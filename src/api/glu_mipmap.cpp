// GLU mipmapping (gluScaleImage, gluBuild1DMipmaps, gluBuild2DMipmaps), written against the public
// GL C API only and following SGI's GLU (Mesa's libGLU 9) so that textures built with it match:
//   - sizes: each dimension goes to the power of two nearest in SGI's sense (the largest power of
//     two <= n, one step up when the bit below the top bit is set, e.g. 48 -> 64, 37 -> 32);
//   - an image that is not that size is first scaled with an area-weighted box filter;
//   - each further level halves the previous one: integer types (a + b + c + d + 2) / 4 in
//     integers (a 1-pixel-wide image: (a + b) / 2), floats (a + b + c + d) / 4;
//   - level 0 of a power-of-two image is the caller's data as is (with the caller's unpack state);
//     the generated levels are uploaded tightly packed.
// 8-bit data is processed in its own components; other types are converted by uploading level 0
// and reading it back as 8-bit RGBA (so their halving happens on 8-bit values: a documented
// difference from SGI, which halves in the source type).
// The entry points can be renamed at compile time (FIXPIPE_GLU_ENTRY), as in glu.cpp.

#include <GL/gl.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#ifndef FIXPIPE_GLU_ENTRY
#define FIXPIPE_GLU_ENTRY(name) name
#endif

namespace {

int format_components(GLenum format) {
    switch (format) {
        case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN: case GL_BLUE:
        case GL_ALPHA: case GL_LUMINANCE: return 1;
        case GL_LUMINANCE_ALPHA: return 2;
        case GL_RGB: case GL_BGR: return 3;
        case GL_RGBA: case GL_BGRA: return 4;
        default: return 0;
    }
}

bool valid_type(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_INT: case GL_INT:
        case GL_FLOAT: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
        case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
        case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8:
        case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
            return true;
        default: return false;
    }
}

// GLU_INVALID_OPERATION when a packed type does not fit the format.
GLint check_packed(GLenum format, GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
        case GL_UNSIGNED_SHORT_5_6_5_REV:
            return format == GL_RGB ? 0 : GLU_INVALID_OPERATION;
        case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
        case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
        case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
            return (format == GL_RGBA || format == GL_BGRA) ? 0 : GLU_INVALID_OPERATION;
        default: return 0;
    }
}

GLint check_args(GLenum format, GLenum type) {
    if (format_components(format) == 0 || !valid_type(type) || format == GL_STENCIL_INDEX ||
        format == GL_DEPTH_COMPONENT || format == GL_COLOR_INDEX)
        return GLU_INVALID_ENUM;
    return check_packed(format, type);
}

// SGI's "nearest power": 2^p for the top bit p, 2^(p+1) when the next bit is also set.
int nearest_power(int v) {
    int p = 0;
    while ((v >> (p + 1)) > 0) ++p;
    if (p > 0 && ((v >> (p - 1)) & 1)) return 1 << (p + 1);
    return 1 << p;
}

struct UnpackState { GLint alignment, row_length, skip_rows, skip_pixels, swap_bytes; };

// The caller's unpack state; false when GL cannot report it (no current context, or inside
// glBegin/glEnd): GLU must not guess a row layout then, the values would be uninitialized (found
// by the gl_stream fuzzer, tests/fuzz/regressions/gl_stream/glu_mipmaps_unknown_unpack).
bool read_unpack(UnpackState& s) {
    s = UnpackState{0, 0, 0, 0, GL_FALSE};
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &s.alignment);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &s.row_length);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &s.skip_rows);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &s.skip_pixels);
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &s.swap_bytes);
    return s.alignment > 0;
}

void set_unpack(const UnpackState& s) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, s.alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, s.row_length);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, s.skip_rows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, s.skip_pixels);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, s.swap_bytes);
}

const UnpackState kTight{1, 0, 0, 0, GL_FALSE};

// Level 0 of the bound texture as tight 8-bit RGBA. The whole pack state is made tight for the
// read-back and restored after it (not only the alignment: the caller's GL_PACK_SKIP_PIXELS or
// ROW_LENGTH would move it past `out`; found by the gl_stream fuzzer,
// tests/fuzz/regressions/gl_stream/glu_mipmaps_1d_pack_skip).
void read_level0_rgba8(GLenum target, std::uint8_t* out) {
    GLint pack_alignment = 4, pack_row = 0, pack_skip_r = 0, pack_skip_p = 0, pack_swap = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack_alignment);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &pack_row);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &pack_skip_r);
    glGetIntegerv(GL_PACK_SKIP_PIXELS, &pack_skip_p);
    glGetIntegerv(GL_PACK_SWAP_BYTES, &pack_swap);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glGetTexImage(target, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    glPixelStorei(GL_PACK_ALIGNMENT, pack_alignment);
    glPixelStorei(GL_PACK_ROW_LENGTH, pack_row);
    glPixelStorei(GL_PACK_SKIP_ROWS, pack_skip_r);
    glPixelStorei(GL_PACK_SKIP_PIXELS, pack_skip_p);
    glPixelStorei(GL_PACK_SWAP_BYTES, pack_swap);
}

// True when level 0 of target now has the given size. glTexImage can fail (its error stays for
// glGetError) and leave an older, larger image, which glGetTexImage would then write into a buffer
// sized for this one (found by the gl_stream fuzzer,
// tests/fuzz/regressions/gl_stream/glu_mipmaps_failed_upload).
bool level0_is(GLenum target, GLint w, GLint h) {
    GLint tw = -1, th = -1;
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &tw);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_HEIGHT, &th);
    return tw == w && th == h;
}

// An 8-bit image of n components per pixel, tightly packed, rows bottom to top.
struct Image8 {
    int w = 0, h = 0, n = 0;
    std::vector<std::uint8_t> data;
    std::uint8_t at(int x, int y, int k) const { return data[(static_cast<std::size_t>(y) * w + x) * n + k]; }
};

// The caller's 8-bit image with the caller's unpack state.
Image8 read_ubyte_image(const UnpackState& ps, int w, int h, int n, const void* data) {
    Image8 im{w, h, n, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * n)};
    const std::size_t l = ps.row_length > 0 ? static_cast<std::size_t>(ps.row_length) : static_cast<std::size_t>(w);
    const std::size_t a = static_cast<std::size_t>(ps.alignment);
    const std::size_t row = ((l * n + a - 1) / a) * a;
    const auto* base = static_cast<const std::uint8_t*>(data) + static_cast<std::size_t>(ps.skip_rows) * row +
                       static_cast<std::size_t>(ps.skip_pixels) * n;
    for (int y = 0; y < h; ++y) std::memcpy(&im.data[static_cast<std::size_t>(y) * w * n], base + y * row, static_cast<std::size_t>(w) * n);
    return im;
}

// Next mipmap level: 2x2 box, (a + b + c + d + 2) / 4; a one-pixel-wide or -high image (a + b) / 2.
Image8 halve(const Image8& in) {
    Image8 out{std::max(1, in.w / 2), std::max(1, in.h / 2), in.n, {}};
    out.data.resize(static_cast<std::size_t>(out.w) * out.h * out.n);
    for (int y = 0; y < out.h; ++y)
        for (int x = 0; x < out.w; ++x)
            for (int k = 0; k < in.n; ++k) {
                int v;
                if (in.w == 1) v = (in.at(0, 2 * y, k) + in.at(0, 2 * y + 1, k)) / 2;
                else if (in.h == 1) v = (in.at(2 * x, 0, k) + in.at(2 * x + 1, 0, k)) / 2;
                else v = (in.at(2 * x, 2 * y, k) + in.at(2 * x + 1, 2 * y, k) + in.at(2 * x, 2 * y + 1, k) + in.at(2 * x + 1, 2 * y + 1, k) + 2) / 4;
                out.data[(static_cast<std::size_t>(y) * out.w + x) * out.n + k] = static_cast<std::uint8_t>(v);
            }
    return out;
}

// Box filter of [lo, lo + conv) along one axis, walked as SGI does: integer and fractional parts
// accumulated separately in float.
struct BoxAxis {
    int lo_int, hi_int;
    float lo_frac, hi_frac;
};

std::vector<BoxAxis> box_axis(int in, int out) {
    std::vector<BoxAxis> r(static_cast<std::size_t>(out));
    const float conv = static_cast<float>(in) / static_cast<float>(out);
    const int conv_int = static_cast<int>(std::floor(conv));
    const float conv_frac = conv - static_cast<float>(conv_int);
    int lo_int = 0, hi_int = conv_int;
    float lo_frac = 0.0f, hi_frac = conv_frac;
    for (int i = 0; i < out; ++i) {
        r[static_cast<std::size_t>(i)] = {lo_int, std::min(hi_int, in - 1), lo_frac, hi_frac};
        lo_int = hi_int;
        lo_frac = hi_frac;
        hi_int += conv_int;
        hi_frac += conv_frac;
        if (hi_frac > 1.0f) {
            hi_frac -= 1.0f;
            ++hi_int;
        }
    }
    return r;
}

// Area-weighted box scaling of an 8-bit image; each output is the weighted sum / area, truncated.
Image8 scale_ubyte(const Image8& in, int w, int h) {
    Image8 out{w, h, in.n, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * in.n)};
    const float area = (static_cast<float>(in.w) / static_cast<float>(w)) * (static_cast<float>(in.h) / static_cast<float>(h));
    const std::vector<BoxAxis> xs = box_axis(in.w, w), ys = box_axis(in.h, h);
    for (int i = 0; i < h; ++i) {
        const BoxAxis& by = ys[static_cast<std::size_t>(i)];
        for (int j = 0; j < w; ++j) {
            const BoxAxis& bx = xs[static_cast<std::size_t>(j)];
            float totals[4] = {0, 0, 0, 0};
            auto add = [&](int x, int y, float weight) {
                for (int k = 0; k < in.n; ++k) totals[k] += static_cast<float>(in.at(x, y, k)) * weight;
            };
            const bool multi_y = by.hi_int > by.lo_int, multi_x = bx.hi_int > bx.lo_int;
            if (multi_y && multi_x) {
                float yp = 1.0f - by.lo_frac;
                add(bx.lo_int, by.lo_int, yp * (1.0f - bx.lo_frac));
                for (int x = bx.lo_int + 1; x < bx.hi_int; ++x) add(x, by.lo_int, yp);
                add(bx.hi_int, by.lo_int, yp * bx.hi_frac);
                yp = by.hi_frac;
                add(bx.lo_int, by.hi_int, yp * (1.0f - bx.lo_frac));
                for (int x = bx.lo_int + 1; x < bx.hi_int; ++x) add(x, by.hi_int, yp);
                add(bx.hi_int, by.hi_int, yp * bx.hi_frac);
                for (int y = by.lo_int + 1; y < by.hi_int; ++y)
                    for (int k = 0; k < in.n; ++k)
                        totals[k] += static_cast<float>(in.at(bx.lo_int, y, k)) * (1.0f - bx.lo_frac) +
                                     static_cast<float>(in.at(bx.hi_int, y, k)) * bx.hi_frac;
            } else if (multi_y) {
                const float xp = bx.hi_frac - bx.lo_frac;
                add(bx.lo_int, by.lo_int, (1.0f - by.lo_frac) * xp);
                for (int y = by.lo_int + 1; y < by.hi_int; ++y) add(bx.lo_int, y, xp);
                add(bx.lo_int, by.hi_int, by.hi_frac * xp);
            } else if (multi_x) {
                const float yp = by.hi_frac - by.lo_frac;
                add(bx.lo_int, by.lo_int, (1.0f - bx.lo_frac) * yp);
                for (int x = bx.lo_int + 1; x < bx.hi_int; ++x) add(x, by.lo_int, yp);
                add(bx.hi_int, by.lo_int, bx.hi_frac * yp);
            } else {
                add(bx.lo_int, by.lo_int, (by.hi_frac - by.lo_frac) * (bx.hi_frac - bx.lo_frac));
            }
            for (int y = by.lo_int + 1; y < by.hi_int; ++y)
                for (int x = bx.lo_int + 1; x < bx.hi_int; ++x) add(x, y, 1.0f);
            for (int k = 0; k < in.n; ++k) {
                const float v = totals[k] / area;
                out.data[(static_cast<std::size_t>(i) * w + j) * in.n + k] =
                    static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f));
            }
        }
    }
    return out;
}

// SGI's generic scaler on 16-bit components: an exact 2:1 reduction averages 2x2 blocks
// ((a + b + c + d + 2) / 4); otherwise a box filter over [x - conv/2, x + conv/2) (a one-pixel box
// when enlarging) with wrap-around indexing, (total + 0.5) / area truncated.
std::vector<std::uint16_t> scale_ushort(const std::vector<std::uint16_t>& in, int wIn, int hIn, int n, int wOut, int hOut) {
    std::vector<std::uint16_t> out(static_cast<std::size_t>(wOut) * hOut * n);
    if (wIn == 2 * wOut && hIn == 2 * hOut) {
        for (int y = 0; y < hOut; ++y)
            for (int x = 0; x < wOut; ++x)
                for (int k = 0; k < n; ++k) {
                    auto at = [&](int xx, int yy) { return static_cast<int>(in[(static_cast<std::size_t>(yy) * wIn + xx) * n + k]); };
                    out[(static_cast<std::size_t>(y) * wOut + x) * n + k] =
                        static_cast<std::uint16_t>((at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1) + 2) / 4);
                }
    } else {
        const float convy = static_cast<float>(hIn) / static_cast<float>(hOut);
        const float convx = static_cast<float>(wIn) / static_cast<float>(wOut);
        const float halfx = convx / 2, halfy = convy / 2;
        for (int i = 0; i < hOut; ++i) {
            const float yc = convy * (static_cast<float>(i) + 0.5f);
            const float lowy = hIn > hOut ? yc - halfy : yc - 0.5f, highy = hIn > hOut ? yc + halfy : yc + 0.5f;
            for (int j = 0; j < wOut; ++j) {
                const float xc = convx * (static_cast<float>(j) + 0.5f);
                const float lowx = wIn > wOut ? xc - halfx : xc - 0.5f, highx = wIn > wOut ? xc + halfx : xc + 0.5f;
                float totals[4] = {0, 0, 0, 0}, area = 0.0f;
                float y = lowy;
                int yint = static_cast<int>(std::floor(y));
                while (y < highy) {
                    const int yi = ((yint % hIn) + hIn) % hIn;
                    const float yp = highy < static_cast<float>(yint + 1) ? highy - y : static_cast<float>(yint + 1) - y;
                    float x = lowx;
                    int xint = static_cast<int>(std::floor(x));
                    while (x < highx) {
                        const int xi = ((xint % wIn) + wIn) % wIn;
                        const float xp = highx < static_cast<float>(xint + 1) ? highx - x : static_cast<float>(xint + 1) - x;
                        const float percent = xp * yp;
                        area += percent;
                        for (int k = 0; k < n; ++k) totals[k] += static_cast<float>(in[(static_cast<std::size_t>(yi) * wIn + xi) * n + k]) * percent;
                        ++xint;
                        x = static_cast<float>(xint);
                    }
                    ++yint;
                    y = static_cast<float>(yint);
                }
                for (int k = 0; k < n; ++k)
                    out[(static_cast<std::size_t>(i) * wOut + j) * n + k] =
                        static_cast<std::uint16_t>(std::clamp((totals[k] + 0.5f) / area, 0.0f, 65535.0f));
            }
        }
    }
    return out;
}

void upload(GLenum target, bool two_d, GLint level, GLint internal_format, const Image8& im, GLenum format) {
    if (two_d)
        glTexImage2D(target, level, internal_format, im.w, im.h, 0, format, GL_UNSIGNED_BYTE, im.data.data());
    else
        glTexImage1D(target, level, internal_format, im.w, 0, format, GL_UNSIGNED_BYTE, im.data.data());
}

// SGI's 1D builder: the image widened to 16 bits (x * 257), each level made from the previous
// one with the generic scaler, uploaded as GL_UNSIGNED_SHORT.
GLint build_1d(GLenum target, GLint internal_format, GLsizei width, GLenum format, GLenum type, const void* data,
               GLint max_size) {
    UnpackState saved;
    if (!read_unpack(saved)) return GLU_INVALID_OPERATION;
    std::vector<std::uint16_t> cur;
    int n = format_components(format);
    GLenum up_format = format;
    if (type == GL_UNSIGNED_BYTE) {
        const Image8 im = read_ubyte_image(saved, width, 1, n, data);
        cur.resize(im.data.size());
        for (std::size_t i = 0; i < cur.size(); ++i) cur[i] = static_cast<std::uint16_t>(im.data[i] * 257);
    } else {
        glTexImage1D(target, 0, internal_format, width, 0, format, type, data);
        if (!level0_is(target, width, 1)) return 0;  // the GL error is recorded
        std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * 4);
        read_level0_rgba8(target, rgba.data());
        n = 4;
        up_format = GL_RGBA;
        cur.resize(rgba.size());
        for (std::size_t i = 0; i < cur.size(); ++i) cur[i] = static_cast<std::uint16_t>(rgba[i] * 257);
    }
    int new_width = std::min(nearest_power(width), std::max(1, static_cast<int>(max_size)));
    int cur_width = width;
    set_unpack(UnpackState{2, 0, 0, 0, GL_FALSE});
    for (int level = 0;; ++level) {
        if (cur_width != new_width) {
            cur = scale_ushort(cur, cur_width, 1, n, new_width, 1);
            cur_width = new_width;
        }
        glTexImage1D(target, level, internal_format, cur_width, 0, up_format, GL_UNSIGNED_SHORT, cur.data());
        if (new_width == 1) break;
        new_width /= 2;
    }
    set_unpack(saved);
    return 0;
}

GLint build_mipmaps(GLenum target, bool two_d, GLint internal_format, GLsizei width, GLsizei height, GLenum format,
                    GLenum type, const void* data) {
    if (width < 1 || height < 1) return GLU_INVALID_VALUE;
    if (const GLint e = check_args(format, type)) return e;
    if (two_d ? target != GL_TEXTURE_2D : target != GL_TEXTURE_1D) return GLU_INVALID_ENUM;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (!two_d) return build_1d(target, internal_format, width, format, type, data, max_size);
    int w = std::min(nearest_power(width), std::max(1, static_cast<int>(max_size)));
    int h = two_d ? std::min(nearest_power(height), std::max(1, static_cast<int>(max_size))) : 1;
    UnpackState saved;
    if (!read_unpack(saved)) return GLU_INVALID_OPERATION;
    Image8 im;
    GLenum up_format = format;
    if (type == GL_UNSIGNED_BYTE) {
        im = read_ubyte_image(saved, width, height, format_components(format), data);
        if (w == width && h == height) {
            // Level 0 is the caller's image, uploaded with the caller's unpack state.
            if (two_d) glTexImage2D(target, 0, internal_format, width, height, 0, format, type, data);
            else glTexImage1D(target, 0, internal_format, width, 0, format, type, data);
        }
    } else {
        // Convert through GL: upload as given, read back as 8-bit RGBA.
        if (two_d) glTexImage2D(target, 0, internal_format, width, height, 0, format, type, data);
        else glTexImage1D(target, 0, internal_format, width, 0, format, type, data);
        if (!level0_is(target, width, two_d ? height : 1)) return 0;  // the GL error is recorded
        im = Image8{width, height, 4, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
        read_level0_rgba8(target, im.data.data());
        up_format = GL_RGBA;
    }
    set_unpack(kTight);
    if (w != width || h != height || type != GL_UNSIGNED_BYTE) {
        if (w != width || h != height) im = scale_ubyte(im, w, h);
        upload(target, two_d, 0, internal_format, im, up_format);
    }
    for (int level = 1; im.w > 1 || im.h > 1; ++level) {
        im = halve(im);
        upload(target, two_d, level, internal_format, im, up_format);
    }
    set_unpack(saved);
    return 0;
}

}  // namespace

extern "C" {

GLAPI GLint GLAPIENTRY FIXPIPE_GLU_ENTRY(gluBuild2DMipmaps)(GLenum target, GLint internalFormat, GLsizei width,
                                                            GLsizei height, GLenum format, GLenum type, const void* data) {
    return build_mipmaps(target, true, internalFormat, width, height, format, type, data);
}

GLAPI GLint GLAPIENTRY FIXPIPE_GLU_ENTRY(gluBuild1DMipmaps)(GLenum target, GLint internalFormat, GLsizei width,
                                                            GLenum format, GLenum type, const void* data) {
    return build_mipmaps(target, false, internalFormat, width, 1, format, type, data);
}

// SGI's generic scaler: components widened to 16 bits, a box filter over [x - conv/2, x + conv/2)
// (or a one-pixel box when enlarging) with wrap-around indexing, (total + 0.5) / area truncated,
// then narrowed back. Only 8-bit input and output are supported here (GLU_INVALID_ENUM otherwise
// is not SGI's behaviour: see docs/texturing.md).
GLAPI GLint GLAPIENTRY FIXPIPE_GLU_ENTRY(gluScaleImage)(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn,
                                                        const void* dataIn, GLsizei wOut, GLsizei hOut, GLenum typeOut,
                                                        GLvoid* dataOut) {
    if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
    if (const GLint e = check_args(format, typeIn)) return e;
    if (const GLint e = check_args(format, typeOut)) return e;
    if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
    if (typeIn != GL_UNSIGNED_BYTE || typeOut != GL_UNSIGNED_BYTE) return GLU_INVALID_ENUM;
    const int n = format_components(format);
    UnpackState ps;
    if (!read_unpack(ps)) return GLU_INVALID_OPERATION;
    const Image8 src8 = read_ubyte_image(ps, wIn, hIn, n, dataIn);
    std::vector<std::uint16_t> in(src8.data.size());
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<std::uint16_t>(src8.data[i] * 257);
    const std::vector<std::uint16_t> out = scale_ushort(in, wIn, hIn, n, wOut, hOut);
    // Pack with the caller's pack state.
    GLint alignment = 0, row_length = 0, skip_rows = 0, skip_pixels = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &skip_rows);
    glGetIntegerv(GL_PACK_SKIP_PIXELS, &skip_pixels);
    if (alignment <= 0) return GLU_INVALID_OPERATION;  // the pack state is unknown (as read_unpack)
    const std::size_t l = row_length > 0 ? static_cast<std::size_t>(row_length) : static_cast<std::size_t>(wOut);
    const std::size_t a = static_cast<std::size_t>(alignment);
    const std::size_t row = ((l * n + a - 1) / a) * a;
    auto* base = static_cast<std::uint8_t*>(dataOut) + static_cast<std::size_t>(skip_rows) * row + static_cast<std::size_t>(skip_pixels) * n;
    for (int y = 0; y < hOut; ++y)
        for (int x = 0; x < wOut * n; ++x) base[y * row + x] = static_cast<std::uint8_t>(out[static_cast<std::size_t>(y) * wOut * n + x] >> 8);
    return 0;
}

}  // extern "C"
