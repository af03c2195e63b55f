#include "trace/trace_recorder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "fragment/texture_env.hpp"

namespace fixpipe::trace {

namespace {

// Frames kept for the stepper; when more primitives are drawn, the stride between frames doubles.
constexpr std::size_t kMaxFrames = 120;

const char* mode_name(PrimitiveMode m) {
    switch (m) {
        case PrimitiveMode::Points: return "GL_POINTS";
        case PrimitiveMode::Lines: return "GL_LINES";
        case PrimitiveMode::LineLoop: return "GL_LINE_LOOP";
        case PrimitiveMode::LineStrip: return "GL_LINE_STRIP";
        case PrimitiveMode::Triangles: return "GL_TRIANGLES";
        case PrimitiveMode::TriangleStrip: return "GL_TRIANGLE_STRIP";
        case PrimitiveMode::TriangleFan: return "GL_TRIANGLE_FAN";
        case PrimitiveMode::Quads: return "GL_QUADS";
        case PrimitiveMode::QuadStrip: return "GL_QUAD_STRIP";
        case PrimitiveMode::Polygon: return "GL_POLYGON";
    }
    return "?";
}

// Names of the clip planes in ClipBits order, then the user planes.
std::string plane_names(std::uint32_t planes) {
    static const char* const kNames[6] = {"x <= w (right)", "x >= -w (left)", "y <= w (top)",
                                          "y >= -w (bottom)", "z >= -w (near)", "z <= w (far)"};
    std::string s;
    for (int p = 0; p < 32; ++p) {
        if (!(planes >> p & 1u)) continue;
        if (!s.empty()) s += ", ";
        if (p < 6) s += kNames[p];
        else if (p >= kUserClipShift) s += "user plane " + std::to_string(p - kUserClipShift);
    }
    return s;
}

bool same_position(const PipelineVertex& a, const PipelineVertex& b) {
    return a.clip[0] == b.clip[0] && a.clip[1] == b.clip[1] && a.clip[2] == b.clip[2] && a.clip[3] == b.clip[3];
}

// Where a clipper-made vertex lies: the input edge it is on (least-squares t in clip space) and
// the frustum planes it touches.
NewVertexRecord describe_new_vertex(const PipelineVertex& p, const PipelineVertex* in[3], float fb_height) {
    NewVertexRecord r;
    float best = INFINITY;
    for (int e = 0; e < 3; ++e) {
        const PipelineVertex& a = *in[e];
        const PipelineVertex& b = *in[(e + 1) % 3];
        float d2 = 0, dot = 0;
        for (int c = 0; c < 4; ++c) {
            d2 += (b.clip[c] - a.clip[c]) * (b.clip[c] - a.clip[c]);
            dot += (p.clip[c] - a.clip[c]) * (b.clip[c] - a.clip[c]);
        }
        if (!(d2 > 0)) continue;
        const float t = dot / d2;
        float res = 0, scale = 0;
        for (int c = 0; c < 4; ++c) {
            const float q = a.clip[c] + t * (b.clip[c] - a.clip[c]);
            res += (p.clip[c] - q) * (p.clip[c] - q);
            scale += p.clip[c] * p.clip[c];
        }
        if (res < best && t >= -1e-4f && t <= 1.0001f && res <= 1e-8f * (scale + 1.0f)) {
            best = res;
            r.t = t;
            r.from = e;
            r.to = (e + 1) % 3;
        }
    }
    const float w = p.clip[3], tol = 1e-5f * (std::fabs(w) + 1.0f);
    std::uint32_t on = 0;
    const float d[6] = {w - p.clip[0], w + p.clip[0], w - p.clip[1], w + p.clip[1], w + p.clip[2], w - p.clip[2]};
    for (int k = 0; k < 6; ++k)
        if (std::fabs(d[k]) <= tol) on |= 1u << k;
    r.planes = plane_names(on);
    for (int c = 0; c < 4; ++c) r.clip[c] = p.clip[c];
    r.window[0] = p.window[0];
    r.window[1] = fb_height - p.window[1];
    r.window[2] = p.window[2];
    return r;
}

}  // namespace

TraceRecorder::TraceRecorder(TraceConfig config) : config_(std::move(config)) {
    // Frames spread evenly over the primitives the limit lets us record.
    frame_stride_ = std::max<long long>(1, (config_.limit + static_cast<long long>(kMaxFrames) - 1) / static_cast<long long>(kMaxFrames));
    for (const TracedPixel& p : config_.pixels) {
        PixelRecord r;
        r.x = p.x;
        r.y = p.y;
        pixels_.push_back(r);
    }
}

void TraceRecorder::resize(const Framebuffer& fb) {
    const int w = fb.color.width, h = fb.color.height;
    if (w == width_ && h == height_) return;
    width_ = w;
    height_ = h;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    primitive_id_.assign(n, -1);
    overdraw_.assign(n, 0);
    mip_level_.assign(n, -1.0f);
}

void TraceRecorder::begin_batch(const Framebuffer& fb, const VertexBatch& in, const std::vector<PipelineVertex>& processed,
                                const VertexStageState& vs, const ViewportTransform& viewport, PrimitiveMode mode,
                                bool continues_draw, bool indexed) {
    resize(fb);
    fb_ = &fb;
    if (!continues_draw || draw_ < 0) {
        ++draw_;
        batch_vertex_base_ = 0;
        // A draw is recorded when it is in draws=A-B and the limit still has room.
        draw_in_range_ = draw_ >= config_.first_draw && draw_ <= config_.last_draw;
        draw_recorded_ = draw_in_range_ && recorded_primitives_ < config_.limit;
        if (draw_in_range_ && !draw_recorded_) capped_ = true;
        if (draw_recorded_) {
            DrawRecord d;
            d.id = draw_;
            d.call = indexed ? "glDrawElements" : "glBegin/glEnd";
            d.mode = mode_name(mode);
            d.modelview = vs.modelview;
            d.modelview_projection = vs.modelview_projection;
            // The pipeline's y runs down the window; GL's window y = H - y_down.
            for (int c = 0; c < 3; ++c) {
                d.viewport_scale[c] = viewport.scale[c];
                d.viewport_offset[c] = viewport.translate[c];
            }
            d.viewport_scale[1] = -viewport.scale[1];
            d.viewport_offset[1] = static_cast<float>(fb.color.height) - viewport.translate[1];
            draws_.push_back(std::move(d));
        }
    } else if (batch_in_) {
        batch_vertex_base_ += static_cast<long long>(batch_in_->size());
    }
    if (draw_recorded_ && !draws_.empty()) draws_.back().vertex_count += static_cast<long long>(in.size());
    batch_in_ = &in;
    batch_out_ = &processed;
    vertex_state_ = vs;
    mode_ = mode;
}

VertexRecord TraceRecorder::vertex_record(int i) const {
    const SubmittedVertex& in = (*batch_in_)[static_cast<std::size_t>(i)];
    const PipelineVertex& v = (*batch_out_)[static_cast<std::size_t>(i)];
    VertexRecord r;
    r.index = static_cast<int>(batch_vertex_base_ + i);
    std::copy_n(in.position.data(), 4, r.object);
    std::copy_n(v.eye, 4, r.eye);
    std::copy_n(v.clip, 4, r.clip);
    std::copy_n(v.varying + kVaryingColor, 4, r.color);
    std::copy_n(v.varying + kVaryingTexcoord, 4, r.texcoord);
    if (v.clip_mask == 0) {
        r.projected = true;
        for (int c = 0; c < 3; ++c) r.ndc[c] = v.clip[c] / v.clip[3];
        r.window[0] = v.window[0];
        r.window[1] = static_cast<float>(height_) - v.window[1];
        r.window[2] = v.window[2];
        r.window_fixed[0] = raster::snap_coordinate(v.window[0]);
        r.window_fixed[1] = raster::snap_coordinate(v.window[1]);
    }
    if (vertex_state_.lighting) {  // the same call the vertex stage made, now with its terms
        LitColors lit;
        r.lit = true;
        shade_vertex(*vertex_state_.lighting, v.eye, in.normal.data(), in.color.data(), in.material, lit, &r.lighting);
    }
    return r;
}

bool TraceRecorder::begin_primitive(PrimitiveKind kind, int i0, int i1, int i2, int provoking) {
    const long long id = next_primitive_++;
    current_id_ = id;
    current_ = nullptr;
    if (config_.step >= 0 && id >= config_.step) return false;
    if (!draw_recorded_ || draws_.empty()) return true;
    if (recorded_primitives_ >= config_.limit) {
        if (!capped_ && fb_) keep_tail_frame(*fb_);  // the picture as the last recorded primitive left it
        capped_ = true;
        return true;
    }
    ++recorded_primitives_;
    PrimitiveRecord p;
    p.id = id;
    p.draw = draw_;
    p.kind = kind;
    const int idx[3] = {i0, i1, i2};
    const int n = kind == PrimitiveKind::Triangle ? 3 : kind == PrimitiveKind::Line ? 2 : 1;
    for (int k = 0; k < n; ++k) p.vertices.push_back(vertex_record(idx[k]));
    p.provoking = provoking;
    draws_.back().primitives.push_back(std::move(p));
    current_ = &draws_.back().primitives.back();
    return true;
}

void TraceRecorder::take_frame(const Framebuffer& fb, long long primitive) {
    snapshot(fb);
    frames_.push_back(Frame{primitive, encode_png(final_color_)});
}

void TraceRecorder::end_primitive(const Framebuffer& fb) {
    if (!current_) return;
    const long long k = recorded_primitives_;  // 1-based number of this recorded primitive
    if ((k - 1) % frame_stride_ == 0) {  // the first recorded primitive, then every stride-th
        take_frame(fb, current_->id);
        if (frames_.size() > kMaxFrames) {  // keep every other frame
            frame_stride_ *= 2;
            std::vector<Frame> kept;
            for (std::size_t i = 1; i < frames_.size(); i += 2) kept.push_back(std::move(frames_[i]));
            frames_ = std::move(kept);
        }
    }
    current_ = nullptr;
}

void TraceRecorder::rejected(const char* why) {
    if (current_) current_->rejected = why;
}

void TraceRecorder::clipped(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                            std::uint32_t planes, const PipelineVertex* out, int count) {
    if (!current_) return;
    current_->clipped = true;
    current_->clip_planes = plane_names(planes);
    current_->clip_output_vertices = count;
    const PipelineVertex* in[3] = {&a, &b, &c};
    for (int k = 0; k < count; ++k) {
        if (same_position(out[k], a) || same_position(out[k], b) || same_position(out[k], c)) continue;
        current_->new_vertices.push_back(describe_new_vertex(out[k], in, static_cast<float>(height_)));
    }
}

void TraceRecorder::clipped_line(const PipelineVertex& a, const PipelineVertex& b, std::uint32_t planes, bool kept,
                                 const PipelineVertex& ca, const PipelineVertex& cb) {
    if (!current_) return;
    current_->clipped = true;
    current_->clip_planes = plane_names(planes);
    current_->clip_output_vertices = kept ? 2 : 0;
    if (!kept) return;
    const PipelineVertex* in[3] = {&a, &b, &b};
    for (const PipelineVertex* p : {&ca, &cb})
        if (!same_position(*p, a) && !same_position(*p, b))
            current_->new_vertices.push_back(describe_new_vertex(*p, in, static_cast<float>(height_)));
}

void TraceRecorder::window_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                                    const raster::PixelRect& clip, const raster::TriangleOptions& opt) {
    if (!current_) return;
    RasterRecord r;
    r.has_setup = true;
    r.vertex_count = 3;
    const PipelineVertex* v[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
        r.window[k][0] = v[k]->window[0];
        r.window[k][1] = static_cast<float>(height_) - v[k]->window[1];
    }
    raster::TriangleSetup ts;
    const raster::TriangleFate fate = raster::setup_triangle(a, b, c, clip, opt, ts);
    r.signed_area = static_cast<float>(static_cast<double>(ts.t.area) / 65536.0);
    r.front = ts.front;
    switch (fate) {
        case raster::TriangleFate::Rasterized: r.fate = "rasterized"; break;
        case raster::TriangleFate::ZeroArea: r.fate = "dropped: zero area after snapping to 1/256 pixel"; break;
        case raster::TriangleFate::Culled:
            r.fate = std::string("culled: ") + (ts.front ? "front" : "back") + "-facing (glCullFace " +
                     (opt.cull == raster::CullMode::Front ? "GL_FRONT" : opt.cull == raster::CullMode::Back ? "GL_BACK"
                                                                                                          : "GL_FRONT_AND_BACK") +
                     ", glFrontFace " + (opt.front_face_ccw ? "GL_CCW" : "GL_CW") + ")";
            break;
        case raster::TriangleFate::NoPixels: r.fate = "no pixel centre inside the scissor/framebuffer bounds"; break;
    }
    if (fate == raster::TriangleFate::Rasterized || fate == raster::TriangleFate::NoPixels)
        for (int k = 0; k < 3; ++k) {
            r.edges[k][0] = ts.e[k].c;
            r.edges[k][1] = ts.e[k].dcdx;
            r.edges[k][2] = ts.e[k].dcdy;
        }
    current_->raster.push_back(r);
}

void TraceRecorder::window_line_or_point() {
    if (!current_) return;
    RasterRecord r;
    r.fate = "rasterized";
    r.vertex_count = current_->kind == PrimitiveKind::Line ? 2 : 1;
    current_->raster.push_back(r);
}

RasterRecord* TraceRecorder::current_raster() {
    return current_ && !current_->raster.empty() ? &current_->raster.back() : nullptr;
}

PixelRecord* TraceRecorder::traced_pixel(int x, int row) {
    const int y = height_ - 1 - row;
    for (PixelRecord& p : pixels_)
        if (p.x == x && p.y == y) return &p;
    return nullptr;
}

void TraceRecorder::fragment_span(const FragmentState& state, const FragmentSpan& span) {
    std::uint64_t mask = span.mask;
    // Step mode by fragments: only the first step_fragments fragments go on.
    if (config_.step_fragments >= 0) {
        const long long left = config_.step_fragments - fragments_seen_;
        if (left <= 0) mask = 0;
        else
            while (std::popcount(mask) > left) mask &= ~(std::uint64_t{1} << (63 - std::countl_zero(mask)));
    }
    if (!mask) return;
    const int count = std::popcount(mask);
    fragments_seen_ += count;
    const int y = height_ - 1 - span.row;
    if (RasterRecord* r = current_raster()) {
        r->fragments += count;
        const int first = span.x + std::countr_zero(mask), last = span.x + 63 - std::countl_zero(mask);
        if (!r->has_bbox) {
            r->has_bbox = true;
            r->bbox[0] = first;
            r->bbox[1] = y;
            r->bbox[2] = last;
            r->bbox[3] = y;
        } else {
            r->bbox[0] = std::min(r->bbox[0], first);
            r->bbox[1] = std::min(r->bbox[1], y);
            r->bbox[2] = std::max(r->bbox[2], last);
            r->bbox[3] = std::max(r->bbox[3], y);
        }
    }
    if (current_) current_->fragments += count;
    const std::size_t row_base = static_cast<std::size_t>(span.row) * width_;
    for (std::uint64_t m = mask; m; m &= m - 1) ++overdraw_[row_base + span.x + std::countr_zero(m)];
    if (state.texture && state.texture->count) {
        textured_ = true;
        float level[FragmentSpan::kMaxLength];
        texture_levels(state.texture->units[0], span, mask, level);
        for (std::uint64_t m = mask; m; m &= m - 1) {
            const int i = std::countr_zero(m);
            mip_level_[row_base + span.x + i] = level[i];
        }
    }

    // The chosen pixels: one at a time through the probed per-fragment code (draws=A-B only).
    for (PixelRecord& p : pixels_) {
        if (!draw_in_range_) break;
        if (p.y != y || p.x < span.x || p.x >= span.x + span.length) continue;
        const int i = p.x - span.x;
        if (!(mask >> i & 1u)) continue;
        mask &= ~(std::uint64_t{1} << i);
        FragmentSpan one;
        one.begin(p.x, span.row, 1);
        one.front_facing = span.front_facing;
        one.planes = span.planes;
        one.w_plane = span.w_plane;
        one.z[0] = span.z[i];
        for (int k = 0; k < kMaxVaryings; ++k) one.varying[k][0] = span.varying[k][i];
        HistoryEntry e;
        e.draw = draw_;
        e.primitive = current_id_;
        e.front_facing = span.front_facing;
        e.alpha_func = state.ops.alpha_func;
        e.alpha_ref = state.ops.alpha_ref;
        e.depth_func = state.depth_func;
        const StencilFaceConfig& sf = span.front_facing ? state.ops.stencil_front : state.ops.stencil_back;
        e.stencil_func = sf.func;
        e.stencil_ref = sf.ref;
        e.blend = state.ops.blend_cfg;
        process_fragment_probed(state, one, e.probe);
        if (e.probe.written) primitive_id_[row_base + p.x] = current_id_;
        std::copy_n(e.probe.color_after, 4, p.last_known);
        p.has_last = true;
        if (static_cast<long long>(p.history.size()) < config_.limit) p.history.push_back(e);
        else p.capped = capped_ = true;
    }
    if (!mask) return;
    FragmentSpan rest = span;
    rest.mask = mask;
    const std::uint64_t written = process_fragments(state, rest);
    for (std::uint64_t m = written; m; m &= m - 1) primitive_id_[row_base + span.x + std::countr_zero(m)] = current_id_;
}

void TraceRecorder::snapshot(const Framebuffer& fb) {
    resize(fb);
    const ColorBuffer& cb = fb.color;
    final_color_.width = width_;
    final_color_.height = height_;
    final_color_.rgba.assign(static_cast<std::size_t>(width_) * height_ * 4, 0);
    if (!cb.pixels) return;
    for (int row = 0; row < height_; ++row)
        for (int x = 0; x < width_; ++x) {
            const std::uint8_t* src = cb.address(x, row);
            std::uint8_t* dst = &final_color_.rgba[(static_cast<std::size_t>(row) * width_ + x) * 4];
            for (int c = 0; c < 4; ++c) dst[c] = cb.offset[c] >= 0 ? src[cb.offset[c]] : (c == 3 ? 255 : 0);
        }
    const DepthBuffer& db = fb.depth;
    if (db.format == DepthFormat::None || db.width != width_ || db.height != height_) {
        final_depth_.clear();
    } else {
        final_depth_.resize(static_cast<std::size_t>(width_) * height_);
        const float scale = 1.0f / static_cast<float>(db.max_value());
        for (int row = 0; row < height_; ++row)
            for (int x = 0; x < width_; ++x)
                final_depth_[static_cast<std::size_t>(row) * width_ + x] = static_cast<float>(db.get(x, row)) * scale;
    }
}

void TraceRecorder::framebuffer_changed(const Framebuffer& fb, const char* what) {
    if (!fb.color.pixels) return;
    snapshot(fb);
    // A traced pixel that changed outside the recorded fragments gets an event in its history, so
    // that the history always ends with the colour the framebuffer holds.
    for (PixelRecord& p : pixels_) {
        if (p.x >= width_ || p.y >= height_) continue;
        const std::uint8_t* now = &final_color_.rgba[(static_cast<std::size_t>(height_ - 1 - p.y) * width_ + p.x) * 4];
        if (p.has_last && std::equal(now, now + 4, p.last_known)) continue;
        HistoryEntry e;
        e.event = what;
        e.draw = draw_;
        std::copy_n(p.last_known, 4, e.probe.color_before);
        std::copy_n(now, 4, e.probe.color_after);
        e.probe.written = true;
        std::copy_n(now, 4, p.last_known);
        p.has_last = true;
        if (static_cast<long long>(p.history.size()) < config_.limit) p.history.push_back(e);
        else p.capped = capped_ = true;
    }
}

void TraceRecorder::end_batch(const Framebuffer& fb) {
    fb_ = nullptr;
    framebuffer_changed(fb, draw_recorded_ ? "changed by fragments not traced" : "unrecorded draw (outside draws=)");
    // The stepper's last frame: the framebuffer after the last recorded primitive (encoded when
    // the trace is written). A draw capped in the middle kept it when the cap was reached.
    if (!capped_) keep_tail_frame(fb);
}

void TraceRecorder::keep_tail_frame(const Framebuffer& fb) {
    if (!draw_recorded_ || draws_.empty() || draws_.back().primitives.empty()) return;
    const long long last = draws_.back().primitives.back().id;
    if (tail_primitive_ == last) return;
    snapshot(fb);
    tail_primitive_ = last;
    tail_image_ = final_color_;
}

std::vector<TraceRecorder::Frame> TraceRecorder::frames() const {
    std::vector<Frame> all = frames_;
    if (tail_primitive_ >= 0 && (all.empty() || all.back().primitive < tail_primitive_))
        all.push_back(Frame{tail_primitive_, encode_png(tail_image_)});
    return all;
}

bool TraceRecorder::write(const Framebuffer* fb, std::string& error) {
    if (fb && fb->color.pixels) framebuffer_changed(*fb, "changed outside the fragment pipeline");
    written_ = true;
    active_ = false;
    return write_trace_file(*this, error);
}

}  // namespace fixpipe::trace
