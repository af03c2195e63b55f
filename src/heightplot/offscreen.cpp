#include "offscreen.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace fixpipe::heightplot {

OffscreenContext::OffscreenContext(int width, int height)
    : width_(width), height_(height),
      buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context_)
        throw std::runtime_error("cannot create an OSMesa RGBA context with a 24-bit depth buffer");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(context_);
        throw std::runtime_error("cannot bind a " + std::to_string(width) + "x" + std::to_string(height) +
                                 " buffer to the OSMesa context");
    }
}

OffscreenContext::~OffscreenContext() { OSMesaDestroyContext(context_); }

Image OffscreenContext::finish_and_read() {
    glFinish();
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(error));
        throw std::runtime_error(std::string("OpenGL reported error ") + code + " while drawing");
    }
    Image image;
    image.width = width_;
    image.height = height_;
    image.rgba.resize(buffer_.size());
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y)
        std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                    buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
    return image;
}

} // namespace fixpipe::heightplot
