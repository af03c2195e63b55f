// The pipeline tracer: what happened to every vertex, primitive and chosen pixel of a context's
// draws, recorded while the pipeline runs (docs/tracing.md).
//
// Zero cost when off: the draw dispatch checks Context::trace once per batch and only then runs
// the traced instantiation of primitive assembly, whose fragment sink (TracedFragmentSink below)
// feeds this recorder. Every value recorded is the one the pipeline used: window coordinates and
// their fixed-point snap come from the rasterizer's own set-up functions, per-fragment values from
// the per-fragment code run with a probe (fragment/fragment_probe.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fragment/fragment_ops.hpp"
#include "fragment/fragment_probe.hpp"
#include "framebuffer/framebuffer.hpp"
#include "primitive/clip.hpp"
#include "primitive/viewport.hpp"
#include "raster/triangle.hpp"
#include "state/gl_types.hpp"
#include "trace/trace_config.hpp"
#include "vertex/lighting.hpp"
#include "vertex/transform.hpp"
#include "vertex/vertex_batch.hpp"

namespace fixpipe::trace {

enum class PrimitiveKind : std::uint8_t { Point, Line, Triangle };

struct VertexRecord {
    int index = 0;  // within the draw
    float object[4] = {0, 0, 0, 1}, eye[4] = {0, 0, 0, 1}, clip[4] = {0, 0, 0, 1};
    bool projected = false;  // inside the view volume: NDC and window coordinates exist
    float ndc[3] = {0, 0, 0}, window[3] = {0, 0, 0};  // window y up (GL window coordinates)
    std::int64_t window_fixed[2] = {0, 0};            // the rasterizer's snapped x, y (1/256 pixel, y down)
    float color[4] = {0, 0, 0, 0};
    float texcoord[4] = {0, 0, 0, 1};  // unit 0, after texgen and texture matrix
    bool lit = false;
    LightingExplanation lighting;
};

struct NewVertexRecord {  // a vertex the clipper made
    float t = 0;
    int from = -1, to = -1;  // the primitive's vertices (0-2) whose edge it lies on; -1 if between new ones
    std::string planes;      // the planes it lies on
    float clip[4] = {0, 0, 0, 0}, window[3] = {0, 0, 0};
};

struct RasterRecord {  // one triangle (or line/point) as the rasterizer set it up
    bool has_setup = false;
    float signed_area = 0;  // window units, > 0 counter-clockwise
    bool front = true;
    std::string fate;       // "rasterized", "culled", "zero area", "no pixels", ...
    std::int64_t edges[3][3] = {};  // c, dcdx, dcdy
    bool has_bbox = false;
    int bbox[4] = {0, 0, 0, 0};  // x0, y0, x1, y1 inclusive, GL window coordinates (from the fragments)
    std::int64_t fragments = 0;
    int vertex_count = 0;                // 3, 2 or 1
    float window[3][2] = {};             // GL window x, y of its vertices (after clipping)
};

struct PrimitiveRecord {
    long long id = 0, draw = 0;
    PrimitiveKind kind = PrimitiveKind::Triangle;
    std::vector<VertexRecord> vertices;
    int provoking = 0;
    std::string rejected;  // trivially rejected before clipping: why
    bool clipped = false;
    std::string clip_planes;
    int clip_output_vertices = 0;
    std::vector<NewVertexRecord> new_vertices;
    std::vector<RasterRecord> raster;  // one per triangle after clipping (a fan), or the line/point
    std::int64_t fragments = 0;
};

struct DrawRecord {
    long long id = 0;
    std::string call, mode;
    long long vertex_count = 0;
    Matrix modelview, modelview_projection;  // as the vertex stage used them
    float viewport_scale[3] = {1, 1, 1}, viewport_offset[3] = {0, 0, 0};  // window = ndc * scale + offset (GL y up)
    std::vector<PrimitiveRecord> primitives;
};

struct HistoryEntry {
    long long draw = -1, primitive = -1;  // -1: not a fragment (see event)
    std::string event;                    // empty for fragments; e.g. "glClear"
    FragmentProbe probe;
    bool front_facing = true;
    // The state the tests and blending used (from the batch's FragmentState).
    CompareFunc alpha_func = CompareFunc::Always, depth_func = CompareFunc::Less, stencil_func = CompareFunc::Always;
    std::uint8_t alpha_ref = 0, stencil_ref = 0;
    BlendConfig blend;
};

struct PixelRecord {
    int x = 0, y = 0;  // GL window coordinates
    std::vector<HistoryEntry> history;
    bool capped = false;
    std::uint8_t last_known[4] = {0, 0, 0, 0};  // what the history says the pixel holds
    bool has_last = false;
};

// An image of the framebuffer, top row first, RGBA8.
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

class TraceRecorder {
public:
    explicit TraceRecorder(TraceConfig config);

    const TraceConfig& config() const { return config_; }
    bool active() const { return active_; }

    // ---- draw dispatch (api/draw_dispatch.cpp) ----
    void begin_batch(const Framebuffer& fb, const VertexBatch& in, const std::vector<PipelineVertex>& processed,
                     const VertexStageState& vs, const ViewportTransform& viewport, PrimitiveMode mode,
                     bool continues_draw, bool indexed);
    void end_batch(const Framebuffer& fb);
    // glClear and other writes outside the fragment pipeline (glDrawPixels, glBitmap, ...).
    void framebuffer_changed(const Framebuffer& fb, const char* what);

    // ---- primitive assembly (primitive/assembly.cpp, traced instantiation) ----
    // Returns false when step mode drops the primitive.
    bool begin_primitive(PrimitiveKind kind, int i0, int i1, int i2, int provoking);
    void end_primitive(const Framebuffer& fb);
    void rejected(const char* why);
    void clipped(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, std::uint32_t planes,
                 const PipelineVertex* out, int count);
    void clipped_line(const PipelineVertex& a, const PipelineVertex& b, std::uint32_t planes, bool kept,
                      const PipelineVertex& ca, const PipelineVertex& cb);
    void window_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                         const raster::PixelRect& clip, const raster::TriangleOptions& opt);
    void window_line_or_point();

    // ---- the traced fragment sink ----
    void fragment_span(const FragmentState& state, const FragmentSpan& span);

    // ---- output ----
    // Writes the trace to config().out; false with a message on failure. `fb` is read for the
    // final images when given (the buffer must still be valid); otherwise the last snapshot is used.
    bool write(const Framebuffer* fb, std::string& error);
    bool written() const { return written_; }

    // For the writers (trace_writer.cpp).
    const std::vector<DrawRecord>& draws() const { return draws_; }
    const std::vector<PixelRecord>& pixels() const { return pixels_; }
    bool capped() const { return capped_; }
    long long primitive_count() const { return next_primitive_; }
    long long recorded_primitives() const { return recorded_primitives_; }
    struct Frame {
        long long primitive;
        std::string png;
    };
    std::vector<Frame> frames() const;  // in primitive order, the last after the last recorded primitive
    const Image& final_color() const { return final_color_; }
    const std::vector<float>& final_depth() const { return final_depth_; }
    const std::vector<std::int64_t>& primitive_id() const { return primitive_id_; }
    const std::vector<std::uint32_t>& overdraw() const { return overdraw_; }
    const std::vector<float>& mip_level() const { return mip_level_; }
    bool textured() const { return textured_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void snapshot(const Framebuffer& fb);
    void keep_tail_frame(const Framebuffer& fb);
    void take_frame(const Framebuffer& fb, long long primitive);
    void resize(const Framebuffer& fb);
    VertexRecord vertex_record(int i) const;
    bool recording_primitive() const { return current_ != nullptr; }
    RasterRecord* current_raster();
    PixelRecord* traced_pixel(int x, int row);

    TraceConfig config_;
    bool active_ = true, written_ = false, capped_ = false;
    int width_ = 0, height_ = 0;

    // The batch being drawn.
    const Framebuffer* fb_ = nullptr;  // the framebuffer of the batch being drawn
    const VertexBatch* batch_in_ = nullptr;
    const std::vector<PipelineVertex>* batch_out_ = nullptr;
    VertexStageState vertex_state_;
    long long draw_ = -1, batch_vertex_base_ = 0;
    bool draw_recorded_ = false, draw_in_range_ = false;
    PrimitiveMode mode_ = PrimitiveMode::Points;

    long long next_primitive_ = 0, recorded_primitives_ = 0, current_id_ = -1;
    long long fragments_seen_ = 0;
    PrimitiveRecord* current_ = nullptr;
    std::vector<DrawRecord> draws_;
    std::vector<PixelRecord> pixels_;

    // Frames for the stepper: one every frame_stride_ primitives, at most kMaxFrames.
    std::vector<Frame> frames_;
    long long frame_stride_ = 1;
    long long tail_primitive_ = -1;
    Image tail_image_;

    // Per-pixel images over the whole trace (top-down rows).
    Image final_color_;
    std::vector<float> final_depth_;
    std::vector<std::int64_t> primitive_id_;
    std::vector<std::uint32_t> overdraw_;
    std::vector<float> mip_level_;
    bool textured_ = false;
};

// The fragment sink of traced batches: every span goes through the recorder.
struct TracedFragmentSink {
    static constexpr bool kTraced = true;
    const FragmentState* state;
    TraceRecorder* recorder;
    void operator()(const FragmentSpan& span) const { recorder->fragment_span(*state, span); }
};

// Output writers (trace_writer.cpp).
std::string encode_png(const Image& image);  // PNG file bytes
std::string to_data_uri(const std::string& png);
bool write_trace_file(const TraceRecorder& r, std::string& error);

}  // namespace fixpipe::trace
