// The deferred frame: every set-up primitive since the last flush, binned into 64x64-pixel tiles.
//
// Primitive assembly does not rasterize. It appends each filled triangle, line and point that
// survives clipping and culling to the scene, with a reference to an immutable snapshot of the
// state it is drawn with, and to the bins of the tiles its bounds overlap. Nothing is drawn until
// the pixels become observable (glFinish, glReadPixels, a clear, a pixel or copy command, a
// texture change, OSMesa buffer access: see api/draw_dispatch.cpp, flush_rendering), or the
// scene has grown past its memory budget. Then rasterize() draws the bins on all threads, one
// synchronisation for the whole scene.
//
// Why the picture cannot depend on the thread count: each pixel belongs to one tile, a tile draws
// its commands in submission order with the tile as clip rectangle, and every per-pixel value
// depends only on the pixel (planes are evaluated at absolute coordinates, texture LOD on
// absolute 2x2 quads). So it equals drawing every primitive at once, in order, on one thread.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "fragment/fragment_ops.hpp"
#include "fragment/texture_env.hpp"
#include "framebuffer/clear.hpp"
#include "raster/line_point.hpp"
#include "raster/thread_pool.hpp"
#include "raster/triangle.hpp"

namespace fixpipe::raster {

// What a binned primitive is drawn with, immutable once binned. The fragment state's texture and
// stipple pointers point into this snapshot, not at the context's state, so that a later state
// change cannot reach a primitive that is already binned.
struct SceneState {
    FragmentState fragment;
    VaryingSet varyings;
    PixelRect clip;  // scissor ∩ framebuffer
    TextureStage texture;
    std::array<std::uint32_t, 32> stipple{};
};

// A glClear as a scene records it: drawn tile by tile, in order with the primitives, by the
// thread that draws the tile (so a clear neither waits for earlier drawing nor runs alone).
struct SceneClear {
    ClearRegion region{0, 0, 0, 0};  // top-down rows, half-open
    ColorBuffer* color = nullptr;    // the colour buffer, when cleared
    std::array<float, 4> color_value{0, 0, 0, 0};
    std::array<bool, 4> color_mask{true, true, true, true};
    DepthBuffer* depth = nullptr;  // the depth buffer, when depth is cleared
    double depth_value = 1.0;
    DepthBuffer* stencil = nullptr;  // the depth/stencil buffer, when stencil is cleared
    std::uint8_t stencil_value = 0, stencil_mask = 0xFF;
    // Every buffer the framebuffer has, every channel: what a tile inside the region held before
    // is overwritten, so its earlier commands are dropped instead of drawn.
    bool complete = false;
};

class Scene {
public:
    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // Tiles for a framebuffer of this size (an empty scene; SceneQueue::binning sees to that).
    void resize(int framebuffer_width, int framebuffer_height);
    // The snapshot for a batch: the last snapshot again when nothing changed, else a new one.
    const SceneState* bind(const FragmentState& fragment, const VaryingSet& varyings, const PixelRect& clip);
    // The same state with another fragment state (a triangle's polygon offset or stipple).
    const SceneState* bind_variant(const SceneState* base, const FragmentState& fragment);

    // Storage for a batch's processed vertices that binned triangles may point into. take a
    // vector before the vertex stage fills it, keep it when the batch has been assembled.
    std::vector<PipelineVertex> take_vertex_array();
    void keep_vertex_array(std::vector<PipelineVertex>&& vertices);
    // Gives back a vector from take_vertex_array that nothing binned points into.
    void keep_spare(std::vector<PipelineVertex>&& vertices);

    // Appends a filled triangle (set-up decides culling and bounds once; culled and pixel-less
    // triangles are not binned). `stable`: a, b, c (and opt.flat) are in a kept vertex array;
    // otherwise they are copied. opt.varyings must be &state->varyings.
    void triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, bool stable,
                  const TriangleOptions& opt, const SceneState* state);
    // Appends an aliased or smooth line, or a point (their vertices are copied).
    void line(const PipelineVertex& a, const PipelineVertex& b, const LineOptions& opt, bool smooth,
              const SceneState* state);
    void point(const PipelineVertex& v, const PointOptions& opt, const SceneState* state);
    void clear(const SceneClear& c);

    bool empty() const { return commands_ == 0 && vertex_arrays_.empty(); }
    // The scene has used its memory budget: the caller should rasterize at the next batch end.
    bool full() const { return bytes_ > kBudgetBytes; }

    // Draws every binned primitive, on all threads, and empties the scene.
    void rasterize();
    // The same in pieces, for a scene drawn in the background (SceneQueue): draw every tile,
    // then reset.
    int tile_count() const { return tiles_x_ * tiles_y_; }
    void draw_tile(int tile) const;
    void reset();

private:
    static constexpr std::size_t kBudgetBytes = std::size_t{32} << 20;
    static constexpr std::size_t kMaxSpareArrays = 64;
    enum Kind : std::uint32_t { kTriangle = 0, kLine = 1u << 30, kPoint = 2u << 30, kClear = 3u << 30 };
    static constexpr std::uint32_t kKindMask = 3u << 30;

    struct TriangleCommand {
        const PipelineVertex* v[3];
        TriangleOptions opt;
        const SceneState* state;
    };
    struct LineCommand {
        const PipelineVertex* v[2];
        LineOptions opt;
        bool smooth;
        const SceneState* state;
    };
    struct PointCommand {
        const PipelineVertex* v;
        PointOptions opt;
        const SceneState* state;
    };

    const PipelineVertex* copy_vertex(const PipelineVertex& v);
    void bin(std::uint32_t command, int x0, int y0, int x1, int y1);  // inclusive pixel bounds
    // Stores a command of one kind and bins it over the inclusive pixel bounds.
    template <class Command>
    void append(std::vector<Command>& list, const Command& command, Kind kind, int x0, int y0, int x1, int y1) {
        const auto index = static_cast<std::uint32_t>(list.size());
        list.push_back(command);
        bytes_ += sizeof(Command);
        bin(kind | index, x0, y0, x1, y1);
    }

    int width_ = 0, height_ = 0, tiles_x_ = 0, tiles_y_ = 0;
    std::vector<std::vector<std::uint32_t>> bins_;
    std::vector<TriangleCommand> triangles_;
    std::vector<LineCommand> lines_;
    std::vector<PointCommand> points_;
    std::vector<SceneClear> clears_;
    std::size_t commands_ = 0, bytes_ = 0;

    // Snapshots (stable addresses), and the last one bound for reuse.
    std::vector<std::unique_ptr<SceneState>> states_;
    std::size_t states_used_ = 0;
    const SceneState* last_state_ = nullptr;
    const SceneState* last_variant_ = nullptr;

    // Kept vertex arrays, and spent ones whose capacity is reused.
    std::vector<std::vector<PipelineVertex>> vertex_arrays_, spare_arrays_;
    // Copied vertices, in fixed-size chunks so that their addresses stay put.
    static constexpr std::size_t kChunkVertices = 4096;
    std::vector<std::unique_ptr<PipelineVertex[]>> chunks_;
    std::size_t chunk_used_ = 0, chunk_fill_ = kChunkVertices;
};

// The scenes of a context in flight: the one being binned, and a full one that the workers
// rasterize meanwhile, so that the vertex stage and binning on the calling thread overlap with
// rasterization. A scene starts only when the one before it is done, so every tile still draws
// its primitives in submission order.
class SceneQueue {
public:
    // The scene to bin into, for a framebuffer of this size (a new size draws what is binned).
    Scene& binning(int framebuffer_width, int framebuffer_height);
    // The binning scene is full: the workers take it, binning goes on in the other.
    void submit();
    // Everything binned is drawn when this returns.
    void finish();

private:
    void join();

    Scene scenes_[2];
    int current_ = 0;
    int width_ = 0, height_ = 0;
    Scene* in_flight_ = nullptr;
    BackgroundJob job_;
};

}  // namespace fixpipe::raster
