#include "raster/scene.hpp"

#include <algorithm>
#include <cmath>

#include "raster/line_rules.hpp"
#include "raster/point_rules.hpp"
#include "raster/smooth_line.hpp"
#include "raster/smooth_point.hpp"
#include "fragment/tests.hpp"
#include "raster/thread_pool.hpp"

namespace fixpipe::raster {

namespace {

constexpr int kTileSize = 64;

bool same_varyings(const VaryingSet& a, const VaryingSet& b) {
    return a.count == b.count && std::equal(a.slot, a.slot + a.count, b.slot);
}

bool same_texture(const TextureStage& a, const TextureStage& b) {
    return a.count == b.count && std::equal(a.units, a.units + a.count, b.units);
}

// Equal as drawn: the snapshot's own pointers (texture, stipple) compare by what they point to.
bool same_fragment(const SceneState& a, const SceneState& b) {
    FragmentState fa = a.fragment, fb = b.fragment;
    const bool ta = fa.texture != nullptr, tb = fb.texture != nullptr;
    const bool sa = fa.ops.stipple_pattern != nullptr, sb = fb.ops.stipple_pattern != nullptr;
    fa.texture = fb.texture = nullptr;
    fa.ops.stipple_pattern = fb.ops.stipple_pattern = nullptr;
    return ta == tb && sa == sb && fa == fb && (!ta || same_texture(a.texture, b.texture)) &&
           (!sa || a.stipple == b.stipple);
}

// Points the snapshot's fragment state at the snapshot's own copies of the texture stage and the
// stipple pattern.
void own_pointers(SceneState& s, const FragmentState& fragment) {
    s.fragment = fragment;
    if (fragment.texture) {
        s.texture.count = fragment.texture->count;
        std::copy(fragment.texture->units, fragment.texture->units + fragment.texture->count, s.texture.units);
        s.fragment.texture = &s.texture;
    }
    if (fragment.ops.stipple_pattern) {
        s.stipple = *fragment.ops.stipple_pattern;
        s.fragment.ops.stipple_pattern = &s.stipple;
    }
}

}  // namespace

Scene::Scene() = default;
Scene::~Scene() = default;

void Scene::resize(int framebuffer_width, int framebuffer_height) {
    if (framebuffer_width == width_ && framebuffer_height == height_) return;
    rasterize();  // nothing binned by then, but never lose a primitive
    width_ = framebuffer_width;
    height_ = framebuffer_height;
    tiles_x_ = (width_ + kTileSize - 1) / kTileSize;
    tiles_y_ = (height_ + kTileSize - 1) / kTileSize;
    bins_.assign(static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_), {});
}

const SceneState* Scene::bind(const FragmentState& fragment, const VaryingSet& varyings, const PixelRect& clip) {
    if (states_used_ == states_.size()) states_.push_back(std::make_unique<SceneState>());
    SceneState& s = *states_[states_used_];
    own_pointers(s, fragment);
    s.varyings = varyings;
    s.clip = clip;
    if (last_state_ && last_state_->clip == clip && same_varyings(last_state_->varyings, varyings) &&
        same_fragment(*last_state_, s))
        return last_state_;
    ++states_used_;
    bytes_ += sizeof(SceneState);
    last_state_ = &s;
    last_variant_ = nullptr;
    return &s;
}

const SceneState* Scene::bind_variant(const SceneState* base, const FragmentState& fragment) {
    if (states_used_ == states_.size()) states_.push_back(std::make_unique<SceneState>());
    SceneState& s = *states_[states_used_];
    own_pointers(s, fragment);
    s.varyings = base->varyings;
    s.clip = base->clip;
    if (last_variant_ && last_variant_->clip == s.clip && same_varyings(last_variant_->varyings, s.varyings) &&
        same_fragment(*last_variant_, s))
        return last_variant_;
    ++states_used_;
    bytes_ += sizeof(SceneState);
    last_variant_ = &s;
    return &s;
}

std::vector<PipelineVertex> Scene::take_vertex_array() {
    if (spare_arrays_.empty()) return {};
    std::vector<PipelineVertex> v = std::move(spare_arrays_.back());
    spare_arrays_.pop_back();
    v.clear();
    return v;
}

void Scene::keep_vertex_array(std::vector<PipelineVertex>&& vertices) {
    bytes_ += vertices.size() * sizeof(PipelineVertex);
    vertex_arrays_.push_back(std::move(vertices));
}

void Scene::keep_spare(std::vector<PipelineVertex>&& vertices) {
    if (spare_arrays_.size() < kMaxSpareArrays) spare_arrays_.push_back(std::move(vertices));
}

const PipelineVertex* Scene::copy_vertex(const PipelineVertex& v) {
    if (chunk_fill_ == kChunkVertices) {
        if (chunk_used_ == chunks_.size()) chunks_.push_back(std::make_unique<PipelineVertex[]>(kChunkVertices));
        ++chunk_used_;
        chunk_fill_ = 0;
        bytes_ += kChunkVertices * sizeof(PipelineVertex);
    }
    PipelineVertex* slot = &chunks_[chunk_used_ - 1][chunk_fill_++];
    *slot = v;
    return slot;
}

void Scene::bin(std::uint32_t command, int x0, int y0, int x1, int y1) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, width_ - 1);
    y1 = std::min(y1, height_ - 1);
    if (x0 > x1 || y0 > y1) return;
    for (int ty = y0 / kTileSize; ty <= y1 / kTileSize; ++ty)
        for (int tx = x0 / kTileSize; tx <= x1 / kTileSize; ++tx)
            bins_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x_) + static_cast<std::size_t>(tx)]
                .push_back(command);
    ++commands_;
    bytes_ += sizeof(std::uint32_t) * static_cast<std::size_t>((x1 / kTileSize - x0 / kTileSize + 1) *
                                                                (y1 / kTileSize - y0 / kTileSize + 1));
}

void Scene::triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, bool stable,
                     const TriangleOptions& opt, const SceneState* state) {
    TriangleSetup ts;
    if (setup_triangle(a, b, c, state->clip, opt, ts) != TriangleFate::Rasterized) return;
    TriangleCommand t;
    t.opt = opt;
    t.state = state;
    if (stable) {
        t.v[0] = &a;
        t.v[1] = &b;
        t.v[2] = &c;
    } else {
        t.v[0] = copy_vertex(a);
        t.v[1] = copy_vertex(b);
        t.v[2] = copy_vertex(c);
        if (opt.flat) t.opt.flat = copy_vertex(*opt.flat);
    }
    append(triangles_, t, kTriangle, static_cast<int>(ts.bx0), static_cast<int>(ts.by0), static_cast<int>(ts.bx1),
           static_cast<int>(ts.by1));
}

void Scene::line(const PipelineVertex& a, const PipelineVertex& b, const LineOptions& opt, bool smooth,
                 const SceneState* state) {
    const float x0 = a.window[0], y0 = a.window[1], x1 = b.window[0], y1 = b.window[1];
    if (!drawable_position(x0, y0) || !drawable_position(x1, y1)) return;
    // Conservative bounds: the segment widened by half the line width and the smooth-line fringe.
    const float r = 0.5f * opt.width + 2.0f;
    const PixelRect& clip = state->clip;
    const int bx0 = std::max(clip.x0, static_cast<int>(std::floor(std::min(x0, x1) - r)));
    const int bx1 = std::min(clip.x1 - 1, static_cast<int>(std::ceil(std::max(x0, x1) + r)));
    const int by0 = std::max(clip.y0, static_cast<int>(std::floor(std::min(y0, y1) - r)));
    const int by1 = std::min(clip.y1 - 1, static_cast<int>(std::ceil(std::max(y0, y1) + r)));
    if (bx0 > bx1 || by0 > by1) return;
    LineCommand l;
    l.v[0] = copy_vertex(a);
    l.v[1] = copy_vertex(b);
    l.opt = opt;
    if (opt.flat) l.opt.flat = copy_vertex(*opt.flat);
    l.smooth = smooth;
    l.state = state;
    append(lines_, l, kLine, bx0, by0, bx1, by1);
}

void Scene::point(const PipelineVertex& v, const PointOptions& opt, const SceneState* state) {
    if (!drawable_position(v.window[0], v.window[1])) return;
    const PixelRect r = opt.smooth ? smooth_point_rect(v.window[0], v.window[1], opt.size)
                                   : aliased_point_rect(v.window[0], v.window[1], opt.size);
    const PixelRect& clip = state->clip;
    const int x0 = std::max(r.x0, clip.x0), x1 = std::min(r.x1, clip.x1) - 1;
    const int y0 = std::max(r.y0, clip.y0), y1 = std::min(r.y1, clip.y1) - 1;
    if (x0 > x1 || y0 > y1) return;
    PointCommand p;
    p.v = copy_vertex(v);
    p.opt = opt;
    p.state = state;
    append(points_, p, kPoint, x0, y0, x1, y1);
}

void Scene::clear(const SceneClear& c) {
    const int x0 = std::max(c.region.x0, 0), y0 = std::max(c.region.y0, 0);
    const int x1 = std::min(c.region.x1, width_), y1 = std::min(c.region.y1, height_);
    if (x0 >= x1 || y0 >= y1) return;
    if (c.complete) {
        // Tiles wholly inside the region start afresh.
        for (int ty = y0 / kTileSize; ty <= (y1 - 1) / kTileSize; ++ty)
            for (int tx = x0 / kTileSize; tx <= (x1 - 1) / kTileSize; ++tx) {
                const bool inside = tx * kTileSize >= x0 && ty * kTileSize >= y0 &&
                                    std::min(width_, (tx + 1) * kTileSize) <= x1 &&
                                    std::min(height_, (ty + 1) * kTileSize) <= y1;
                if (inside) bins_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x_) + static_cast<std::size_t>(tx)].clear();
            }
    }
    append(clears_, c, kClear, x0, y0, x1 - 1, y1 - 1);
}

void Scene::draw_tile(int tile) const {
    const std::vector<std::uint32_t>& commands = bins_[static_cast<std::size_t>(tile)];
    if (commands.empty()) return;
    const int tx = tile % tiles_x_, ty = tile / tiles_x_;
    const PixelRect tile_rect{tx * kTileSize, ty * kTileSize, std::min(width_, (tx + 1) * kTileSize),
                              std::min(height_, (ty + 1) * kTileSize)};
    auto within = [&](const SceneState* s) {
        return PixelRect{std::max(tile_rect.x0, s->clip.x0), std::max(tile_rect.y0, s->clip.y0),
                         std::min(tile_rect.x1, s->clip.x1), std::min(tile_rect.y1, s->clip.y1)};
    };
    for (const std::uint32_t command : commands) {
        const std::uint32_t index = command & ~kKindMask;
        switch (command & kKindMask) {
            case kTriangle: {
                const TriangleCommand& t = triangles_[index];
                rasterize_triangle(*t.v[0], *t.v[1], *t.v[2], within(t.state), t.opt, FragmentSink{&t.state->fragment});
                break;
            }
            case kLine: {
                const LineCommand& l = lines_[index];
                const FragmentSink sink{&l.state->fragment};
                if (l.smooth) rasterize_smooth_line(*l.v[0], *l.v[1], within(l.state), l.opt, sink);
                else rasterize_line(*l.v[0], *l.v[1], within(l.state), l.opt, sink);
                break;
            }
            case kPoint: {
                const PointCommand& p = points_[index];
                rasterize_point(*p.v, within(p.state), p.opt, FragmentSink{&p.state->fragment});
                break;
            }
            default: {
                const SceneClear& c = clears_[index];
                const ClearRegion r{std::max(tile_rect.x0, c.region.x0), std::max(tile_rect.y0, c.region.y0),
                                    std::min(tile_rect.x1, c.region.x1), std::min(tile_rect.y1, c.region.y1)};
                if (c.color) clear_color(*c.color, r, c.color_value, c.color_mask);
                if (c.depth) clear_depth(*c.depth, r, c.depth_value);
                if (c.stencil) clear_stencil(*c.stencil, r.x0, r.y0, r.x1, r.y1, c.stencil_value, c.stencil_mask);
                break;
            }
        }
    }
}

void Scene::rasterize() {
    if (empty()) return;
    if (commands_ > 0) {
        const int tiles = tiles_x_ * tiles_y_;
        parallel_for(tiles, [this](int tile) { draw_tile(tile); });
    }
    reset();
}

Scene& SceneQueue::binning(int framebuffer_width, int framebuffer_height) {
    if (framebuffer_width != width_ || framebuffer_height != height_) {
        finish();
        width_ = framebuffer_width;
        height_ = framebuffer_height;
    }
    scenes_[current_].resize(width_, height_);
    return scenes_[current_];
}

void SceneQueue::join() {
    job_.join();
    if (in_flight_) in_flight_->reset();
    in_flight_ = nullptr;
}

void SceneQueue::submit() {
    join();
    Scene& s = scenes_[current_];
    if (s.empty()) return;
    in_flight_ = &s;
    job_.start(s.tile_count(), [&s](int tile) { s.draw_tile(tile); });
    current_ ^= 1;
}

void SceneQueue::finish() {
    join();
    scenes_[current_].rasterize();
}

void Scene::reset() {
    for (std::vector<std::uint32_t>& b : bins_) b.clear();
    triangles_.clear();
    lines_.clear();
    points_.clear();
    clears_.clear();
    commands_ = 0;
    bytes_ = 0;
    states_used_ = 0;
    last_state_ = last_variant_ = nullptr;
    // The spent arrays keep their capacity for the next scene's batches (up to a budget's worth:
    // a fresh array per batch costs an allocation and its page faults).
    for (std::vector<PipelineVertex>& v : vertex_arrays_) keep_spare(std::move(v));
    vertex_arrays_.clear();
    chunk_used_ = 0;
    chunk_fill_ = kChunkVertices;
}

}  // namespace fixpipe::raster
