// Filled triangles of one batch, rasterized by tiles on the worker threads (raster/thread_pool.hpp).
//
// Primitive assembly queues the batch's filled triangles here instead of rasterizing each at once.
// flush() then bins them into 64x64-pixel tiles and lets the threads take tiles: a tile draws, in
// submission order, every queued triangle that overlaps it, with the tile as its clip rectangle.
// Each pixel belongs to one tile, and every per-pixel result depends only on the pixel (planes are
// evaluated at absolute coordinates, texture LOD on absolute 2x2 quads), so the picture is the
// same bit for bit for any number of threads, and the same as drawing the triangles one by one.
// Small batches skip the binning and are drawn one by one on the calling thread.
#pragma once

#include <deque>
#include <vector>

#include "fragment/fragment_ops.hpp"
#include "raster/triangle.hpp"

namespace fixpipe::raster {

class TriangleQueue {
public:
    // Starts a batch drawing within `clip`.
    void begin(const PixelRect& clip);

    // Queues triangle (a, b, c). `stable`: the vertices outlive the batch's flush (the batch's own
    // vertices); otherwise they are copied. `fragment` must outlive the flush too (the batch's
    // state, or a copy made by keep()).
    void push(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, bool stable,
              const TriangleOptions& opt, const FragmentState* fragment);
    const FragmentState* keep(const FragmentState& fs);

    bool empty() const { return triangles_.empty(); }
    // Rasterizes everything queued, then empties the queue.
    void flush();

private:
    struct Queued {
        const PipelineVertex* v[3];
        TriangleOptions opt;
        const FragmentState* fragment;
        int x0, y0, x1, y1;  // pixel bounds within the clip rectangle, inclusive
    };
    void draw(const Queued& t, const PixelRect& clip) const;

    PixelRect clip_{};
    std::vector<Queued> triangles_;
    std::deque<PipelineVertex> vertex_copies_;
    std::deque<FragmentState> state_copies_;
    long long area_ = 0;  // sum of the bounding boxes, to decide whether tiles pay off
    std::vector<std::vector<int>> bins_;
};

}  // namespace fixpipe::raster
