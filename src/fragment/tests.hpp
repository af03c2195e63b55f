// Fragment tests on 8-bit values: the alpha test (GL 1.5 section 4.1.4, reference and alpha both
// quantized to 8 bits, rules section 3) and the stencil test with its operations (4.1.5) on the
// 8 stencil bits in the top byte of the Z24S8 depth buffer.
#pragma once

#include <cstdint>

#include "fragment/fragment_config.hpp"
#include "framebuffer/framebuffer.hpp"

namespace fixpipe {

// New stencil value of one operation (before the write mask).
std::uint8_t apply_stencil_op(StencilOp op, std::uint8_t stored, std::uint8_t ref);
// (ref & mask) func (stored & mask).
bool stencil_passes(const StencilFaceConfig& f, std::uint8_t stored);
// The stored value after `op`, honouring the write mask.
std::uint8_t stencil_update(const StencilFaceConfig& f, StencilOp op, std::uint8_t stored);

inline std::uint8_t stencil_get(const DepthBuffer& db, int x, int row) {
    return static_cast<std::uint8_t>(db.z32[static_cast<std::size_t>(row) * db.width + x] >> 24);
}
inline void stencil_set(DepthBuffer& db, int x, int row, std::uint8_t s) {
    std::uint32_t& v = db.z32[static_cast<std::size_t>(row) * db.width + x];
    v = (v & 0x00FFFFFFu) | (static_cast<std::uint32_t>(s) << 24);
}

// Clears the mask bits of fragments whose 8-bit alpha fails the test.
std::uint64_t alpha_test_span(CompareFunc func, std::uint8_t ref, const std::uint8_t* alpha, std::uint64_t mask);

// Stencil and depth test together for one span: fragments failing either lose their mask bit;
// stencil values are updated with fail / zfail / zpass, depth written where both pass (if
// `depth_write`). `depth_test` false: the depth test passes and depth is not written. `z` holds
// window z already clamped to [0, 1].
std::uint64_t stencil_depth_test_span(const StencilFaceConfig& face, DepthBuffer& db, bool depth_test,
                                      CompareFunc depth_func, bool depth_write, int x0, int row, const float* z,
                                      std::uint64_t mask);

// glClear(GL_STENCIL_BUFFER_BIT) over [x0, x1) x [y0, y1) (top-down rows), bits outside
// `write_mask` kept.
void clear_stencil(DepthBuffer& db, int x0, int y0, int x1, int y1, std::uint8_t value, std::uint8_t write_mask);

}  // namespace fixpipe
