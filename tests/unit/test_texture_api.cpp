// Texturing through the GL entry points: objects, images and their format conversions, parameters,
// errors, proxies, queries, and exact rendered pixels.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <cstring>
#include <vector>

#include "test_support.hpp"

namespace {

std::vector<unsigned char> read_texture(GLenum target = GL_TEXTURE_2D, int level = 0) {
    GLint w = 0, h = 0;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    std::vector<unsigned char> out(static_cast<std::size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    return out;
}

}  // namespace

TEST_CASE("texture objects: gen, bind, target, delete, IsTexture") {
    fixpipe::test::OffscreenContext c(4, 4);
    GLuint t[2];
    glGenTextures(2, t);
    CHECK(t[0] != 0);
    CHECK(t[1] == t[0] + 1);
    CHECK(glIsTexture(t[0]) == GL_FALSE);  // named, not yet bound
    glBindTexture(GL_TEXTURE_2D, t[0]);
    CHECK(glIsTexture(t[0]) == GL_TRUE);
    GLint b = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    CHECK(b == static_cast<GLint>(t[0]));
    glBindTexture(GL_TEXTURE_1D, t[0]);  // a 2D texture cannot become 1D
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glDeleteTextures(1, &t[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    CHECK(b == 0);
    CHECK(glIsTexture(t[0]) == GL_FALSE);
    glGenTextures(-1, t);
    CHECK(glGetError() == GL_INVALID_VALUE);
    GLboolean resident = GL_FALSE;
    CHECK(glAreTexturesResident(1, &t[1], &resident) == GL_TRUE);  // every texture is resident
    CHECK(glGetError() == GL_NO_ERROR);
    const GLuint unknown = 999;
    CHECK(glAreTexturesResident(1, &unknown, &resident) == GL_FALSE);
    CHECK(glGetError() == GL_INVALID_VALUE);
}

TEST_CASE("glTexImage2D errors and proxies") {
    fixpipe::test::OffscreenContext c(4, 4);
    unsigned char px[64] = {};
    glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px);
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_INTENSITY, GL_UNSIGNED_BYTE, px);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);  // NPOT is fine
    CHECK(glGetError() == GL_NO_ERROR);
    // Proxies: a legal size is recorded, an illegal one zeroes the state, no error either way.
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB, 64, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
    GLint w = -1;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 64);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB, 1 << 20, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
    CHECK(glGetError() == GL_NO_ERROR);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 0);
    // Sub-images need an existing image and must fit.
    glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(glGetError() == GL_INVALID_VALUE);
}

TEST_CASE("texture formats: every type converts to 8 bits as Mesa's texture store does") {
    fixpipe::test::OffscreenContext c(4, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const GLbyte b[4] = {127, 64, -5, 0};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_BYTE, b);
    auto t = read_texture();
    CHECK(t == std::vector<unsigned char>{255, 129, 0, 0});
    const GLushort us[4] = {0x8000, 0xFFFF, 0x0080, 0x7F80};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT, us);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{128, 255, 0, 127});  // (x * 255 + 32767) / 65535
    const GLshort s[4] = {32767, 16384, -1, 64};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_SHORT, s);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{255, 128, 0, 0});
    const GLuint ui[4] = {0xFFFFFFFFu, 0x80000000u, 0, 0x00800000u};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_INT, ui);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{255, 128, 0, 0});
    const GLint si[4] = {0x7FFFFFFF, 0x40000000, -7, 0};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_INT, si);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{255, 128, 0, 0});
    const GLfloat f[4] = {0.5f, 1.5f, -0.2f, 0.25f};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_FLOAT, f);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{128, 255, 0, 64});  // round half even: 127.5 -> 128, 63.75 -> 64
    const GLushort p565 = static_cast<GLushort>((31u << 11) | (32u << 5) | 1u);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p565);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{255, 130, 8, 255});  // bit replication 6 -> 8: (32 << 2) | (32 >> 4)
    const GLushort p4444 = 0x1234;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, &p4444);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{0x33, 0x22, 0x11, 0x44});
    const GLushort p5551 = 0x0001;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, &p5551);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{0, 0, 0, 255});
    const GLubyte p332 = 0xE3;  // R 7, G 0, B 3
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, &p332);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{255, 0, 255, 255});
    const GLuint p8888 = 0x11223344u;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &p8888);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{0x11, 0x22, 0x33, 0x44});
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &p8888);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{0x44, 0x33, 0x22, 0x11});
    // Base formats: LUMINANCE from RGB takes R; INTENSITY replicates into alpha; ALPHA zeroes RGB.
    const GLubyte rgb[3] = {10, 20, 30};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{10, 0, 0, 255});  // GL 1.5 table 6.1: I reads back as (I, 0, 0, 1)
    GLint isize = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTENSITY_SIZE, &isize);
    CHECK(isize == 8);
    const GLubyte lum[2] = {77, 200};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, lum);
    t = read_texture();
    CHECK(t == std::vector<unsigned char>{77, 77, 77, 200});
}

TEST_CASE("unpack state: alignment, row length, skips, swap bytes") {
    fixpipe::test::OffscreenContext c(4, 4);
    // A 2x2 RGB image in rows of 5 pixels (row length), aligned to 4, after 1 skipped row and pixel.
    std::vector<unsigned char> src(4 * 16, 0);  // row stride: 15 bytes -> 16 with alignment 4
    auto put = [&](int x, int y, unsigned char v) { for (int k = 0; k < 3; ++k) src[static_cast<std::size_t>(y) * 16 + x * 3 + k] = static_cast<unsigned char>(v + k); };
    put(1, 1, 10);
    put(2, 1, 20);
    put(1, 2, 30);
    put(2, 2, 40);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, src.data());
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    auto t = read_texture();
    CHECK(t == std::vector<unsigned char>{10, 11, 12, 255, 20, 21, 22, 255, 30, 31, 32, 255, 40, 41, 42, 255});
    const GLushort swapped = 0x00FF;  // 0xFF00 after swapping: (65280 * 255 + 32767) / 65535 = 254
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 1, 0, GL_LUMINANCE, GL_UNSIGNED_SHORT, &swapped);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    t = read_texture();
    CHECK(t[0] == 254);
}

TEST_CASE("parameters, environment and texgen: errors and queries") {
    fixpipe::test::OffscreenContext c(4, 4);
    GLint v = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
    CHECK(v == GL_NEAREST_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v);
    CHECK(v == GL_MIRRORED_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    CHECK(glGetError() == GL_INVALID_VALUE);
    const GLfloat border[4] = {0.5f, 0.25f, 1.0f, 0.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    GLfloat fb[4] = {};
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, fb);
    CHECK(fb[1] == 0.25f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
    CHECK(v == GL_DECAL);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE3);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE1_RGB, &v);
    CHECK(v == GL_TEXTURE3);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);  // sphere maps are for S and T only
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, &v);
    CHECK(v == GL_OBJECT_LINEAR);
    // Per-unit state.
    glActiveTexture(GL_TEXTURE2);
    glEnable(GL_TEXTURE_2D);
    CHECK(glIsEnabled(GL_TEXTURE_2D) == GL_TRUE);
    glActiveTexture(GL_TEXTURE0);
    CHECK(glIsEnabled(GL_TEXTURE_2D) == GL_FALSE);
    glActiveTexture(GL_TEXTURE0 + 4);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glMultiTexCoord2f(GL_TEXTURE1, 0.25f, 0.5f);
    glActiveTexture(GL_TEXTURE1);
    GLfloat tc[4] = {};
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
    CHECK(tc[0] == 0.25f);
    CHECK(tc[3] == 1.0f);
    glActiveTexture(GL_TEXTURE0);
}

TEST_CASE("rendering: NEAREST REPLACE shows the texels, MODULATE multiplies, incomplete disables") {
    fixpipe::test::OffscreenContext c(4, 4, 0);
    const GLubyte texels[4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glEnable(GL_TEXTURE_2D);
    glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
    auto draw = [] {
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(-1, -1);
        glTexCoord2f(1, 0); glVertex2f(1, -1);
        glTexCoord2f(1, 1); glVertex2f(1, 1);
        glTexCoord2f(0, 1); glVertex2f(-1, 1);
        glEnd();
    };
    // Default min filter NEAREST_MIPMAP_LINEAR without mipmaps: incomplete, the unit is off.
    draw();
    CHECK(c.at(0, 0)[0] == 128);
    CHECK(c.at(0, 0)[1] == 128);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw();
    CHECK(c.at(0, 0)[0] == 255);  // texel (0, 0): red, bottom-left
    CHECK(c.at(3, 0)[1] == 255);  // texel (1, 0): green
    CHECK(c.at(0, 3)[2] == 255);  // texel (0, 1): blue
    CHECK(c.at(3, 3)[0] == 255);
    CHECK(c.at(3, 3)[2] == 255);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    draw();
    // round_half_even(((255 / 255) * 0.5) * 255) = 128 for the red texel's red.
    CHECK(c.at(0, 0)[0] == 128);
    CHECK(c.at(0, 0)[1] == 0);
    CHECK(c.at(0, 0)[3] == 255);
}
