// Shared helpers for the unit tests: an OSMesa context bound to a buffer the test owns.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace fixpipe::test {

struct OffscreenContext {
    OSMesaContext ctx = nullptr;
    int width, height;
    std::vector<std::uint8_t> pixels;  // RGBA, OSMesa's default Y_UP: row 0 is the bottom

    OffscreenContext(int w, int h, GLint depth_bits = 24, GLint stencil_bits = 0, GLenum format = OSMESA_RGBA)
        : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {
        ctx = OSMesaCreateContextExt(format, depth_bits, stencil_bits, 0, nullptr);
        if (ctx) OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, w, h);
    }
    ~OffscreenContext() { OSMesaDestroyContext(ctx); }
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    // Pixel at GL window coordinates (x, y), origin bottom-left. Rendering is deferred until GL
    // makes pixels observable, as on Mesa: glFinish first, as a program reading its buffer must.
    const std::uint8_t* at(int x, int y) const {
        glFinish();
        return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
    }
    // Pixel at top-down row `row` (the rasterizer's convention).
    const std::uint8_t* at_row(int x, int row) const { return at(x, height - 1 - row); }
};

// Projection and modelview mapping GL window coordinates to object coordinates (pixel units).
inline void pixel_ortho(int w, int h) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

}  // namespace fixpipe::test
