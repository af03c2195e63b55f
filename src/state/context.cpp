#include "state/context.hpp"

namespace fixpipe {

thread_local Context* g_current_context = nullptr;

Context::Context(ColorFormat format, DepthFormat depth_format) : color_format(format) {
    framebuffer.color.set_format(format);
    framebuffer.depth.format = depth_format;
    immediate.batch.reserve(limits::kVertexBatchSize);
}

MatrixStack& Context::current_matrix_stack() {
    switch (matrix_mode) {
        case MatrixMode::Modelview: return modelview;
        case MatrixMode::Projection: return projection;
        case MatrixMode::Texture: break;
    }
    return texture_matrix[active_texture];
}

}  // namespace fixpipe
