// From the recorded GL state of issue 6 (state/fragment_state.hpp) to the typed per-batch
// configurations of the fragment and primitive stages; called by draw_dispatch.cpp.
#pragma once

#include "fragment/fragment_config.hpp"
#include "primitive/primitive_ops.hpp"
#include "state/context.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe::api {

void make_fragment_config(const Context& ctx, FragmentOpsConfig& ops);
void make_primitive_ops(const Context& ctx, PrimitiveOpsConfig& ops);
// Varying slots the fragment stages of issue 6 need (the fog coordinate when fog is on).
void add_fragment_varyings(const Context& ctx, VaryingSet& vs);

// Typed state back to enums, for glGet.
GLenum blend_factor_enum(BlendFactor f);
GLenum blend_equation_enum(BlendEquation e);
GLenum stencil_op_enum(StencilOp op);
GLenum fog_mode_enum(FogMode m);
int stencil_ref_clamped(const Context& ctx, int ref);

}  // namespace fixpipe::api
