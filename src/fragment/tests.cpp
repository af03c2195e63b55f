#include "fragment/tests.hpp"

#include <bit>

namespace fixpipe {

std::uint8_t apply_stencil_op(StencilOp op, std::uint8_t s, std::uint8_t ref) {
    switch (op) {
        case StencilOp::Keep: return s;
        case StencilOp::Zero: return 0;
        case StencilOp::Replace: return ref;
        case StencilOp::Incr: return s == 255 ? 255 : static_cast<std::uint8_t>(s + 1);
        case StencilOp::Decr: return s == 0 ? 0 : static_cast<std::uint8_t>(s - 1);
        case StencilOp::Invert: return static_cast<std::uint8_t>(~s);
        case StencilOp::IncrWrap: return static_cast<std::uint8_t>(s + 1);
        case StencilOp::DecrWrap: return static_cast<std::uint8_t>(s - 1);
    }
    return s;
}

bool stencil_passes(const StencilFaceConfig& f, std::uint8_t stored) {
    return compare(f.func, f.ref & f.value_mask, stored & f.value_mask);
}

std::uint8_t stencil_update(const StencilFaceConfig& f, StencilOp op, std::uint8_t stored) {
    const std::uint8_t v = apply_stencil_op(op, stored, f.ref);
    return static_cast<std::uint8_t>((stored & ~f.write_mask) | (v & f.write_mask));
}

std::uint64_t alpha_test_span(CompareFunc func, std::uint8_t ref, const std::uint8_t* alpha, std::uint64_t mask) {
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        if (!compare(func, alpha[i], ref)) mask &= ~(std::uint64_t{1} << i);
    }
    return mask;
}

std::uint64_t stencil_depth_test_span(const StencilFaceConfig& face, DepthBuffer& db, bool depth_test,
                                      CompareFunc depth_func, bool depth_write, int x0, int row, const float* z,
                                      std::uint64_t mask) {
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        const int x = x0 + i;
        const std::uint8_t s = stencil_get(db, x, row);
        if (!stencil_passes(face, s)) {
            stencil_set(db, x, row, stencil_update(face, face.fail, s));
            mask &= ~(std::uint64_t{1} << i);
            continue;
        }
        bool depth_pass = true;
        if (depth_test) {
            const std::uint32_t zq = quantize_depth(db.format, z[i]);
            depth_pass = compare(depth_func, zq, db.get(x, row));
            if (depth_pass && depth_write) db.set(x, row, zq);
        }
        stencil_set(db, x, row, stencil_update(face, depth_pass ? face.zpass : face.zfail, s));
        if (!depth_pass) mask &= ~(std::uint64_t{1} << i);
    }
    return mask;
}

void clear_stencil(DepthBuffer& db, int x0, int y0, int x1, int y1, std::uint8_t value, std::uint8_t write_mask) {
    if (db.stencil_bits() == 0 || x0 >= x1 || y0 >= y1) return;
    for (int row = y0; row < y1; ++row)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t s = stencil_get(db, x, row);
            stencil_set(db, x, row, static_cast<std::uint8_t>((s & ~write_mask) | (value & write_mask)));
        }
}

}  // namespace fixpipe
