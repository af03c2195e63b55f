// The GL context: every piece of GL state fixpipe has, in typed form, plus the immediate-mode
// vertex batch and the framebuffer. One context is current per thread.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "framebuffer/framebuffer.hpp"
#include "state/client_state.hpp"
#include "state/display_lists.hpp"
#include "state/evaluator_state.hpp"
#include "primitive/select_feedback.hpp"
#include "state/fragment_state.hpp"
#include "state/gl_types.hpp"
#include "state/lighting_state.hpp"
#include "state/limits.hpp"
#include "state/matrix.hpp"
#include "state/texture_state.hpp"
#include "vertex/vertex_batch.hpp"

namespace fixpipe {

namespace trace { class TraceRecorder; }
namespace raster { class SceneQueue; }

class MatrixStack {
public:
    explicit MatrixStack(int max_depth) : max_depth_(max_depth) { entries_.reserve(max_depth); entries_.push_back(Matrix{}); }
    Matrix& top() { return entries_.back(); }
    const Matrix& top() const { return entries_.back(); }
    int depth() const { return static_cast<int>(entries_.size()); }
    int max_depth() const { return max_depth_; }
    bool push() { if (depth() >= max_depth_) return false; entries_.push_back(entries_.back()); return true; }
    bool pop() { if (depth() <= 1) return false; entries_.pop_back(); return true; }

private:
    std::vector<Matrix> entries_;
    int max_depth_;
};

struct Viewport { int x = 0, y = 0, width = 0, height = 0; };
struct ScissorBox { int x = 0, y = 0, width = 0, height = 0; };

struct PixelStoreState {
    int alignment = 4, row_length = 0, skip_pixels = 0, skip_rows = 0, image_height = 0, skip_images = 0;
    bool swap_bytes = false, lsb_first = false;
};

// Current vertex attributes (GL 1.5 table 6.5).
struct CurrentAttributes {
    std::array<float, 4> color{1, 1, 1, 1};
    std::array<float, 3> normal{0, 0, 1};
    std::array<std::array<float, 4>, limits::kTextureUnits> texcoord{{{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}}};
    bool edge_flag = true;
    std::array<float, 4> secondary_color{0, 0, 0, 1};  // glSecondaryColor (GL 1.4)
};

struct RasterState {
    ShadeModel shade_model = ShadeModel::Smooth;
    bool front_face_ccw = true;
    bool cull_enabled = false;
    FaceSet cull_face = FaceSet::Back;
    PolygonMode polygon_mode_front = PolygonMode::Fill;
    PolygonMode polygon_mode_back = PolygonMode::Fill;
    float point_size = 1.0f;
    float line_width = 1.0f;
    bool point_smooth = false, line_smooth = false, polygon_smooth = false;
};

struct DepthState {
    bool test_enabled = false;
    CompareFunc func = CompareFunc::Less;
    bool write_mask = true;
    double clear_value = 1.0;
    double range_near = 0.0, range_far = 1.0;
};

struct ColorState {
    std::array<float, 4> clear_value{0, 0, 0, 0};
    std::array<bool, 4> write_mask{true, true, true, true};
    std::array<float, 4> accum_clear_value{0, 0, 0, 0};  // glClearAccum, clamped to [-1, 1]
    bool dither = true;  // accepted and ignored, as llvmpipe ignores it
};

struct HintState {
    GLenum perspective_correction = GL_DONT_CARE, point_smooth = GL_DONT_CARE, line_smooth = GL_DONT_CARE,
           polygon_smooth = GL_DONT_CARE, fog = GL_DONT_CARE;
};

// Immediate mode: what glBegin opened and the vertices collected so far.
struct ImmediateState {
    bool inside_begin_end = false;
    PrimitiveMode mode = PrimitiveMode::Points;
    VertexBatch batch;
    // A GL_LINE_LOOP longer than one batch is drawn as strips; its first vertex closes it at glEnd.
    bool loop_continued = false;
    SubmittedVertex loop_first{};
    // glDrawElements feeds its vertices through this batch too; indexed draws split quads along the
    // other diagonal (rules section 2).
    bool indexed = false;
    // Varying slots whose attribute was given between glBegin and glEnd (bit per slot). Mesa sends
    // an attribute that stays at its current value as a constant, which interpolates exactly;
    // only attributes given per vertex are interpolated.
    std::uint32_t per_vertex_slots = 0;
    // A full batch was flushed in the middle of this glBegin/glEnd: the next batch continues the draw.
    bool continuing = false;
    // glDrawElements: the element the next glVertex comes from (SubmittedVertex::element).
    std::uint32_t next_element = SubmittedVertex::kNoElement;
};

// Attribute stack frames (GL 1.5 section 6.1.14): what glPushAttrib and glPushClientAttrib save;
// api/gl_attrib.cpp restores the groups a frame's mask names.
struct AttribFrame {
    GLbitfield mask = 0;
    CurrentAttributes current;
    float fog_coord = 0.0f;
    RasterPosState raster_pos;
    RasterState raster;
    DepthState depth;
    ColorState color;
    bool scissor_enabled = false;
    ScissorBox scissor;
    HintState hints;
    Viewport viewport;
    MatrixMode matrix_mode = MatrixMode::Modelview;
    LightingState lighting;
    FragmentOpsState ops;
    std::array<TextureUnitState, limits::kTextureUnits> units;
    int active_texture = 0;
    GLuint list_base = 0;
    // GL_EVAL_BIT: map enables, GL_AUTO_NORMAL and the grids (not the maps' control points).
    std::array<bool, static_cast<int>(MapTarget::Count)> map1_enabled{}, map2_enabled{};
    bool auto_normal = false;
    int grid_un = 1, grid_vn = 1;
    float grid_u1 = 0, grid_u2 = 1, grid_v1 = 0, grid_v2 = 1;
    int grid1_un = 1;
    float grid1_u1 = 0, grid1_u2 = 1;
    std::vector<bool> enables;  // kCapabilities, then kUnitCapabilities for each unit
};

struct ClientFrame {
    GLbitfield mask = 0;
    PixelStoreState pack, unpack;
    ClientArrays arrays;
    GLuint array_buffer = 0, element_array_buffer = 0;
    int client_active = 0;
};

struct AttribStacks {
    std::vector<AttribFrame> server;
    std::vector<ClientFrame> client;
};

struct Context {
    Context(ColorFormat format, DepthFormat depth_format);

    // Errors: the first error is kept until glGetError reads it.
    GLenum error = GL_NO_ERROR;
    void record_error(GLenum e) { if (error == GL_NO_ERROR) error = e; }

    // Transformation state.
    MatrixMode matrix_mode = MatrixMode::Modelview;
    MatrixStack modelview{limits::kModelviewStackDepth};
    MatrixStack projection{limits::kProjectionStackDepth};
    std::array<MatrixStack, limits::kTextureUnits> texture_matrix{
        MatrixStack{limits::kTextureStackDepth}, MatrixStack{limits::kTextureStackDepth},
        MatrixStack{limits::kTextureStackDepth}, MatrixStack{limits::kTextureStackDepth}};
    int active_texture = 0;
    MatrixStack& current_matrix_stack();
    Viewport viewport;
    bool normalize = false, rescale_normal = false;

    CurrentAttributes current;
    ImmediateState immediate;
    RasterState raster;
    DepthState depth;
    ColorState color;
    bool scissor_enabled = false;
    ScissorBox scissor;
    HintState hints;
    PixelStoreState pack, unpack;

    // State a later feature will use, recorded now so glEnable/glIsEnabled round-trip.
    bool color_sum_enabled = false;  // GL_COLOR_SUM (GL 1.4)
    bool lighting_enabled = false, blend_enabled = false,
         alpha_test_enabled = false, stencil_test_enabled = false, fog_enabled = false, color_material_enabled = false,
         polygon_offset_fill = false, polygon_offset_line = false, polygon_offset_point = false;
    // Lights, materials, light model, colour material (state/lighting_state.hpp); the GL_LIGHTING and
    // GL_COLOR_MATERIAL enables are lighting_enabled and color_material_enabled above.
    LightingState lighting;
    // Per-fragment operations, offset, stipple and user clip planes (state/fragment_state.hpp).
    FragmentOpsState fragment_ops;
    // Texture objects and per-unit texturing state (state/texture_state.hpp); the GL_TEXTURE_1D/2D
    // and texgen enables are per unit there.
    TextureState texture;

    // Vertex arrays and buffer objects (state/client_state.hpp).
    ClientArrays arrays;
    BufferObjects buffers;
    // Display lists (state/display_lists.hpp).
    DisplayListState lists;
    // glPushAttrib / glPushClientAttrib stacks.
    AttribStacks attrib;
    // Evaluator maps, grids and enables (state/evaluator_state.hpp).
    EvaluatorState eval;
    // Render mode, selection name stack and hits, feedback buffer (primitive/select_feedback.hpp).
    SelectFeedbackState select_feedback;

    // Drawing surface.
    ColorFormat color_format;
    Framebuffer framebuffer;
    bool ever_bound = false;  // the first OSMesaMakeCurrent sets viewport and scissor

    // The pipeline tracer (src/trace, docs/tracing.md), when this context is traced.
    std::shared_ptr<trace::TraceRecorder> trace;
    // The deferred frame: primitives binned since the last flush, in the scenes in flight
    // (raster/scene.hpp, created by the first draw).
    std::shared_ptr<raster::SceneQueue> scenes;
};

// The context current on this thread, or null. Every GL call looks it up, so it is an inline
// read of an initial-exec TLS slot (no __tls_get_addr call), as Mesa's dispatch does.
extern thread_local Context* g_current_context __attribute__((tls_model("initial-exec")));
inline Context* current_context() { return g_current_context; }
inline void set_current_context(Context* ctx) { g_current_context = ctx; }

}  // namespace fixpipe
