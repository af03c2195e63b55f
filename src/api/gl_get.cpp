// Queries: glGetError, glGetString and glGet{Boolean,Integer,Float,Double}v (GL 1.5 section 6.1),
// with the spec's conversions between the four types.
#include <cmath>
#include <cstring>

#include "api/api_support.hpp"
#include "api/fragment_dispatch.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;
using fixpipe::api::saturating_cast;

namespace fixpipe::api {
bool* capability(Context& ctx, GLenum cap);
}

namespace {

// One queried state variable: up to 16 values of one kind.
struct StateValue {
    enum class Kind { Boolean, Integer, Float, Normalized };  // Normalized: colours etc., mapped linearly to ints
    Kind kind = Kind::Integer;
    int count = 0;
    double v[16] = {};

    void set_ints(std::initializer_list<long long> xs) { kind = Kind::Integer; count = 0; for (auto x : xs) v[count++] = static_cast<double>(x); }
    void set_floats(std::initializer_list<double> xs, Kind k = Kind::Float) { kind = k; count = 0; for (auto x : xs) v[count++] = x; }
    void set_bool(bool b) { kind = Kind::Boolean; count = 1; v[0] = b ? 1 : 0; }
    void set_bools(std::initializer_list<bool> xs) { kind = Kind::Boolean; count = 0; for (auto x : xs) v[count++] = x ? 1 : 0; }
    void set_matrix(const Matrix& m) { kind = Kind::Float; count = 16; for (int i = 0; i < 16; ++i) v[i] = m.m[i]; }
};

GLenum compare_enum(CompareFunc f) { return GL_NEVER + static_cast<GLenum>(f); }
GLenum face_enum(FaceSet f) { return f == FaceSet::Front ? GL_FRONT : f == FaceSet::Back ? GL_BACK : GL_FRONT_AND_BACK; }
GLenum polygon_mode_enum(PolygonMode m) { return m == PolygonMode::Point ? GL_POINT : m == PolygonMode::Line ? GL_LINE : GL_FILL; }

// Vertex-array and buffer-object state (tables 6.6-6.9).
bool query_client_arrays(Context& c, GLenum pname, StateValue& out) {
    const ClientArrays& a = c.arrays;
    const ArrayPointer& tex = a.texcoord[c.texture.client_active];
    auto array = [&](const ArrayPointer& p, int what) {
        switch (what) {
            case 0: out.set_bool(p.enabled); break;
            case 1: out.set_ints({p.size}); break;
            case 2: out.set_ints({p.type_enum}); break;
            case 3: out.set_ints({p.stride}); break;
            default: out.set_ints({p.buffer}); break;
        }
        return true;
    };
    switch (pname) {
        case GL_VERTEX_ARRAY: return array(a.vertex, 0);
        case GL_VERTEX_ARRAY_SIZE: return array(a.vertex, 1);
        case GL_VERTEX_ARRAY_TYPE: return array(a.vertex, 2);
        case GL_VERTEX_ARRAY_STRIDE: return array(a.vertex, 3);
        case GL_VERTEX_ARRAY_BUFFER_BINDING: return array(a.vertex, 4);
        case GL_NORMAL_ARRAY: return array(a.normal, 0);
        case GL_NORMAL_ARRAY_TYPE: return array(a.normal, 2);
        case GL_NORMAL_ARRAY_STRIDE: return array(a.normal, 3);
        case GL_NORMAL_ARRAY_BUFFER_BINDING: return array(a.normal, 4);
        case GL_COLOR_ARRAY: return array(a.color, 0);
        case GL_COLOR_ARRAY_SIZE: return array(a.color, 1);
        case GL_COLOR_ARRAY_TYPE: return array(a.color, 2);
        case GL_COLOR_ARRAY_STRIDE: return array(a.color, 3);
        case GL_COLOR_ARRAY_BUFFER_BINDING: return array(a.color, 4);
        case GL_SECONDARY_COLOR_ARRAY: return array(a.secondary_color, 0);
        case GL_SECONDARY_COLOR_ARRAY_SIZE: return array(a.secondary_color, 1);
        case GL_SECONDARY_COLOR_ARRAY_TYPE: return array(a.secondary_color, 2);
        case GL_SECONDARY_COLOR_ARRAY_STRIDE: return array(a.secondary_color, 3);
        case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: return array(a.secondary_color, 4);
        case GL_INDEX_ARRAY: return array(a.index, 0);
        case GL_INDEX_ARRAY_TYPE: return array(a.index, 2);
        case GL_INDEX_ARRAY_STRIDE: return array(a.index, 3);
        case GL_INDEX_ARRAY_BUFFER_BINDING: return array(a.index, 4);
        case GL_FOG_COORD_ARRAY: return array(a.fog_coord, 0);
        case GL_FOG_COORD_ARRAY_TYPE: return array(a.fog_coord, 2);
        case GL_FOG_COORD_ARRAY_STRIDE: return array(a.fog_coord, 3);
        case GL_FOG_COORD_ARRAY_BUFFER_BINDING: return array(a.fog_coord, 4);
        case GL_EDGE_FLAG_ARRAY: return array(a.edge_flag, 0);
        case GL_EDGE_FLAG_ARRAY_STRIDE: return array(a.edge_flag, 3);
        case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: return array(a.edge_flag, 4);
        case GL_TEXTURE_COORD_ARRAY: return array(tex, 0);
        case GL_TEXTURE_COORD_ARRAY_SIZE: return array(tex, 1);
        case GL_TEXTURE_COORD_ARRAY_TYPE: return array(tex, 2);
        case GL_TEXTURE_COORD_ARRAY_STRIDE: return array(tex, 3);
        case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: return array(tex, 4);
        case GL_ARRAY_BUFFER_BINDING: out.set_ints({c.buffers.array_buffer}); return true;
        case GL_ELEMENT_ARRAY_BUFFER_BINDING: out.set_ints({c.buffers.element_array_buffer}); return true;
        case GL_RENDER_MODE: out.set_ints({c.select_feedback.mode == RenderMode::Select ? GL_SELECT : c.select_feedback.mode == RenderMode::Feedback ? GL_FEEDBACK : GL_RENDER}); return true;
        case GL_NAME_STACK_DEPTH: out.set_ints({c.select_feedback.name_depth}); return true;
        case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
            out.set_ints({c.framebuffer.accum.present ? 16 : 0}); return true;
        case GL_ACCUM_CLEAR_VALUE: { const auto& v = c.color.accum_clear_value; out.set_floats({v[0], v[1], v[2], v[3]}, StateValue::Kind::Normalized); return true; }
        case GL_ATTRIB_STACK_DEPTH: out.set_ints({static_cast<long long>(c.attrib.server.size())}); return true;
        case GL_CLIENT_ATTRIB_STACK_DEPTH: out.set_ints({static_cast<long long>(c.attrib.client.size())}); return true;
        // Display lists (table 6.31).
        case GL_LIST_BASE: out.set_ints({c.lists.base}); return true;
        case GL_LIST_INDEX: out.set_ints({c.lists.building ? c.lists.building_name : 0}); return true;
        case GL_LIST_MODE: out.set_ints({c.lists.building ? (c.lists.execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE) : 0}); return true;
        default: return false;
    }
}

bool query(Context& c, GLenum pname, StateValue& out) {
    const Framebuffer& fb = c.framebuffer;
    const bool has_alpha = fb.color.has_alpha();
    switch (pname) {
        // Transformation
        case GL_MATRIX_MODE: out.set_ints({c.matrix_mode == MatrixMode::Modelview ? GL_MODELVIEW : c.matrix_mode == MatrixMode::Projection ? GL_PROJECTION : GL_TEXTURE}); return true;
        case GL_MODELVIEW_MATRIX: out.set_matrix(c.modelview.top()); return true;
        case GL_PROJECTION_MATRIX: out.set_matrix(c.projection.top()); return true;
        case GL_TEXTURE_MATRIX: out.set_matrix(c.texture_matrix[c.active_texture].top()); return true;
        case GL_TRANSPOSE_MODELVIEW_MATRIX: out.set_matrix(transpose(c.modelview.top())); return true;
        case GL_TRANSPOSE_PROJECTION_MATRIX: out.set_matrix(transpose(c.projection.top())); return true;
        case GL_TRANSPOSE_TEXTURE_MATRIX: out.set_matrix(transpose(c.texture_matrix[c.active_texture].top())); return true;
        case GL_MODELVIEW_STACK_DEPTH: out.set_ints({c.modelview.depth()}); return true;
        case GL_PROJECTION_STACK_DEPTH: out.set_ints({c.projection.depth()}); return true;
        case GL_TEXTURE_STACK_DEPTH: out.set_ints({c.texture_matrix[c.active_texture].depth()}); return true;
        case GL_VIEWPORT: out.set_ints({c.viewport.x, c.viewport.y, c.viewport.width, c.viewport.height}); return true;
        case GL_DEPTH_RANGE: out.set_floats({c.depth.range_near, c.depth.range_far}, StateValue::Kind::Normalized); return true;
        case GL_NORMALIZE: out.set_bool(c.normalize); return true;
        case GL_RESCALE_NORMAL: out.set_bool(c.rescale_normal); return true;
        // Current values
        case GL_CURRENT_COLOR: out.set_floats({c.current.color[0], c.current.color[1], c.current.color[2], c.current.color[3]}, StateValue::Kind::Normalized); return true;
        case GL_CURRENT_NORMAL: out.set_floats({c.current.normal[0], c.current.normal[1], c.current.normal[2]}, StateValue::Kind::Normalized); return true;
        case GL_CURRENT_TEXTURE_COORDS: { const auto& t = c.current.texcoord[c.active_texture]; out.set_floats({t[0], t[1], t[2], t[3]}); return true; }
        case GL_EDGE_FLAG: out.set_bool(c.current.edge_flag); return true;
        case GL_CURRENT_SECONDARY_COLOR: { const auto& v = c.current.secondary_color; out.set_floats({v[0], v[1], v[2], v[3]}, StateValue::Kind::Normalized); return true; }
        // Rasterization
        case GL_SHADE_MODEL: out.set_ints({c.raster.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH}); return true;
        // Lighting (table 6.10; lights and materials are glGetLight / glGetMaterial)
        case GL_LIGHT_MODEL_AMBIENT: { const auto& a = c.lighting.model_ambient; out.set_floats({a[0], a[1], a[2], a[3]}, StateValue::Kind::Normalized); return true; }
        case GL_LIGHT_MODEL_LOCAL_VIEWER: out.set_bool(c.lighting.local_viewer); return true;
        case GL_LIGHT_MODEL_TWO_SIDE: out.set_bool(c.lighting.two_side); return true;
        case GL_LIGHT_MODEL_COLOR_CONTROL: out.set_ints({c.lighting.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR}); return true;
        case GL_COLOR_MATERIAL_FACE: { const MaterialFaces f = c.lighting.color_material_faces; out.set_ints({f == MaterialFaces::Front ? GL_FRONT : f == MaterialFaces::Back ? GL_BACK : GL_FRONT_AND_BACK}); return true; }
        case GL_COLOR_MATERIAL_PARAMETER: {
            static constexpr GLenum kModes[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
            out.set_ints({kModes[static_cast<int>(c.lighting.color_material_mode)]});
            return true;
        }
        case GL_FRONT_FACE: out.set_ints({c.raster.front_face_ccw ? GL_CCW : GL_CW}); return true;
        case GL_CULL_FACE_MODE: out.set_ints({face_enum(c.raster.cull_face)}); return true;
        case GL_POLYGON_MODE: out.set_ints({polygon_mode_enum(c.raster.polygon_mode_front), polygon_mode_enum(c.raster.polygon_mode_back)}); return true;
        case GL_POINT_SIZE: out.set_floats({c.raster.point_size}); return true;
        case GL_LINE_WIDTH: out.set_floats({c.raster.line_width}); return true;
        case GL_POINT_SIZE_RANGE: case GL_LINE_WIDTH_RANGE: out.set_floats({1.0, 255.0}); return true;
        case GL_ALIASED_POINT_SIZE_RANGE: case GL_ALIASED_LINE_WIDTH_RANGE: out.set_floats({1.0, 255.0}); return true;
        // Stored as a float, as Mesa does, so glGetDoublev reports the float 0.1f exactly.
        case GL_POINT_SIZE_GRANULARITY: case GL_LINE_WIDTH_GRANULARITY: out.set_floats({static_cast<double>(0.1f)}); return true;
        // Pixel operations
        case GL_DEPTH_FUNC: out.set_ints({compare_enum(c.depth.func)}); return true;
        case GL_DEPTH_WRITEMASK: out.set_bool(c.depth.write_mask); return true;
        case GL_DEPTH_CLEAR_VALUE: out.set_floats({c.depth.clear_value}, StateValue::Kind::Normalized); return true;
        case GL_COLOR_CLEAR_VALUE: { const auto& v = c.color.clear_value; out.set_floats({v[0], v[1], v[2], v[3]}, StateValue::Kind::Normalized); return true; }
        case GL_COLOR_WRITEMASK: { const auto& m = c.color.write_mask; out.set_bools({m[0], m[1], m[2], m[3]}); return true; }
        case GL_SCISSOR_BOX: out.set_ints({c.scissor.x, c.scissor.y, c.scissor.width, c.scissor.height}); return true;
        // Per-fragment operations (issue 6; enum mappings in api/fragment_dispatch.cpp)
        case GL_BLEND_SRC: case GL_BLEND_SRC_RGB: out.set_ints({api::blend_factor_enum(c.fragment_ops.blend.src_rgb)}); return true;
        case GL_BLEND_DST: case GL_BLEND_DST_RGB: out.set_ints({api::blend_factor_enum(c.fragment_ops.blend.dst_rgb)}); return true;
        case GL_BLEND_SRC_ALPHA: out.set_ints({api::blend_factor_enum(c.fragment_ops.blend.src_alpha)}); return true;
        case GL_BLEND_DST_ALPHA: out.set_ints({api::blend_factor_enum(c.fragment_ops.blend.dst_alpha)}); return true;
        case GL_BLEND_EQUATION_RGB: out.set_ints({api::blend_equation_enum(c.fragment_ops.blend.eq_rgb)}); return true;
        case GL_BLEND_EQUATION_ALPHA: out.set_ints({api::blend_equation_enum(c.fragment_ops.blend.eq_alpha)}); return true;
        case GL_BLEND_COLOR: { const auto& v = c.fragment_ops.blend.color; out.set_floats({v[0], v[1], v[2], v[3]}, StateValue::Kind::Normalized); return true; }
        case GL_ALPHA_TEST_FUNC: out.set_ints({compare_enum(c.fragment_ops.alpha.func)}); return true;
        case GL_ALPHA_TEST_REF: out.set_floats({c.fragment_ops.alpha.ref}, StateValue::Kind::Normalized); return true;
        case GL_LOGIC_OP_MODE: out.set_ints({GL_CLEAR + static_cast<int>(c.fragment_ops.logic.op)}); return true;
        case GL_STENCIL_FUNC: out.set_ints({compare_enum(c.fragment_ops.stencil.front.func)}); return true;
        case GL_STENCIL_REF: out.set_ints({api::stencil_ref_clamped(c, c.fragment_ops.stencil.front.ref)}); return true;
        case GL_STENCIL_VALUE_MASK: out.set_ints({static_cast<std::int32_t>(c.fragment_ops.stencil.front.value_mask)}); return true;
        case GL_STENCIL_WRITEMASK: out.set_ints({static_cast<std::int32_t>(c.fragment_ops.stencil.front.write_mask)}); return true;
        case GL_STENCIL_FAIL: out.set_ints({api::stencil_op_enum(c.fragment_ops.stencil.front.fail)}); return true;
        case GL_STENCIL_PASS_DEPTH_FAIL: out.set_ints({api::stencil_op_enum(c.fragment_ops.stencil.front.zfail)}); return true;
        case GL_STENCIL_PASS_DEPTH_PASS: out.set_ints({api::stencil_op_enum(c.fragment_ops.stencil.front.zpass)}); return true;
        case GL_STENCIL_BACK_FUNC: out.set_ints({compare_enum(c.fragment_ops.stencil.back.func)}); return true;
        case GL_STENCIL_BACK_REF: out.set_ints({api::stencil_ref_clamped(c, c.fragment_ops.stencil.back.ref)}); return true;
        case GL_STENCIL_BACK_VALUE_MASK: out.set_ints({static_cast<std::int32_t>(c.fragment_ops.stencil.back.value_mask)}); return true;
        case GL_STENCIL_BACK_WRITEMASK: out.set_ints({static_cast<std::int32_t>(c.fragment_ops.stencil.back.write_mask)}); return true;
        case GL_STENCIL_BACK_FAIL: out.set_ints({api::stencil_op_enum(c.fragment_ops.stencil.back.fail)}); return true;
        case GL_STENCIL_BACK_PASS_DEPTH_FAIL: out.set_ints({api::stencil_op_enum(c.fragment_ops.stencil.back.zfail)}); return true;
        case GL_STENCIL_BACK_PASS_DEPTH_PASS: out.set_ints({api::stencil_op_enum(c.fragment_ops.stencil.back.zpass)}); return true;
        case GL_STENCIL_CLEAR_VALUE: out.set_ints({c.fragment_ops.stencil.clear_value}); return true;
        case GL_FOG_MODE: out.set_ints({api::fog_mode_enum(c.fragment_ops.fog.mode)}); return true;
        case GL_FOG_DENSITY: out.set_floats({c.fragment_ops.fog.density}); return true;
        case GL_FOG_START: out.set_floats({c.fragment_ops.fog.start}); return true;
        case GL_FOG_END: out.set_floats({c.fragment_ops.fog.end}); return true;
        case GL_FOG_INDEX: out.set_floats({0.0}); return true;
        case GL_FOG_COLOR: { const auto& v = c.fragment_ops.fog.color; out.set_floats({v[0], v[1], v[2], v[3]}, StateValue::Kind::Normalized); return true; }
        case GL_FOG_COORD_SRC: out.set_ints({c.fragment_ops.fog.source == FogSource::FogCoordinate ? GL_FOG_COORD : GL_FRAGMENT_DEPTH}); return true;
        case GL_CURRENT_FOG_COORD: out.set_floats({c.fragment_ops.current_fog_coord}); return true;
        case GL_POLYGON_OFFSET_FACTOR: out.set_floats({c.fragment_ops.offset.factor}); return true;
        case GL_POLYGON_OFFSET_UNITS: out.set_floats({c.fragment_ops.offset.units}); return true;
        case GL_LINE_STIPPLE_PATTERN: out.set_ints({c.fragment_ops.stipple.line_pattern}); return true;
        case GL_LINE_STIPPLE_REPEAT: out.set_ints({c.fragment_ops.stipple.line_factor}); return true;
        case GL_POINT_SIZE_MIN: out.set_floats({c.fragment_ops.point.size_min}); return true;
        case GL_POINT_SIZE_MAX: out.set_floats({c.fragment_ops.point.size_max}); return true;
        case GL_POINT_FADE_THRESHOLD_SIZE: out.set_floats({c.fragment_ops.point.fade_threshold}); return true;
        case GL_POINT_DISTANCE_ATTENUATION: { const float* a = c.fragment_ops.point.attenuation; out.set_floats({a[0], a[1], a[2]}); return true; }
        // Raster position and pixel transfer (issue 6, api/gl_pixels.cpp)
        case GL_CURRENT_RASTER_POSITION: { const float* p = c.fragment_ops.raster_pos.window_gl; out.set_floats({p[0], p[1], p[2], p[3]}); return true; }
        case GL_CURRENT_RASTER_POSITION_VALID: out.set_bool(c.fragment_ops.raster_pos.valid); return true;
        case GL_CURRENT_RASTER_COLOR: { const auto& v = c.fragment_ops.raster_pos.color; out.set_floats({v[0], v[1], v[2], v[3]}, StateValue::Kind::Normalized); return true; }
        case GL_CURRENT_RASTER_DISTANCE: out.set_floats({c.fragment_ops.raster_pos.distance}); return true;
        case GL_CURRENT_RASTER_TEXTURE_COORDS: { const auto& t = c.fragment_ops.raster_pos.texcoord[c.active_texture]; out.set_floats({t[0], t[1], t[2], t[3]}); return true; }
        case GL_ZOOM_X: out.set_floats({c.fragment_ops.pixel.zoom_x}); return true;
        case GL_ZOOM_Y: out.set_floats({c.fragment_ops.pixel.zoom_y}); return true;
        case GL_RED_SCALE: case GL_GREEN_SCALE: case GL_BLUE_SCALE: case GL_ALPHA_SCALE: {
            const int i = pname == GL_RED_SCALE ? 0 : pname == GL_GREEN_SCALE ? 1 : pname == GL_BLUE_SCALE ? 2 : 3;
            out.set_floats({c.fragment_ops.pixel.scale[i]});
            return true;
        }
        case GL_RED_BIAS: case GL_GREEN_BIAS: case GL_BLUE_BIAS: case GL_ALPHA_BIAS: {
            const int i = pname == GL_RED_BIAS ? 0 : pname == GL_GREEN_BIAS ? 1 : pname == GL_BLUE_BIAS ? 2 : 3;
            out.set_floats({c.fragment_ops.pixel.bias[i]});
            return true;
        }
        case GL_DEPTH_SCALE: out.set_floats({c.fragment_ops.pixel.depth_scale}); return true;
        case GL_DEPTH_BIAS: out.set_floats({c.fragment_ops.pixel.depth_bias}); return true;
        case GL_MAP_COLOR: out.set_bool(c.fragment_ops.pixel.map_color); return true;
        case GL_MAP_STENCIL: out.set_bool(c.fragment_ops.pixel.map_stencil); return true;
        case GL_INDEX_SHIFT: out.set_ints({c.fragment_ops.pixel.index_shift}); return true;
        case GL_INDEX_OFFSET: out.set_ints({c.fragment_ops.pixel.index_offset}); return true;
        case GL_MAX_PIXEL_MAP_TABLE: out.set_ints({kMaxPixelMapTable}); return true;
        case GL_PIXEL_MAP_I_TO_I_SIZE: case GL_PIXEL_MAP_S_TO_S_SIZE: case GL_PIXEL_MAP_I_TO_R_SIZE:
        case GL_PIXEL_MAP_I_TO_G_SIZE: case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
        case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE: case GL_PIXEL_MAP_B_TO_B_SIZE:
        case GL_PIXEL_MAP_A_TO_A_SIZE:
            out.set_ints({static_cast<long long>(c.fragment_ops.pixel.maps[pname - GL_PIXEL_MAP_I_TO_I_SIZE].size())});
            return true;
        // Hints
        case GL_PERSPECTIVE_CORRECTION_HINT: out.set_ints({c.hints.perspective_correction}); return true;
        case GL_POINT_SMOOTH_HINT: out.set_ints({c.hints.point_smooth}); return true;
        case GL_LINE_SMOOTH_HINT: out.set_ints({c.hints.line_smooth}); return true;
        case GL_POLYGON_SMOOTH_HINT: out.set_ints({c.hints.polygon_smooth}); return true;
        case GL_FOG_HINT: out.set_ints({c.hints.fog}); return true;
        // Pixel store
        case GL_PACK_ALIGNMENT: out.set_ints({c.pack.alignment}); return true;
        case GL_PACK_ROW_LENGTH: out.set_ints({c.pack.row_length}); return true;
        case GL_PACK_SKIP_PIXELS: out.set_ints({c.pack.skip_pixels}); return true;
        case GL_PACK_SKIP_ROWS: out.set_ints({c.pack.skip_rows}); return true;
        case GL_PACK_IMAGE_HEIGHT: out.set_ints({c.pack.image_height}); return true;
        case GL_PACK_SKIP_IMAGES: out.set_ints({c.pack.skip_images}); return true;
        case GL_PACK_SWAP_BYTES: out.set_bool(c.pack.swap_bytes); return true;
        case GL_PACK_LSB_FIRST: out.set_bool(c.pack.lsb_first); return true;
        case GL_UNPACK_ALIGNMENT: out.set_ints({c.unpack.alignment}); return true;
        case GL_UNPACK_ROW_LENGTH: out.set_ints({c.unpack.row_length}); return true;
        case GL_UNPACK_SKIP_PIXELS: out.set_ints({c.unpack.skip_pixels}); return true;
        case GL_UNPACK_SKIP_ROWS: out.set_ints({c.unpack.skip_rows}); return true;
        case GL_UNPACK_IMAGE_HEIGHT: out.set_ints({c.unpack.image_height}); return true;
        case GL_UNPACK_SKIP_IMAGES: out.set_ints({c.unpack.skip_images}); return true;
        case GL_UNPACK_SWAP_BYTES: out.set_bool(c.unpack.swap_bytes); return true;
        case GL_UNPACK_LSB_FIRST: out.set_bool(c.unpack.lsb_first); return true;
        // Framebuffer
        case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: out.set_ints({8}); return true;
        case GL_ALPHA_BITS: out.set_ints({has_alpha ? 8 : 0}); return true;
        case GL_DEPTH_BITS: out.set_ints({fb.depth.bits()}); return true;
        case GL_STENCIL_BITS: out.set_ints({fb.depth.stencil_bits()}); return true;
        case GL_RGBA_MODE: out.set_bool(true); return true;
        case GL_INDEX_MODE: out.set_bool(false); return true;
        case GL_DOUBLEBUFFER: case GL_STEREO: out.set_bool(false); return true;
        case GL_AUX_BUFFERS: out.set_ints({0}); return true;
        case GL_INDEX_BITS: out.set_ints({0}); return true;  // RGBA only
        case GL_SAMPLE_BUFFERS: case GL_SAMPLES: out.set_ints({0}); return true;  // no multisample buffers
        // One single-buffered colour buffer: it is both the draw and the read buffer (table 6.21, 6.26).
        case GL_DRAW_BUFFER: case GL_READ_BUFFER: out.set_ints({GL_FRONT}); return true;
        // No compressed internal formats are supported (GL 1.5 section 3.8.3; Mesa reports 12).
        case GL_NUM_COMPRESSED_TEXTURE_FORMATS: out.set_ints({0}); return true;
        case GL_COMPRESSED_TEXTURE_FORMATS: out.count = 0; return true;
        // Evaluator grids (table 6.24). fixpipe keeps one u grid for glMapGrid1 and glMapGrid2.
        case GL_MAP1_GRID_DOMAIN: out.set_floats({c.eval.grid1_u1, c.eval.grid1_u2}); return true;
        case GL_MAP2_GRID_DOMAIN: out.set_floats({c.eval.grid_u1, c.eval.grid_u2, c.eval.grid_v1, c.eval.grid_v2}); return true;
        case GL_MAP1_GRID_SEGMENTS: out.set_ints({c.eval.grid1_un}); return true;
        case GL_MAP2_GRID_SEGMENTS: out.set_ints({c.eval.grid_un, c.eval.grid_vn}); return true;
        // Selection and feedback buffers (table 6.31).
        case GL_SELECTION_BUFFER_SIZE: out.set_ints({c.select_feedback.select_size}); return true;
        case GL_FEEDBACK_BUFFER_SIZE: out.set_ints({c.select_feedback.feedback_size}); return true;
        case GL_FEEDBACK_BUFFER_TYPE: {
            static constexpr GLenum kTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
            out.set_ints({kTypes[static_cast<int>(c.select_feedback.feedback_type)]});
            return true;
        }
        // Implementation limits (as Mesa reports them)
        case GL_MAX_MODELVIEW_STACK_DEPTH: out.set_ints({limits::kModelviewStackDepth}); return true;
        case GL_MAX_PROJECTION_STACK_DEPTH: out.set_ints({limits::kProjectionStackDepth}); return true;
        case GL_MAX_TEXTURE_STACK_DEPTH: out.set_ints({limits::kTextureStackDepth}); return true;
        case GL_MAX_VIEWPORT_DIMS: out.set_ints({limits::kMaxViewportDim, limits::kMaxViewportDim}); return true;
        case GL_SUBPIXEL_BITS: out.set_ints({limits::kSubpixelBits}); return true;
        case GL_MAX_LIGHTS: out.set_ints({limits::kMaxLights}); return true;
        case GL_MAX_CLIP_PLANES: out.set_ints({limits::kMaxClipPlanes}); return true;
        case GL_MAX_ATTRIB_STACK_DEPTH: case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out.set_ints({limits::kMaxAttribStackDepth}); return true;
        case GL_MAX_NAME_STACK_DEPTH: out.set_ints({limits::kMaxNameStackDepth}); return true;
        case GL_MAX_LIST_NESTING: out.set_ints({limits::kMaxListNesting}); return true;
        case GL_MAX_EVAL_ORDER: out.set_ints({limits::kMaxEvalOrder}); return true;
        case GL_MAX_TEXTURE_SIZE: out.set_ints({limits::kMaxTextureSize}); return true;
        case GL_MAX_TEXTURE_UNITS: out.set_ints({limits::kTextureUnits}); return true;
        case GL_ACTIVE_TEXTURE: out.set_ints({GL_TEXTURE0 + c.active_texture}); return true;
        // Texturing (api/gl_texture.cpp)
        case GL_CLIENT_ACTIVE_TEXTURE: out.set_ints({GL_TEXTURE0 + c.texture.client_active}); return true;
        case GL_TEXTURE_BINDING_1D: out.set_ints({c.texture.unit[c.active_texture].bound_1d}); return true;
        case GL_TEXTURE_BINDING_2D: out.set_ints({c.texture.unit[c.active_texture].bound_2d}); return true;
        case GL_MAX_TEXTURE_LOD_BIAS: out.set_floats({16.0}); return true;
        case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: out.set_ints({3000}); return true;
        default: break;
    }
    if (query_client_arrays(c, pname, out)) return true;
    if (bool* flag = fixpipe::api::capability(c, pname)) {
        out.set_bool(*flag);
        return true;
    }
    return false;
}

// Spec conversion of a floating-point colour-like value to a signed integer: the linear map of
// [-1, 1] onto the full integer range.
GLint normalized_to_int(double f) {
    // Mesa's mapping, trunc(f * (2^31 - 1)): 0 stays 0 and 1 is the largest integer.
    const double v = std::trunc(2147483647.0 * f);
    if (v >= 2147483647.0) return 2147483647;
    if (v <= -2147483648.0) return -2147483647 - 1;
    return static_cast<GLint>(std::llround(v));
}

template <class T, class Convert>
void get(GLenum pname, T* params, Convert convert) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    StateValue sv;
    if (!query(*ctx, pname, sv)) return error(ctx, GL_INVALID_ENUM);
    if (!params) return;
    for (int i = 0; i < sv.count; ++i) params[i] = convert(sv, sv.v[i]);
}

}  // namespace

extern "C" {

GLAPI GLenum GLAPIENTRY glGetError(void) {
    Context* ctx = context();
    if (!ctx) return GL_NO_ERROR;
    // Not allowed between glBegin and glEnd: like any such command it records
    // GL_INVALID_OPERATION (reported by the next glGetError after glEnd) and returns 0, as Mesa does.
    if (ctx->immediate.inside_begin_end) {
        ctx->record_error(GL_INVALID_OPERATION);
        return GL_NO_ERROR;
    }
    const GLenum e = ctx->error;
    ctx->error = GL_NO_ERROR;
    return e;
}

GLAPI const GLubyte* GLAPIENTRY glGetString(GLenum name) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return nullptr;
    const char* s = nullptr;
    switch (name) {
        case GL_VENDOR: s = "fixpipe"; break;
        case GL_RENDERER: s = "fixpipe software rasterizer"; break;
        case GL_VERSION: s = "1.5 fixpipe " FIXPIPE_VERSION_STRING; break;
        // Only what fixpipe implements.
        case GL_EXTENSIONS:
            s = "GL_ARB_multitexture GL_ARB_texture_border_clamp GL_ARB_texture_env_add GL_ARB_texture_env_combine "
                "GL_ARB_texture_env_crossbar GL_ARB_texture_mirrored_repeat GL_ARB_transpose_matrix "
                "GL_ARB_vertex_buffer_object GL_ARB_window_pos GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_func_separate "
                "GL_EXT_blend_minmax GL_EXT_blend_subtract GL_EXT_draw_range_elements GL_EXT_fog_coord "
                "GL_EXT_multi_draw_arrays GL_EXT_separate_specular_color GL_EXT_stencil_wrap GL_EXT_texture_env_add GL_EXT_texture_env_combine "
                "GL_FIXPIPE_trace GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp";  // GL_FIXPIPE_trace: <fixpipe/trace.h>
            break;
        default: error(ctx, GL_INVALID_ENUM); return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(s);
}

GLAPI void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
    get(pname, params, [](const StateValue&, double v) -> GLboolean { return v != 0.0 ? GL_TRUE : GL_FALSE; });
}

GLAPI void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
    get(pname, params, [](const StateValue& sv, double v) -> GLint {
        if (sv.kind == StateValue::Kind::Normalized) return normalized_to_int(v);
        if (sv.kind == StateValue::Kind::Float) return static_cast<GLint>(std::lround(v));
        return saturating_cast<GLint>(v);
    });
}

GLAPI void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
    get(pname, params, [](const StateValue&, double v) -> GLfloat { return static_cast<GLfloat>(v); });
}

GLAPI void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
    get(pname, params, [](const StateValue&, double v) -> GLdouble { return v; });
}

}  // extern "C"
