// Logical operation on the 8-bit colour (GL 1.5 section 4.1.8): s is the fragment, d the stored
// value. With GL_COLOR_LOGIC_OP enabled, it replaces blending.
#pragma once

#include <cstdint>

#include "state/fragment_state.hpp"

namespace fixpipe {

inline std::uint8_t apply_logic_op(LogicOp op, std::uint8_t s, std::uint8_t d) {
    unsigned r = 0;
    switch (op) {
        case LogicOp::Clear: r = 0; break;
        case LogicOp::And: r = s & d; break;
        case LogicOp::AndReverse: r = s & ~d; break;
        case LogicOp::Copy: r = s; break;
        case LogicOp::AndInverted: r = ~s & d; break;
        case LogicOp::Noop: r = d; break;
        case LogicOp::Xor: r = s ^ d; break;
        case LogicOp::Or: r = s | d; break;
        case LogicOp::Nor: r = ~(s | d); break;
        case LogicOp::Equiv: r = ~(s ^ d); break;
        case LogicOp::Invert: r = ~d; break;
        case LogicOp::OrReverse: r = s | ~d; break;
        case LogicOp::CopyInverted: r = ~s; break;
        case LogicOp::OrInverted: r = ~s | d; break;
        case LogicOp::Nand: r = ~(s & d); break;
        case LogicOp::Set: r = 0xFF; break;
    }
    return static_cast<std::uint8_t>(r & 0xFFu);
}

}  // namespace fixpipe
