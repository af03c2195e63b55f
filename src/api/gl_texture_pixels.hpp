// Pixel transfer for texture images: unpacking application memory (any GL 1.5 format and type,
// with the unpack pixel-store state) to RGBA8, rebasing to a texture base format, and packing for
// glGetTexImage. Conversions to 8 bits follow Mesa's texture store (see gl_texture_pixels.cpp).
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <vector>

#include "state/context.hpp"
#include "state/texture_state.hpp"

namespace fixpipe::api {

// Validates a (format, type) pair for pixel data: GL_NO_ERROR, GL_INVALID_ENUM or
// GL_INVALID_OPERATION (packed type with a format of the wrong component count).
GLenum check_format_type(GLenum format, GLenum type);

// Base format of a texture internal format (1..4, the base names and the sized variants); false
// for anything else.
bool decode_internal_format(GLint internal_format, TexBaseFormat& base);

// Reads a w x h image from `data` (rows bottom to top, as GL defines them) into RGBA8: each
// source component converted to 8 bits, missing components 0 (alpha 255), LUMINANCE in R, G, B.
void unpack_rgba8(const PixelStoreState& ps, GLenum format, GLenum type, int w, int h, const void* data,
                  std::vector<std::uint8_t>& rgba);

// In place: RGBA8 from unpack_rgba8 (or a framebuffer) to the stored texel layout of `base`.
void rebase_rgba8(TexBaseFormat base, std::vector<std::uint8_t>& rgba);

// Writes stored texels (rebased RGBA8) to `data` in the given format and type with the pack
// pixel-store state (glGetTexImage).
void pack_rgba8(const PixelStoreState& ps, TexBaseFormat base, GLenum format, GLenum type, int w, int h,
                const std::uint8_t* texels, void* data);

}  // namespace fixpipe::api
