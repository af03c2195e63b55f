// Queries: glGetError, glGetString and glGet{Boolean,Integer,Float,Double}v (GL 1.5 section 6.1),
// with the spec's conversions between the four types.
#include <cmath>
#include <cstring>

#include "api/api_support.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;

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
        case GL_CURRENT_TEXTURE_COORDS: { const auto& t = c.current.texcoord[0]; out.set_floats({t[0], t[1], t[2], t[3]}); return true; }
        case GL_EDGE_FLAG: out.set_bool(c.current.edge_flag); return true;
        // Rasterization
        case GL_SHADE_MODEL: out.set_ints({c.raster.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH}); return true;
        case GL_FRONT_FACE: out.set_ints({c.raster.front_face_ccw ? GL_CCW : GL_CW}); return true;
        case GL_CULL_FACE_MODE: out.set_ints({face_enum(c.raster.cull_face)}); return true;
        case GL_POLYGON_MODE: out.set_ints({polygon_mode_enum(c.raster.polygon_mode_front), polygon_mode_enum(c.raster.polygon_mode_back)}); return true;
        case GL_POINT_SIZE: out.set_floats({c.raster.point_size}); return true;
        case GL_LINE_WIDTH: out.set_floats({c.raster.line_width}); return true;
        case GL_POINT_SIZE_RANGE: case GL_LINE_WIDTH_RANGE: out.set_floats({1.0, 255.0}); return true;
        case GL_ALIASED_POINT_SIZE_RANGE: case GL_ALIASED_LINE_WIDTH_RANGE: out.set_floats({1.0, 255.0}); return true;
        case GL_POINT_SIZE_GRANULARITY: case GL_LINE_WIDTH_GRANULARITY: out.set_floats({0.1}); return true;
        // Pixel operations
        case GL_DEPTH_FUNC: out.set_ints({compare_enum(c.depth.func)}); return true;
        case GL_DEPTH_WRITEMASK: out.set_bool(c.depth.write_mask); return true;
        case GL_DEPTH_CLEAR_VALUE: out.set_floats({c.depth.clear_value}, StateValue::Kind::Normalized); return true;
        case GL_COLOR_CLEAR_VALUE: { const auto& v = c.color.clear_value; out.set_floats({v[0], v[1], v[2], v[3]}, StateValue::Kind::Normalized); return true; }
        case GL_COLOR_WRITEMASK: { const auto& m = c.color.write_mask; out.set_bools({m[0], m[1], m[2], m[3]}); return true; }
        case GL_SCISSOR_BOX: out.set_ints({c.scissor.x, c.scissor.y, c.scissor.width, c.scissor.height}); return true;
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
        case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: out.set_ints({3000}); return true;
        default: break;
    }
    if (bool* flag = fixpipe::api::capability(c, pname)) {
        out.set_bool(*flag);
        return true;
    }
    return false;
}

// Spec conversion of a floating-point colour-like value to a signed integer: the linear map of
// [-1, 1] onto the full integer range.
GLint normalized_to_int(double f) {
    const double v = ((4294967295.0 * f) - 1.0) / 2.0;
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
    if (ctx->immediate.inside_begin_end) return GL_INVALID_OPERATION;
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
        case GL_EXTENSIONS: s = "GL_ARB_transpose_matrix GL_EXT_bgra"; break;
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
        return static_cast<GLint>(v);
    });
}

GLAPI void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
    get(pname, params, [](const StateValue&, double v) -> GLfloat { return static_cast<GLfloat>(v); });
}

GLAPI void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
    get(pname, params, [](const StateValue&, double v) -> GLdouble { return v; });
}

}  // extern "C"
