// What the rest of the API layer needs from the texturing entry points (api/gl_texture.cpp).
#pragma once

#include <GL/gl.h>

#include "fragment/texture_env.hpp"
#include "state/context.hpp"
#include "vertex/pipeline_vertex.hpp"
#include "vertex/texgen.hpp"

namespace fixpipe::api {

// glEnable/glIsEnabled flags of the active unit (GL_TEXTURE_1D/2D, GL_TEXTURE_GEN_S/T/R/Q), or null.
bool* texture_capability(Context& ctx, GLenum cap);

// Per-batch state (valid until the next call on this thread); null when no unit is enabled with
// a complete texture.
const TextureStage* prepare_texture_stage(const Context& ctx);
const TexCoordStage* prepare_texcoords(const Context& ctx);
// The texture coordinate slots of the units that texture this batch.
void add_texture_varyings(const Context& ctx, VaryingSet& vs);

}  // namespace fixpipe::api
