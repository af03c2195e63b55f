#include "raster/tile_queue.hpp"

#include <algorithm>

#include "raster/thread_pool.hpp"

namespace fixpipe::raster {

namespace {

constexpr int kTileSize = 64;
// Below this many covered-box pixels per batch, waking the threads costs more than it saves.
constexpr long long kParallelArea = 64LL * 64 * 2;

}  // namespace

void TriangleQueue::begin(const PixelRect& clip) {
    clip_ = clip;
    triangles_.clear();
    vertex_copies_.clear();
    state_copies_.clear();
    area_ = 0;
}

const FragmentState* TriangleQueue::keep(const FragmentState& fs) {
    state_copies_.push_back(fs);
    return &state_copies_.back();
}

void TriangleQueue::push(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, bool stable,
                         const TriangleOptions& opt, const FragmentState* fragment) {
    // The set-up's own decision: culled, degenerate and pixel-less triangles are not queued.
    TriangleSetup ts;
    if (setup_triangle(a, b, c, clip_, opt, ts) != TriangleFate::Rasterized) return;
    Queued q;
    const PipelineVertex* in[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
        if (stable) {
            q.v[k] = in[k];
        } else {
            vertex_copies_.push_back(*in[k]);
            q.v[k] = &vertex_copies_.back();
        }
    }
    q.opt = opt;
    if (opt.flat && !stable) {  // the provoking vertex may be a local copy too
        vertex_copies_.push_back(*opt.flat);
        q.opt.flat = &vertex_copies_.back();
    }
    q.fragment = fragment;
    q.x0 = static_cast<int>(ts.bx0);
    q.x1 = static_cast<int>(ts.bx1);
    q.y0 = static_cast<int>(ts.by0);
    q.y1 = static_cast<int>(ts.by1);
    area_ += static_cast<long long>(q.x1 - q.x0 + 1) * (q.y1 - q.y0 + 1);
    triangles_.push_back(q);
}

void TriangleQueue::draw(const Queued& t, const PixelRect& clip) const {
    rasterize_triangle(*t.v[0], *t.v[1], *t.v[2], clip, t.opt, FragmentSink{t.fragment});
}

void TriangleQueue::flush() {
    if (triangles_.empty()) return;
    if (rasterizer_threads() == 1 || area_ < kParallelArea) {
        for (const Queued& t : triangles_) draw(t, clip_);
    } else {
        // Bin: every tile lists, in order, the triangles whose bounds overlap it.
        const int tx0 = clip_.x0 / kTileSize, ty0 = clip_.y0 / kTileSize;
        const int tiles_x = (clip_.x1 - 1) / kTileSize - tx0 + 1, tiles_y = (clip_.y1 - 1) / kTileSize - ty0 + 1;
        const int tiles = tiles_x * tiles_y;
        if (static_cast<int>(bins_.size()) < tiles) bins_.resize(static_cast<std::size_t>(tiles));
        for (int i = 0; i < tiles; ++i) bins_[static_cast<std::size_t>(i)].clear();
        for (int k = 0; k < static_cast<int>(triangles_.size()); ++k) {
            const Queued& t = triangles_[static_cast<std::size_t>(k)];
            for (int ty = t.y0 / kTileSize - ty0; ty <= t.y1 / kTileSize - ty0; ++ty)
                for (int tx = t.x0 / kTileSize - tx0; tx <= t.x1 / kTileSize - tx0; ++tx)
                    bins_[static_cast<std::size_t>(ty * tiles_x + tx)].push_back(k);
        }
        parallel_for(tiles, [&](int tile) {
            const std::vector<int>& bin = bins_[static_cast<std::size_t>(tile)];
            if (bin.empty()) return;
            const int tx = tile % tiles_x + tx0, ty = tile / tiles_x + ty0;
            const PixelRect r{std::max(clip_.x0, tx * kTileSize), std::max(clip_.y0, ty * kTileSize),
                              std::min(clip_.x1, (tx + 1) * kTileSize), std::min(clip_.y1, (ty + 1) * kTileSize)};
            for (int k : bin) draw(triangles_[static_cast<std::size_t>(k)], r);
        });
    }
    triangles_.clear();
    vertex_copies_.clear();
    state_copies_.clear();
    area_ = 0;
}

}  // namespace fixpipe::raster
