// The deferred frame (raster/scene.hpp) and whole-draw vertex arrays (api/gl_arrays.cpp): every
// way GL makes pixels observable sees everything drawn before it, state changed after a draw
// does not reach it, clears keep their place among the draws, scenes beyond the memory budget
// draw like one, and array draws equal the glArrayElement sequence they stand for.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "test_support.hpp"

namespace {

using fixpipe::test::OffscreenContext;

using fixpipe::test::pixel_ortho;

void rect(float x0, float y0, float x1, float y1, float r, float g, float b) {
    glColor3f(r, g, b);
    glRectf(x0, y0, x1, y1);
}

// The pixel as glReadPixels returns it (no glFinish before: the read itself must flush).
std::array<int, 4> read(int x, int y) {
    std::uint8_t p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return {p[0], p[1], p[2], p[3]};
}

constexpr std::array<int, 4> kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255},
    kBlack{0, 0, 0, 0}, kWhite{255, 255, 255, 255};

}  // namespace

TEST_CASE("deferred frame: reads, pixel commands and OSMesa buffer access see every earlier draw") {
    std::vector<std::uint8_t> pixels(32 * 32 * 4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    REQUIRE(ctx);
    REQUIRE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 32, 32));
    pixel_ortho(32, 32);
    rect(0, 0, 16, 16, 1, 0, 0);
    CHECK(read(4, 4) == kRed);

    // OSMesaGetColorBuffer hands out the pixels: they are complete when it returns.
    rect(16, 0, 32, 16, 0, 1, 0);
    GLint w = 0, h = 0, format = 0;
    void* buffer = nullptr;
    REQUIRE(OSMesaGetColorBuffer(ctx, &w, &h, &format, &buffer));
    const auto* px = static_cast<const std::uint8_t*>(buffer);
    CHECK(px[(4 * 32 + 20) * 4 + 1] == 255);

    // glCopyPixels reads what was drawn before it and writes before what comes after.
    rect(0, 16, 8, 24, 0, 0, 1);
    glRasterPos2i(8, 16);
    glCopyPixels(0, 16, 8, 8, GL_COLOR);
    rect(12, 20, 16, 24, 1, 1, 1);
    CHECK(read(9, 17) == kBlue);
    CHECK(read(13, 21) == kWhite);
    CHECK(read(10, 22) == kBlue);

    // glDrawPixels between two draws keeps its place.
    rect(24, 24, 32, 32, 1, 0, 0);
    const std::uint8_t green[4 * 4 * 4] = {0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255,
                                           0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255,
                                           0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255,
                                           0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255};
    glRasterPos2i(24, 24);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, green);
    rect(26, 26, 28, 28, 0, 0, 1);
    CHECK(read(24, 24) == kGreen);
    CHECK(read(26, 26) == kBlue);
    CHECK(read(30, 30) == kRed);

    // glCopyTexImage2D copies what was drawn; the depth buffer handed out by OSMesa is complete.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    rect(0, 24, 4, 28, 0, 1, 0);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 24, 4, 4, 0);
    std::uint8_t texels[4 * 4 * 4] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    CHECK(texels[1] == 255);
    CHECK(texels[0] == 0);
    glDepthFunc(GL_LESS);
    glClear(GL_DEPTH_BUFFER_BIT);
    rect(31, 0, 32, 32, 0, 1, 0);  // a full-height column: the same pixels for either row order
    GLint bpv = 0;
    void* depth = nullptr;
    REQUIRE(OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth));
    CHECK((static_cast<const std::uint32_t*>(depth)[10 * 32 + 31] & 0xFFFFFFu) == 0x800000u);  // window z 0.5
    CHECK((static_cast<const std::uint32_t*>(depth)[10 * 32 + 30] & 0xFFFFFFu) == 0xFFFFFFu);
    CHECK(glGetError() == GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
}

TEST_CASE("deferred frame: a texture changed or deleted after a draw does not change that draw") {
    OffscreenContext c(16, 4, 0);
    pixel_ortho(16, 4);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    const std::uint8_t red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255}, blue[4] = {0, 0, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glRectf(0, 0, 4, 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, green);
    glRectf(4, 0, 8, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);  // new storage
    glRectf(8, 0, 12, 4);
    glDeleteTextures(1, &tex);  // texturing now uses the default texture, which is incomplete
    glColor3f(1, 1, 1);
    glRectf(12, 0, 16, 4);
    CHECK(read(1, 1) == kRed);
    CHECK(read(5, 1) == kGreen);
    CHECK(read(9, 1) == kBlue);
    CHECK(read(13, 1) == kWhite);
}

TEST_CASE("deferred frame: clears keep their place among the draws, scissored and masked") {
    OffscreenContext c(160, 100, 24);  // several tiles
    pixel_ortho(160, 100);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    rect(0, 0, 160, 100, 1, 0, 0);
    // A scissored clear of the middle, then a draw over part of it.
    glEnable(GL_SCISSOR_TEST);
    glScissor(40, 20, 80, 60);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    rect(100, 0, 160, 100, 0, 0, 1);
    CHECK(read(10, 10) == kRed);
    CHECK(read(50, 50) == kGreen);
    CHECK(read(110, 50) == kBlue);
    // A clear through a colour mask keeps the other channels of what was drawn.
    rect(0, 0, 160, 100, 1, 1, 1);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    CHECK(read(70, 70) == std::array<int, 4>{255, 0, 255, 255});
    // A whole clear after draws, then a depth-tested draw that needs the cleared depth.
    rect(0, 0, 160, 100, 1, 1, 0);
    glClearColor(0, 0, 0, 0);
    glClearDepth(0.25);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0, 0, 1);
    glBegin(GL_QUADS);  // z_window 0.5 behind the cleared 0.25 on the left, 0.0 in front on the right
    glVertex3f(0, 0, 0);
    glVertex3f(80, 0, 0);
    glVertex3f(80, 100, 0);
    glVertex3f(0, 100, 0);
    glVertex3f(80, 0, 1);
    glVertex3f(160, 0, 1);
    glVertex3f(160, 100, 1);
    glVertex3f(80, 100, 1);
    glEnd();
    CHECK(read(20, 50) == kBlack);
    CHECK(read(120, 50) == kBlue);
}

TEST_CASE("deferred frame: scenes beyond the memory budget draw exactly like one") {
    // 300000 one-pixel points added into a 100x100 window: 30 per pixel, more than one scene holds.
    OffscreenContext c(100, 100, 0);
    pixel_ortho(100, 100);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4ub(8, 4, 2, 1);
    glBegin(GL_POINTS);
    for (int pass = 0; pass < 30; ++pass)
        for (int y = 0; y < 100; ++y)
            for (int x = 0; x < 100; ++x) glVertex2f(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
    glEnd();
    int wrong = 0;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            const std::uint8_t* p = c.at(x, y);
            wrong += p[0] != 240 || p[1] != 120 || p[2] != 60 || p[3] != 30;
        }
    CHECK(wrong == 0);
}

namespace {

// A lit, coloured, textured grid of (n+1)^2 vertices as arrays, with indices for its quads.
struct Grid {
    std::vector<float> position, normal, texcoord;
    std::vector<std::uint8_t> color;
    std::vector<std::uint32_t> quads, triangles, strip;
    explicit Grid(int n) {
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const float x = -0.95f + 1.9f * i / n, y = -0.95f + 1.9f * j / n;
                const float z = 0.3f * std::sin(5.0f * x) * std::cos(4.0f * y);
                position.insert(position.end(), {x, y, z});
                const float nx = -1.5f * std::cos(5.0f * x) * std::cos(4.0f * y), ny = 1.2f * std::sin(5.0f * x) * std::sin(4.0f * y);
                const float len = std::sqrt(nx * nx + ny * ny + 1.0f);
                normal.insert(normal.end(), {nx / len, ny / len, 1.0f / len});
                texcoord.insert(texcoord.end(), {2.0f * i / n, 3.0f * j / n});
                color.insert(color.end(), {static_cast<std::uint8_t>(37 * i), static_cast<std::uint8_t>(91 * j),
                                           static_cast<std::uint8_t>(255 - 13 * (i + j)), 255});
            }
        auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                quads.insert(quads.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
                triangles.insert(triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
            }
        for (int i = 0; i <= n; ++i) strip.insert(strip.end(), {at(i, 1), at(i, 0)});
    }
};

void lit_textured_state(GLuint tex) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f}, spec[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glEnable(GL_DEPTH_TEST);
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -2.2f);
    glRotatef(-35, 1, 0, 0);
}

GLuint checker_texture() {
    std::uint8_t t[8 * 8 * 4];
    for (int k = 0; k < 64; ++k)
        for (int c = 0; c < 4; ++c) t[k * 4 + c] = ((k / 8 + k % 8) & 1) ? 255 : static_cast<std::uint8_t>(60 + 40 * c);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    return tex;
}

void set_arrays(const Grid& g, bool buffer) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    if (!buffer) {
        glVertexPointer(3, GL_FLOAT, 0, g.position.data());
        glNormalPointer(GL_FLOAT, 0, g.normal.data());
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, g.color.data());
        glTexCoordPointer(2, GL_FLOAT, 0, g.texcoord.data());
        return;
    }
    // One buffer object holding the four arrays one after the other.
    const std::size_t p = g.position.size() * 4, n = g.normal.size() * 4, t = g.texcoord.size() * 4, c = g.color.size();
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(p + n + t + c), nullptr, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(p), g.position.data());
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(p), static_cast<GLsizeiptr>(n), g.normal.data());
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(p + n), static_cast<GLsizeiptr>(t), g.texcoord.data());
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(p + n + t), static_cast<GLsizeiptr>(c), g.color.data());
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glNormalPointer(GL_FLOAT, 0, reinterpret_cast<const void*>(p));
    glTexCoordPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(p + n));
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, reinterpret_cast<const void*>(p + n + t));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

struct Drawn {
    std::vector<std::uint8_t> pixels;
    std::array<float, 4> current_color{};
};

// The grid's indices drawn by glDrawElements (or, with `sequence`, by the glArrayElement calls it
// stands for; or by glDrawArrays of the elements in order when `in_order`).
Drawn draw_grid(const Grid& g, GLenum mode, const std::vector<std::uint32_t>& indices, bool sequence, bool buffer,
                bool in_order = false) {
    OffscreenContext c(96, 72, 24);
    const GLuint tex = checker_texture();
    lit_textured_state(tex);
    set_arrays(g, buffer);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (sequence) {
        glBegin(mode);
        for (std::size_t k = 0; k < indices.size(); ++k) glArrayElement(static_cast<GLint>(in_order ? k : indices[k]));
        glEnd();
    } else if (in_order) {
        glDrawArrays(mode, 0, static_cast<GLsizei>(indices.size()));
    } else {
        glDrawElements(mode, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, indices.data());
    }
    Drawn d;
    glGetFloatv(GL_CURRENT_COLOR, d.current_color.data());
    glFinish();
    d.pixels = c.pixels;
    CHECK(glGetError() == GL_NO_ERROR);
    return d;
}

int lit_count(const std::vector<std::uint8_t>& p) {
    int n = 0;
    for (std::size_t i = 0; i < p.size(); i += 4) n += p[i + 3] != 0;
    return n;
}

}  // namespace

TEST_CASE("whole-draw arrays: glDrawElements and glDrawArrays equal the glArrayElement sequence") {
    const Grid g(24);
    for (const bool buffer : {false, true}) {
        CAPTURE(buffer);
        for (const auto& [mode, indices] : {std::pair{GL_QUADS, g.quads}, std::pair{GL_TRIANGLES, g.triangles},
                                            std::pair{GL_TRIANGLE_STRIP, g.strip}, std::pair{GL_LINE_LOOP, g.strip},
                                            std::pair{GL_POINTS, g.triangles}}) {
            CAPTURE(mode);
            const Drawn expected = draw_grid(g, mode, indices, true, buffer);
            const Drawn got = draw_grid(g, mode, indices, false, buffer);
            CHECK(lit_count(expected.pixels) > 100);
            CHECK(got.pixels == expected.pixels);
            CHECK(got.current_color == expected.current_color);  // the last element's colour
        }
        // Arrays in order, across batch boundaries (4096 vertices) for independent primitives.
        const Grid big(70);
        for (GLenum mode : {GL_TRIANGLES, GL_QUADS, GL_TRIANGLE_FAN}) {
            CAPTURE(mode);
            std::vector<std::uint32_t> order(mode == GL_TRIANGLE_FAN ? 3000 : big.position.size() / 3);
            const Drawn expected = draw_grid(big, mode, order, true, buffer, true);
            const Drawn got = draw_grid(big, mode, order, false, buffer, true);
            CHECK(lit_count(expected.pixels) > 100);
            CHECK(got.pixels == expected.pixels);
        }
    }
    // More indices than one chunk of the whole-draw path (49152), shared vertices across chunks.
    const Grid big(100);
    const Drawn expected = draw_grid(big, GL_TRIANGLES, big.triangles, true, false);
    const Drawn got = draw_grid(big, GL_TRIANGLES, big.triangles, false, false);
    CHECK(big.triangles.size() > 49152);
    CHECK(got.pixels == expected.pixels);
}
