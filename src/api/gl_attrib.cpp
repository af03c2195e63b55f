// Attribute stacks (GL 1.5 section 6.1.14): glPushAttrib/glPopAttrib save and restore groups of
// server state, glPushClientAttrib/glPopClientAttrib the client state. A frame copies the typed
// state of every group it names; pop restores exactly those groups.
#include <vector>

#include "api/api_support.hpp"

using namespace fixpipe;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;

namespace fixpipe::api {
bool* capability(Context& ctx, GLenum cap);  // gl_state.cpp
}

namespace {

// Every capability glEnable controls, except the per-unit texturing ones (handled per unit).
constexpr GLenum kCapabilities[] = {
    GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_DITHER, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_POINT_SMOOTH,
    GL_LINE_SMOOTH, GL_POLYGON_SMOOTH, GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5,
    GL_LIGHT6, GL_LIGHT7, GL_BLEND, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_FOG, GL_COLOR_MATERIAL, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_COLOR_LOGIC_OP, GL_LINE_STIPPLE, GL_POLYGON_STIPPLE,
    GL_CLIP_PLANE0, GL_CLIP_PLANE0 + 1, GL_CLIP_PLANE0 + 2, GL_CLIP_PLANE0 + 3, GL_CLIP_PLANE0 + 4,
    GL_CLIP_PLANE0 + 5, GL_CLIP_PLANE0 + 6, GL_CLIP_PLANE0 + 7, GL_COLOR_SUM, GL_AUTO_NORMAL};
constexpr GLenum kUnitCapabilities[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
                                        GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};

void save_enables(Context& ctx, std::vector<bool>& out) {
    out.clear();
    for (GLenum cap : kCapabilities) out.push_back(*fixpipe::api::capability(ctx, cap));
    const int active = ctx.active_texture;
    for (int u = 0; u < limits::kTextureUnits; ++u) {
        ctx.active_texture = u;
        for (GLenum cap : kUnitCapabilities) out.push_back(*fixpipe::api::capability(ctx, cap));
    }
    ctx.active_texture = active;
}

void restore_enables(Context& ctx, const std::vector<bool>& in) {
    std::size_t i = 0;
    for (GLenum cap : kCapabilities) *fixpipe::api::capability(ctx, cap) = in[i++];
    const int active = ctx.active_texture;
    for (int u = 0; u < limits::kTextureUnits; ++u) {
        ctx.active_texture = u;
        for (GLenum cap : kUnitCapabilities) *fixpipe::api::capability(ctx, cap) = in[i++];
    }
    ctx.active_texture = active;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glPushAttrib(GLbitfield mask) {
    FIXPIPE_COMPILE_INTO_LIST(glPushAttrib(mask));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    AttribStacks& st = ctx->attrib;
    if (static_cast<int>(st.server.size()) >= limits::kMaxAttribStackDepth) return error(ctx, GL_STACK_OVERFLOW);
    AttribFrame f;
    f.mask = mask;
    // Everything is copied (cheap, small structs); pop restores only the groups in the mask.
    f.current = ctx->current;
    f.fog_coord = ctx->fragment_ops.current_fog_coord;
    f.raster_pos = ctx->fragment_ops.raster_pos;
    f.raster = ctx->raster;
    f.depth = ctx->depth;
    f.color = ctx->color;
    f.scissor_enabled = ctx->scissor_enabled;
    f.scissor = ctx->scissor;
    f.hints = ctx->hints;
    f.viewport = ctx->viewport;
    f.matrix_mode = ctx->matrix_mode;
    f.lighting = ctx->lighting;
    f.lighting.vertex_materials.clear();
    f.ops = ctx->fragment_ops;
    f.units = ctx->texture.unit;
    f.active_texture = ctx->active_texture;
    f.list_base = ctx->lists.base;
    const EvaluatorState& e = ctx->eval;
    f.map1_enabled = e.map1_enabled;
    f.map2_enabled = e.map2_enabled;
    f.auto_normal = e.auto_normal;
    f.grid_un = e.grid_un; f.grid_vn = e.grid_vn;
    f.grid1_un = e.grid1_un; f.grid1_u1 = e.grid1_u1; f.grid1_u2 = e.grid1_u2;
    f.grid_u1 = e.grid_u1; f.grid_u2 = e.grid_u2; f.grid_v1 = e.grid_v1; f.grid_v2 = e.grid_v2;
    save_enables(*ctx, f.enables);
    st.server.push_back(std::move(f));
}

GLAPI void GLAPIENTRY glPopAttrib(void) {
    FIXPIPE_COMPILE_INTO_LIST(glPopAttrib());
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    AttribStacks& st = ctx->attrib;
    if (st.server.empty()) return error(ctx, GL_STACK_UNDERFLOW);
    const AttribFrame f = std::move(st.server.back());
    st.server.pop_back();
    const GLbitfield m = f.mask;
    Context& c = *ctx;
    // GL_ENABLE_BIT first, so groups that also hold an enable (e.g. GL_DEPTH_BUFFER_BIT) win.
    if (m & GL_ENABLE_BIT) restore_enables(c, f.enables);
    if (m & GL_CURRENT_BIT) {
        c.current = f.current;
        c.fragment_ops.current_fog_coord = f.fog_coord;
        c.fragment_ops.raster_pos = f.raster_pos;
    }
    if (m & GL_POINT_BIT) {
        c.raster.point_size = f.raster.point_size;
        c.raster.point_smooth = f.raster.point_smooth;
    }
    if (m & GL_LINE_BIT) {
        c.raster.line_width = f.raster.line_width;
        c.raster.line_smooth = f.raster.line_smooth;
        c.fragment_ops.stipple.line_enabled = f.ops.stipple.line_enabled;
        c.fragment_ops.stipple.line_factor = f.ops.stipple.line_factor;
        c.fragment_ops.stipple.line_pattern = f.ops.stipple.line_pattern;
    }
    if (m & GL_POLYGON_BIT) {
        c.raster.cull_enabled = f.raster.cull_enabled;
        c.raster.cull_face = f.raster.cull_face;
        c.raster.front_face_ccw = f.raster.front_face_ccw;
        c.raster.polygon_mode_front = f.raster.polygon_mode_front;
        c.raster.polygon_mode_back = f.raster.polygon_mode_back;
        c.raster.polygon_smooth = f.raster.polygon_smooth;
        c.fragment_ops.offset = f.ops.offset;
        c.fragment_ops.stipple.polygon_enabled = f.ops.stipple.polygon_enabled;
    }
    if (m & GL_POLYGON_STIPPLE_BIT) c.fragment_ops.stipple.polygon_pattern = f.ops.stipple.polygon_pattern;
    if (m & GL_PIXEL_MODE_BIT) c.fragment_ops.pixel = f.ops.pixel;
    if (m & GL_LIGHTING_BIT) {
        std::vector<MaterialPair> per_vertex = std::move(c.lighting.vertex_materials);
        c.lighting = f.lighting;
        c.lighting.vertex_materials = std::move(per_vertex);
        c.raster.shade_model = f.raster.shade_model;
    }
    if (m & GL_FOG_BIT) c.fragment_ops.fog = f.ops.fog;
    if (m & GL_DEPTH_BUFFER_BIT) {
        c.depth.func = f.depth.func;
        c.depth.clear_value = f.depth.clear_value;
        c.depth.write_mask = f.depth.write_mask;
    }
    if (m & GL_STENCIL_BUFFER_BIT) c.fragment_ops.stencil = f.ops.stencil;
    if (m & GL_VIEWPORT_BIT) {
        c.viewport = f.viewport;
        c.depth.range_near = f.depth.range_near;
        c.depth.range_far = f.depth.range_far;
    }
    if (m & GL_TRANSFORM_BIT) {
        c.matrix_mode = f.matrix_mode;
        c.fragment_ops.clip.plane = f.ops.clip.plane;
    }
    if (m & GL_COLOR_BUFFER_BIT) {
        c.fragment_ops.alpha = f.ops.alpha;
        c.fragment_ops.blend = f.ops.blend;
        c.fragment_ops.logic.op = f.ops.logic.op;
        c.color.clear_value = f.color.clear_value;
        c.color.write_mask = f.color.write_mask;
    }
    if (m & GL_ACCUM_BUFFER_BIT) c.color.accum_clear_value = f.color.accum_clear_value;
    if (m & (GL_EVAL_BIT | GL_ENABLE_BIT)) {  // the map enables and GL_AUTO_NORMAL belong to both
        c.eval.map1_enabled = f.map1_enabled;
        c.eval.map2_enabled = f.map2_enabled;
        c.eval.auto_normal = f.auto_normal;
    }
    if (m & GL_EVAL_BIT) {
        EvaluatorState& e = c.eval;
        e.grid_un = f.grid_un; e.grid_vn = f.grid_vn;
        e.grid1_un = f.grid1_un; e.grid1_u1 = f.grid1_u1; e.grid1_u2 = f.grid1_u2;
        e.grid_u1 = f.grid_u1; e.grid_u2 = f.grid_u2; e.grid_v1 = f.grid_v1; e.grid_v2 = f.grid_v2;
    }
    if (m & GL_HINT_BIT) c.hints = f.hints;
    if (m & GL_SCISSOR_BIT) c.scissor = f.scissor;
    if (m & GL_LIST_BIT) c.lists.base = f.list_base;
    if (m & GL_TEXTURE_BIT) {
        // Unit state: enables, bindings, environment and coordinate generation.
        c.texture.unit = f.units;
        c.active_texture = f.active_texture;
    }
    // The enables that belong to a group come back with it even without GL_ENABLE_BIT
    // (GL 1.5 table 6.x: each state variable's attribute group).
    struct GroupEnables { GLbitfield bit; std::initializer_list<GLenum> caps; };
    static const GroupEnables kGroups[] = {
        {GL_DEPTH_BUFFER_BIT, {GL_DEPTH_TEST}},
        {GL_COLOR_BUFFER_BIT, {GL_ALPHA_TEST, GL_BLEND, GL_DITHER, GL_COLOR_LOGIC_OP}},
        {GL_STENCIL_BUFFER_BIT, {GL_STENCIL_TEST}},
        {GL_FOG_BIT, {GL_FOG}},
        {GL_LIGHTING_BIT, {GL_LIGHTING, GL_COLOR_MATERIAL, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4,
                           GL_LIGHT5, GL_LIGHT6, GL_LIGHT7}},
        {GL_POLYGON_BIT, {GL_CULL_FACE, GL_POLYGON_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
                          GL_POLYGON_OFFSET_POINT, GL_POLYGON_STIPPLE}},
        {GL_LINE_BIT, {GL_LINE_SMOOTH, GL_LINE_STIPPLE}},
        {GL_POINT_BIT, {GL_POINT_SMOOTH}},
        {GL_SCISSOR_BIT, {GL_SCISSOR_TEST}},
        {GL_TRANSFORM_BIT, {GL_NORMALIZE, GL_RESCALE_NORMAL, GL_CLIP_PLANE0, GL_CLIP_PLANE0 + 1, GL_CLIP_PLANE0 + 2,
                            GL_CLIP_PLANE0 + 3, GL_CLIP_PLANE0 + 4, GL_CLIP_PLANE0 + 5, GL_CLIP_PLANE0 + 6,
                            GL_CLIP_PLANE0 + 7}},
    };
    for (const GroupEnables& g : kGroups) {
        if (!(m & g.bit)) continue;
        for (GLenum cap : g.caps)
            for (std::size_t i = 0; i < std::size(kCapabilities); ++i)
                if (kCapabilities[i] == cap) *fixpipe::api::capability(c, cap) = f.enables[i];
    }
}

GLAPI void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    AttribStacks& st = ctx->attrib;
    if (static_cast<int>(st.client.size()) >= limits::kMaxAttribStackDepth) return error(ctx, GL_STACK_OVERFLOW);
    ClientFrame f;
    f.mask = mask;
    f.pack = ctx->pack;
    f.unpack = ctx->unpack;
    f.arrays = ctx->arrays;
    f.array_buffer = ctx->buffers.array_buffer;
    f.element_array_buffer = ctx->buffers.element_array_buffer;
    f.client_active = ctx->texture.client_active;
    st.client.push_back(f);
}

GLAPI void GLAPIENTRY glPopClientAttrib(void) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    AttribStacks& st = ctx->attrib;
    if (st.client.empty()) return error(ctx, GL_STACK_UNDERFLOW);
    const ClientFrame f = st.client.back();
    st.client.pop_back();
    if (f.mask & GL_CLIENT_PIXEL_STORE_BIT) {
        ctx->pack = f.pack;
        ctx->unpack = f.unpack;
    }
    if (f.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
        ctx->arrays = f.arrays;
        ctx->buffers.array_buffer = f.array_buffer;
        ctx->buffers.element_array_buffer = f.element_array_buffer;
        ctx->texture.client_active = f.client_active;
    }
}

}  // extern "C"
