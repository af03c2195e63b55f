// State-setting entry points: capabilities, rasterization, depth, colour, scissor, viewport,
// hints, pixel storage. Each validates its arguments, records typed state, and does nothing else.
#include <algorithm>
#include <cmath>

#include "api/api_support.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;

namespace fixpipe::api {

bool* texture_capability(Context& ctx, GLenum cap);  // gl_texture.cpp
const ArrayPointer* find_client_array(Context& ctx, GLenum array);  // gl_arrays.cpp

// The boolean a capability enum controls, or null for an unknown capability.
bool* capability(Context& ctx, GLenum cap) {
    switch (cap) {
        case GL_DEPTH_TEST: return &ctx.depth.test_enabled;
        case GL_CULL_FACE: return &ctx.raster.cull_enabled;
        case GL_SCISSOR_TEST: return &ctx.scissor_enabled;
        case GL_DITHER: return &ctx.color.dither;
        case GL_NORMALIZE: return &ctx.normalize;
        case GL_RESCALE_NORMAL: return &ctx.rescale_normal;
        case GL_POINT_SMOOTH: return &ctx.raster.point_smooth;
        case GL_LINE_SMOOTH: return &ctx.raster.line_smooth;
        case GL_POLYGON_SMOOTH: return &ctx.raster.polygon_smooth;
        case GL_LIGHTING: return &ctx.lighting_enabled;
        case GL_LIGHT0: case GL_LIGHT1: case GL_LIGHT2: case GL_LIGHT3:
        case GL_LIGHT4: case GL_LIGHT5: case GL_LIGHT6: case GL_LIGHT7:
            return &ctx.lighting.lights[cap - GL_LIGHT0].enabled;
        case GL_BLEND: return &ctx.blend_enabled;
        case GL_ALPHA_TEST: return &ctx.alpha_test_enabled;
        case GL_STENCIL_TEST: return &ctx.stencil_test_enabled;
        case GL_FOG: return &ctx.fog_enabled;
        case GL_COLOR_MATERIAL: return &ctx.color_material_enabled;
        case GL_POLYGON_OFFSET_FILL: return &ctx.polygon_offset_fill;
        case GL_POLYGON_OFFSET_LINE: return &ctx.polygon_offset_line;
        case GL_POLYGON_OFFSET_POINT: return &ctx.polygon_offset_point;
        case GL_COLOR_LOGIC_OP: return &ctx.fragment_ops.logic.enabled;
        case GL_LINE_STIPPLE: return &ctx.fragment_ops.stipple.line_enabled;
        case GL_POLYGON_STIPPLE: return &ctx.fragment_ops.stipple.polygon_enabled;
        case GL_CLIP_PLANE0: case GL_CLIP_PLANE0 + 1: case GL_CLIP_PLANE0 + 2: case GL_CLIP_PLANE0 + 3:
        case GL_CLIP_PLANE0 + 4: case GL_CLIP_PLANE0 + 5: case GL_CLIP_PLANE0 + 6: case GL_CLIP_PLANE0 + 7:
            return &ctx.fragment_ops.clip.enabled[cap - GL_CLIP_PLANE0];
        case GL_AUTO_NORMAL: return &ctx.eval.auto_normal;
        case GL_COLOR_SUM: return &ctx.color_sum_enabled;
        default:
            // Evaluator maps: GL_MAP1_COLOR_4 .. GL_MAP1_VERTEX_4 and the MAP2 range.
            if (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4) return &ctx.eval.map1_enabled[cap - GL_MAP1_COLOR_4];
            if (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4) return &ctx.eval.map2_enabled[cap - GL_MAP2_COLOR_4];
            return texture_capability(ctx, cap);  // per-unit texturing enables (api/gl_texture.cpp)
    }
}

void track_color_material(Context& ctx);  // gl_lighting.cpp

}  // namespace fixpipe::api

namespace {

void set_capability(GLenum cap, bool value) {
    FIXPIPE_COMPILE_INTO_LIST(set_capability(cap, value));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    bool* flag = fixpipe::api::capability(*ctx, cap);
    if (!flag) return error(ctx, GL_INVALID_ENUM);
    *flag = value;
    // Enabling GL_COLOR_MATERIAL copies the current colour into the tracked material terms at once.
    if (cap == GL_COLOR_MATERIAL && value) fixpipe::api::track_color_material(*ctx);  // gl_lighting.cpp
}

bool decode_compare(GLenum func, CompareFunc& out) {
    if (func < GL_NEVER || func > GL_ALWAYS) return false;
    out = static_cast<CompareFunc>(func - GL_NEVER);
    return true;
}

bool decode_face(GLenum face, FaceSet& out) {
    switch (face) {
        case GL_FRONT: out = FaceSet::Front; return true;
        case GL_BACK: out = FaceSet::Back; return true;
        case GL_FRONT_AND_BACK: out = FaceSet::FrontAndBack; return true;
        default: return false;
    }
}

double clamp01(double v) { return std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0); }
float clamp01f(float v) { return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f); }

void set_pixel_store(GLenum pname, double value) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    const bool is_pack = pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT;
    const bool is_unpack = pname >= GL_UNPACK_SWAP_BYTES && pname <= GL_UNPACK_ALIGNMENT;
    PixelStoreState* ps = is_pack ? &ctx->pack : is_unpack ? &ctx->unpack : nullptr;
    if (pname == GL_PACK_IMAGE_HEIGHT || pname == GL_PACK_SKIP_IMAGES) ps = &ctx->pack;
    if (pname == GL_UNPACK_IMAGE_HEIGHT || pname == GL_UNPACK_SKIP_IMAGES) ps = &ctx->unpack;
    if (!ps) return error(ctx, GL_INVALID_ENUM);
    const int v = static_cast<int>(std::lround(value));
    switch (pname) {
        case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: ps->swap_bytes = value != 0; return;
        case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: ps->lsb_first = value != 0; return;
        case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
            if (v != 1 && v != 2 && v != 4 && v != 8) return error(ctx, GL_INVALID_VALUE);
            ps->alignment = v;
            return;
        default: break;
    }
    if (v < 0) return error(ctx, GL_INVALID_VALUE);
    switch (pname) {
        case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: ps->row_length = v; return;
        case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: ps->skip_pixels = v; return;
        case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS: ps->skip_rows = v; return;
        case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT: ps->image_height = v; return;
        case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES: ps->skip_images = v; return;
        default: return error(ctx, GL_INVALID_ENUM);
    }
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glEnable(GLenum cap) { set_capability(cap, true); }
GLAPI void GLAPIENTRY glDisable(GLenum cap) { set_capability(cap, false); }

GLAPI GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return GL_FALSE;
    if (const ArrayPointer* array = fixpipe::api::find_client_array(*ctx, cap)) return array->enabled ? GL_TRUE : GL_FALSE;
    bool* flag = fixpipe::api::capability(*ctx, cap);
    if (!flag) {
        error(ctx, GL_INVALID_ENUM);
        return GL_FALSE;
    }
    return *flag ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glShadeModel(GLenum mode) {
    FIXPIPE_COMPILE_INTO_LIST(glShadeModel(mode));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (mode == GL_FLAT) ctx->raster.shade_model = ShadeModel::Flat;
    else if (mode == GL_SMOOTH) ctx->raster.shade_model = ShadeModel::Smooth;
    else error(ctx, GL_INVALID_ENUM);
}

GLAPI void GLAPIENTRY glFrontFace(GLenum mode) {
    FIXPIPE_COMPILE_INTO_LIST(glFrontFace(mode));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (mode == GL_CCW) ctx->raster.front_face_ccw = true;
    else if (mode == GL_CW) ctx->raster.front_face_ccw = false;
    else error(ctx, GL_INVALID_ENUM);
}

GLAPI void GLAPIENTRY glCullFace(GLenum mode) {
    FIXPIPE_COMPILE_INTO_LIST(glCullFace(mode));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    FaceSet f;
    if (!decode_face(mode, f)) return error(ctx, GL_INVALID_ENUM);
    ctx->raster.cull_face = f;
}

GLAPI void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
    FIXPIPE_COMPILE_INTO_LIST(glPolygonMode(face, mode));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    FaceSet f;
    PolygonMode m;
    if (!decode_face(face, f)) return error(ctx, GL_INVALID_ENUM);
    switch (mode) {
        case GL_POINT: m = PolygonMode::Point; break;
        case GL_LINE: m = PolygonMode::Line; break;
        case GL_FILL: m = PolygonMode::Fill; break;
        default: return error(ctx, GL_INVALID_ENUM);
    }
    if (f != FaceSet::Back) ctx->raster.polygon_mode_front = m;
    if (f != FaceSet::Front) ctx->raster.polygon_mode_back = m;
}

GLAPI void GLAPIENTRY glPointSize(GLfloat size) {
    FIXPIPE_COMPILE_INTO_LIST(glPointSize(size));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    // Only size <= 0 is an error: a NaN is stored as it is (GL 1.5 section 2.1.1 leaves it
    // unspecified; Mesa keeps it) and draws as size 1 (src/api/draw_dispatch.cpp), as on Mesa.
    if (size <= 0.0f) return error(ctx, GL_INVALID_VALUE);
    ctx->raster.point_size = size;
}

GLAPI void GLAPIENTRY glLineWidth(GLfloat width) {
    FIXPIPE_COMPILE_INTO_LIST(glLineWidth(width));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (width <= 0.0f) return error(ctx, GL_INVALID_VALUE);  // a NaN is kept, as glPointSize's
    ctx->raster.line_width = width;
}

GLAPI void GLAPIENTRY glDepthFunc(GLenum func) {
    FIXPIPE_COMPILE_INTO_LIST(glDepthFunc(func));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    CompareFunc f;
    if (!decode_compare(func, f)) return error(ctx, GL_INVALID_ENUM);
    ctx->depth.func = f;
}

GLAPI void GLAPIENTRY glDepthMask(GLboolean flag) {
    FIXPIPE_COMPILE_INTO_LIST(glDepthMask(flag));
    if (Context* ctx = context_outside_begin_end()) ctx->depth.write_mask = flag != GL_FALSE;
}

GLAPI void GLAPIENTRY glClearDepth(GLclampd depth) {
    FIXPIPE_COMPILE_INTO_LIST(glClearDepth(depth));
    if (Context* ctx = context_outside_begin_end()) ctx->depth.clear_value = clamp01(depth);
}

GLAPI void GLAPIENTRY glDepthRange(GLclampd near_val, GLclampd far_val) {
    FIXPIPE_COMPILE_INTO_LIST(glDepthRange(near_val, far_val));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    ctx->depth.range_near = clamp01(near_val);
    ctx->depth.range_far = clamp01(far_val);
}

GLAPI void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
    FIXPIPE_COMPILE_INTO_LIST(glClearColor(r, g, b, a));
    if (Context* ctx = context_outside_begin_end()) ctx->color.clear_value = {clamp01f(r), clamp01f(g), clamp01f(b), clamp01f(a)};
}

GLAPI void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
    FIXPIPE_COMPILE_INTO_LIST(glColorMask(r, g, b, a));
    if (Context* ctx = context_outside_begin_end()) ctx->color.write_mask = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
}

GLAPI void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
    FIXPIPE_COMPILE_INTO_LIST(glScissor(x, y, width, height));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (width < 0 || height < 0) return error(ctx, GL_INVALID_VALUE);
    ctx->scissor = {x, y, width, height};
}

GLAPI void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    FIXPIPE_COMPILE_INTO_LIST(glViewport(x, y, width, height));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (width < 0 || height < 0) return error(ctx, GL_INVALID_VALUE);
    // Sizes clamp to GL_MAX_VIEWPORT_DIMS; the origin to Mesa's viewport bounds, which keeps
    // window coordinates inside the rasterizer's fixed-point range.
    const int bound = limits::kMaxViewportDim;
    ctx->viewport = {std::clamp(x, -bound, bound - 1), std::clamp(y, -bound, bound - 1), std::min(width, bound),
                     std::min(height, bound)};
}

GLAPI void GLAPIENTRY glHint(GLenum target, GLenum mode) {
    FIXPIPE_COMPILE_INTO_LIST(glHint(target, mode));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return error(ctx, GL_INVALID_ENUM);
    switch (target) {
        case GL_PERSPECTIVE_CORRECTION_HINT: ctx->hints.perspective_correction = mode; break;
        case GL_POINT_SMOOTH_HINT: ctx->hints.point_smooth = mode; break;
        case GL_LINE_SMOOTH_HINT: ctx->hints.line_smooth = mode; break;
        case GL_POLYGON_SMOOTH_HINT: ctx->hints.polygon_smooth = mode; break;
        case GL_FOG_HINT: ctx->hints.fog = mode; break;
        default: error(ctx, GL_INVALID_ENUM);
    }
}

GLAPI void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) { set_pixel_store(pname, param); }
GLAPI void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) { set_pixel_store(pname, param); }

// Rendering is deferred (raster/scene.hpp): both draw everything binned, so that the pixels are
// in the caller's buffer when they return.
GLAPI void GLAPIENTRY glFlush(void) {
    if (Context* ctx = context_outside_begin_end()) fixpipe::api::flush_rendering(*ctx);
}
GLAPI void GLAPIENTRY glFinish(void) {
    if (Context* ctx = context_outside_begin_end()) fixpipe::api::flush_rendering(*ctx);
}

}  // extern "C"
