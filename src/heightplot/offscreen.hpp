// An OSMesa off-screen RGBA context with a 24-bit depth buffer, rendering into memory we own.
#pragma once

#include <fixpipe/heightplot.hpp>

#include <cstdint>
#include <vector>

typedef struct osmesa_context *OSMesaContext;

namespace fixpipe::heightplot {

class OffscreenContext {
public:
    // Creates the context and makes it current; throws std::runtime_error on failure.
    OffscreenContext(int width, int height);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext &) = delete;
    OffscreenContext &operator=(const OffscreenContext &) = delete;

    int width() const { return width_; }
    int height() const { return height_; }

    // glFinish, then the colour buffer as an image (top row first). Throws std::runtime_error when
    // GL reported an error while drawing.
    Image finish_and_read();

private:
    int width_, height_;
    std::vector<std::uint8_t> buffer_; // OSMesa's layout: row 0 is the bottom row (OSMESA_Y_UP)
    OSMesaContext context_ = nullptr;
};

} // namespace fixpipe::heightplot
