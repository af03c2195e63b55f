#include "primitive/assembly.hpp"

#include "primitive/clip.hpp"
#include "raster/line_point.hpp"
#include "raster/line_stipple.hpp"
#include "raster/polygon_offset.hpp"
#include "raster/smooth_line.hpp"
#include "trace/trace_recorder.hpp"

namespace fixpipe {

namespace {

// Edge-flag bits of a triangle: bit k set when edge k -> k+1 is a boundary edge to draw in
// polygon mode LINE (and its start vertex a point in mode POINT).
constexpr unsigned kEdge01 = 1, kEdge12 = 2, kEdge20 = 4, kAllEdges = 7;

// The fragment sink of a batch, and the sink for another FragmentState (polygon offset, stipple).
FragmentSink sink_for(const FragmentSink&, const FragmentState* fs) { return FragmentSink{fs}; }
trace::TracedFragmentSink sink_for(const trace::TracedFragmentSink& t, const FragmentState* fs) {
    return trace::TracedFragmentSink{fs, t.recorder};
}

// Sink is FragmentSink, or TracedFragmentSink for traced batches: every tracing hook below is an
// `if constexpr (kTraced)`, so the untraced instantiation has none of them.
template <class Sink>
class PrimitiveRasterizer {
    static constexpr bool kTraced = Sink::kTraced;

public:
    PrimitiveRasterizer(const PrimitiveState& s, std::vector<PipelineVertex>& v, Sink sink)
        : s_(s), v_(v), sink_(sink) {
        tri_.varyings = &s.varyings;
        tri_.two_sided = s.two_sided;
        tri_.constant_slots = s.constant_slots;
        tri_.cull = s.cull;
        tri_.front_face_ccw = s.front_face_ccw;
        unfilled_ = s.front_mode != PolygonMode::Fill || s.back_mode != PolygonMode::Fill;
        if constexpr (!kTraced) {
            if (s.scene) {
                scene_ = s.scene;
                state_ = scene_->bind(s.fragment, s.varyings, s.clip_rect);
                varyings_ = &state_->varyings;  // binned primitives outlive the batch's state
                tri_.varyings = varyings_;
            }
        }
    }

    bool unfilled() const { return unfilled_; }

    // Triangle (i0, i1, i2); its provoking vertex is always the third, i2, by construction of the
    // decompositions below. `edges` says which edges are polygon boundaries.
    void triangle(int i0, int i1, int i2, unsigned edges) {
        if constexpr (kTraced) {
            if (!sink_.recorder->begin_primitive(trace::PrimitiveKind::Triangle, i0, i1, i2, 2)) return;
            triangle_stages(i0, i1, i2, edges);
            sink_.recorder->end_primitive(*framebuffer_of(s_));
        } else {
            triangle_stages(vertex_of(i0), vertex_of(i1), vertex_of(i2), edges);
        }
    }
    void line(int i0, int i1) {
        if constexpr (kTraced) {
            if (!sink_.recorder->begin_primitive(trace::PrimitiveKind::Line, i0, i1, i1, 1)) return;
            line_stages(i0, i1);
            sink_.recorder->end_primitive(*framebuffer_of(s_));
        } else {
            line_stages(vertex_of(i0), vertex_of(i1));
        }
    }
    void point(int i) {
        if constexpr (kTraced) {
            if (!sink_.recorder->begin_primitive(trace::PrimitiveKind::Point, i, i, i, 0)) return;
            point_stages(i);
            sink_.recorder->end_primitive(*framebuffer_of(s_));
        } else {
            point_stages(vertex_of(i));
        }
    }

private:
    // The processed vertex of the draw's i-th vertex (traced batches are never element-indexed).
    int vertex_of(int i) const { return s_.elements ? static_cast<int>(s_.elements[i]) : i; }

    void reject(const char* why) {
        if constexpr (kTraced) sink_.recorder->rejected(why);
    }

    void triangle_stages(int i0, int i1, int i2, unsigned edges) {
        const PipelineVertex &va = v_[i0], &vb = v_[i1], &vc = v_[i2];
        const std::uint8_t any = va.clip_mask | vb.clip_mask | vc.clip_mask;
        if (any & kClipInvalid) return reject("a vertex has a non-finite clip coordinate or w = 0");
        if (va.clip_mask & vb.clip_mask & vc.clip_mask) return reject("all vertices outside one clip plane");
        const PipelineVertex* flat = s_.flat_shading ? &v_[i2] : nullptr;
        // User clip planes (issue 6): bits kUserClipShift + i, clipped after the frustum planes.
        std::uint32_t user_any = 0;
        if (s_.frag_ops.clip.count) {
            const std::uint32_t ua = user_clip_mask(va, s_.frag_ops.clip), ub = user_clip_mask(vb, s_.frag_ops.clip),
                                uc = user_clip_mask(vc, s_.frag_ops.clip);
            if (ua & ub & uc) return reject("all vertices outside one user clip plane");
            user_any = ua | ub | uc;
        }
        if (!any && !user_any && !unfilled_) {
            // Edge flags do not matter: the batch's own vertices, which the scene keeps.
            stable_vertices_ = true;
            window_triangle(va, vb, vc, flat, true, true);
            stable_vertices_ = false;
            return;
        }
        // Edge flags of this triangle's boundary edges (unfilled modes, clipping).
        PipelineVertex a = va, b = vb, c = vc;
        a.edge_flag = a.edge_flag && (edges & kEdge01);
        b.edge_flag = b.edge_flag && (edges & kEdge12);
        c.edge_flag = c.edge_flag && (edges & kEdge20);
        if (!any && !user_any) {
            window_triangle(a, b, c, flat, true, true);
            return;
        }
        ClippedPolygon poly;
        if (user_any) clip_triangle_user(a, b, c, any | user_any, s_.frag_ops.clip, s_.viewport, poly);
        else clip_triangle(a, b, c, any, s_.viewport, poly);
        if constexpr (kTraced) sink_.recorder->clipped(a, b, c, any | user_any, poly.v, poly.count);
        // Fan from vertex 0 (the provoking vertex), in the order Mesa's clipper emits.
        for (int i = 2; i < poly.count; ++i)
            window_triangle(poly.v[i - 1], poly.v[i], poly.v[0], flat, i == 2, i == poly.count - 1);
    }

    void line_stages(int i0, int i1) {
        const PipelineVertex& a = v_[i0];
        const PipelineVertex& b = v_[i1];
        const std::uint8_t any = a.clip_mask | b.clip_mask;
        if (any & kClipInvalid) return reject("a vertex has a non-finite clip coordinate or w = 0");
        if (a.clip_mask & b.clip_mask) return reject("both vertices outside one clip plane");
        raster::LineOptions opt;
        opt.varyings = varyings_;
        opt.flat = s_.flat_shading ? &b : nullptr;  // lines: the second vertex
        opt.constant_slots = s_.constant_slots;
        opt.width = s_.line_width;
        std::uint32_t user_any = 0;
        if (s_.frag_ops.clip.count) {  // user clip planes (issue 6)
            const std::uint32_t ua = user_clip_mask(a, s_.frag_ops.clip), ub = user_clip_mask(b, s_.frag_ops.clip);
            if (ua & ub) return reject("both vertices outside one user clip plane");
            user_any = ua | ub;
        }
        if (!any && !user_any) {
            draw_line(a, b, opt);
            return;
        }
        PipelineVertex ca, cb;
        const bool kept = user_any ? clip_line_user(a, b, any | user_any, s_.frag_ops.clip, s_.viewport, ca, cb)
                                   : clip_line(a, b, s_.viewport, ca, cb);
        if constexpr (kTraced) sink_.recorder->clipped_line(a, b, any | user_any, kept, ca, cb);
        if (kept) draw_line(ca, cb, opt);
    }

    void point_stages(int i) {
        const PipelineVertex& v = v_[i];
        if (v.clip_mask) return reject("outside the view volume (a point is discarded whole)");
        if (s_.frag_ops.clip.count && user_clip_mask(v, s_.frag_ops.clip))
            return reject("outside a user clip plane");
        raster::PointOptions opt;
        opt.varyings = varyings_;
        opt.size = s_.point_size;
        opt.smooth = s_.frag_ops.point_smooth;  // issue 6
        // Point parameters (issue 6): the size derived from the eye distance, clamped to [min, max].
        const PointSizeConfig& psz = s_.frag_ops.point_size;
        if (psz.attenuated || psz.min > 1.0f || psz.max < psz.size) opt.size = psz.derived(v.eye[2]);
        opt.flat = s_.flat_shading;
        opt.constant_slots = s_.constant_slots;
        draw_point(v, opt);
    }

    // A triangle in window coordinates. first_in_fan / last_in_fan tell which of the fan's
    // closing edges are boundary edges of the clipped polygon (for unfilled modes).
    void window_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                         const PipelineVertex* flat, bool first_in_fan, bool last_in_fan) {
        raster::TriangleOptions opt = tri_;
        opt.flat = flat;
        if constexpr (kTraced) sink_.recorder->window_triangle(a, b, c, s_.clip_rect, opt);
        if (!unfilled_) {
            fill_triangle(a, b, c, opt);
            return;
        }
        // Unfilled modes decide facing in float on window coordinates, as Mesa's draw stages do.
        const float dx01 = a.window[0] - b.window[0], dy01 = a.window[1] - b.window[1];
        const float dx20 = c.window[0] - a.window[0], dy20 = c.window[1] - a.window[1];
        const float area = dx01 * dy20 - dx20 * dy01;
        if (!(area != 0.0f)) return;
        const bool front = (area > 0.0f) == s_.front_face_ccw;
        if (s_.cull == raster::CullMode::FrontAndBack || (s_.cull == raster::CullMode::Front && front) ||
            (s_.cull == raster::CullMode::Back && !front))
            return;
        const PolygonMode mode = front ? s_.front_mode : s_.back_mode;
        if (mode == PolygonMode::Fill) {
            opt.cull = raster::CullMode::None;
            fill_triangle(a, b, c, opt);
            return;
        }
        // In a fan (a, b, c) = (p[i-1], p[i], p[0]): a->b is a polygon edge; b->c only for the last
        // triangle; c->a only for the first.
        const bool draw_ab = a.edge_flag, draw_bc = last_in_fan && b.edge_flag, draw_ca = first_in_fan && c.edge_flag;
        // Polygon offset of modes LINE and POINT (issue 6): Mesa's draw stage offsets the vertices.
        PipelineVertex off_v[3] = {a, b, c};
        if (mode == PolygonMode::Line ? s_.frag_ops.offset.line : s_.frag_ops.offset.point) {
            const float o = raster::unfilled_offset(a, b, c, s_.frag_ops.offset);
            for (PipelineVertex& ov : off_v) raster::offset_vertex(ov, o);
        }
        if (mode == PolygonMode::Line) {
            raster::LineOptions lo;
            lo.varyings = varyings_;
            lo.flat = flat;
            lo.constant_slots = s_.constant_slots;
            lo.width = s_.line_width;
            stipple_counter_ = 0;  // line stipple restarts with each polygon (issue 6)
            // Mesa draws the outline starting with the edge that leaves the provoking vertex (the
            // third); later edges overwrite shared pixels, so the order is part of the picture.
            if (draw_ca) draw_line(off_v[2], off_v[0], lo);
            if (draw_ab) draw_line(off_v[0], off_v[1], lo);
            if (draw_bc) draw_line(off_v[1], off_v[2], lo);
        } else {
            raster::PointOptions po;
            po.varyings = varyings_;
            po.size = s_.point_size;
            po.smooth = s_.frag_ops.point_smooth;  // issue 6
            po.flat = flat != nullptr;
            po.constant_slots = s_.constant_slots;
            if (draw_ca) draw_point(flat_copy(off_v[2], flat), po);
            if (draw_ab) draw_point(flat_copy(off_v[0], flat), po);
            if (draw_bc) draw_point(flat_copy(off_v[1], flat), po);
        }
    }

    void draw_point(const PipelineVertex& v, const raster::PointOptions& opt) {
        if (s_.select_feedback) return s_.select_feedback->point(v);  // GL_SELECT / GL_FEEDBACK
        if constexpr (kTraced) sink_.recorder->window_line_or_point();
        if (scene_) return scene_->point(v, opt, state_);
        raster::rasterize_point(v, s_.clip_rect, opt, sink_);
    }

    // A line in window coordinates, cut into dashes when line stipple is on (issue 6).
    void draw_line(const PipelineVertex& a, const PipelineVertex& b, const raster::LineOptions& opt) {
        if (!s_.frag_ops.line_stipple.enabled) {
            one_line(a, b, opt);
            return;
        }
        raster::stipple_line(a, b, s_.frag_ops.line_stipple, stipple_counter_,
                             [&](const PipelineVertex& p, const PipelineVertex& q) { one_line(p, q, opt); });
    }
    void one_line(const PipelineVertex& a, const PipelineVertex& b, const raster::LineOptions& opt) {
        if (s_.select_feedback) return s_.select_feedback->line(a, b, false);  // GL_SELECT / GL_FEEDBACK
        if constexpr (kTraced) sink_.recorder->window_line_or_point();
        if (scene_) return scene_->line(a, b, opt, s_.frag_ops.line_smooth, state_);
        if (s_.frag_ops.line_smooth) raster::rasterize_smooth_line(a, b, s_.clip_rect, opt, sink_);  // GL_LINE_SMOOTH
        else raster::rasterize_line(a, b, s_.clip_rect, opt, sink_);
    }

    // A filled triangle, with polygon offset and polygon stipple when enabled (issue 6).
    void fill_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                       const raster::TriangleOptions& opt) {
        if (s_.select_feedback) {  // GL_SELECT / GL_FEEDBACK: report what survives culling
            bool front = true;
            if (!raster::drawable_position(a.window[0], a.window[1]) || !raster::drawable_position(b.window[0], b.window[1]) ||
                !raster::drawable_position(c.window[0], c.window[1]))
                return;  // not finite or too far out to snap, as the rasterizer drops it
            if (raster::triangle_facing(raster::snap_triangle(a, b, c).area, opt, front))
                s_.select_feedback->triangle(a, b, c);
            return;
        }
        const PrimitiveOpsConfig& ops = s_.frag_ops;
        if (!ops.offset.fill && !ops.polygon_stipple) {
            emit_triangle(a, b, c, opt, &s_.fragment, true);
            return;
        }
        FragmentState fs = s_.fragment;
        fs.ops.polygon_stipple = ops.polygon_stipple;
        // Filled triangles: the offset is added to each fragment's z before the clamp (rules section 4).
        if (ops.offset.fill) fs.ops.z_offset = raster::fill_offset(a, b, c, ops.offset);
        emit_triangle(a, b, c, opt, &fs, false);
    }

    // To the scene (raster/scene.hpp), or at once for a traced batch. `batch_state`: fs is the
    // batch's own fragment state (else a triangle's variant of it).
    void emit_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c,
                       const raster::TriangleOptions& opt, const FragmentState* fs, bool batch_state) {
        if (scene_) {
            scene_->triangle(a, b, c, stable_vertices_, opt, batch_state ? state_ : scene_->bind_variant(state_, *fs));
            return;
        }
        raster::rasterize_triangle(a, b, c, s_.clip_rect, opt, sink_for(sink_, fs));
    }

    PipelineVertex flat_copy(const PipelineVertex& v, const PipelineVertex* flat) const {
        PipelineVertex out = v;
        if (flat)
            for (int k = 0; k < kMaxVaryings; ++k) out.varying[k] = flat->varying[k];
        return out;
    }

    static const Framebuffer* framebuffer_of(const PrimitiveState& s) { return s.framebuffer; }

    const PrimitiveState& s_;
    std::vector<PipelineVertex>& v_;
    Sink sink_;
    raster::Scene* scene_ = nullptr;                // primitives are binned here when set
    const raster::SceneState* state_ = nullptr;     // the batch's snapshot in the scene
    const VaryingSet* varyings_ = &s_.varyings;     // the slots to interpolate (the snapshot's when binned)
    bool stable_vertices_ = false;                  // the triangle being drawn uses the batch's own vertices
    raster::TriangleOptions tri_;
    bool unfilled_ = false;
    int stipple_counter_ = 0;  // line stipple position along a strip (issue 6)

public:
    void reset_stipple() { stipple_counter_ = 0; }
};

template <class Sink>
void assemble(const PrimitiveState& s, PrimitiveMode mode, std::vector<PipelineVertex>& v, Sink sink) {
    const int n = s.elements ? s.element_count : static_cast<int>(v.size());
    bool any_clipped = false;
    for (PipelineVertex& pv : v) {
        if (pv.clip_mask == 0) s.viewport.project(pv);
        else any_clipped = true;
        if (s.frag_ops.clip.count && user_clip_mask(pv, s.frag_ops.clip)) any_clipped = true;  // user planes (issue 6)
    }
    PrimitiveRasterizer<Sink> r(s, v, sink);
    // Quads: which diagonal (rules section 2).
    const bool direct_quads = !s.indexed && !s.flat_shading && !any_clipped && !r.unfilled();

    switch (mode) {
        case PrimitiveMode::Points:
            for (int i = 0; i < n; ++i) r.point(i);
            break;
        case PrimitiveMode::Lines:
            for (int i = 0; i + 1 < n; i += 2) {
                r.reset_stipple();  // each separate segment restarts the stipple pattern
                r.line(i, i + 1);
            }
            break;
        case PrimitiveMode::LineStrip:
            for (int i = 0; i + 1 < n; ++i) r.line(i, i + 1);
            break;
        case PrimitiveMode::LineLoop:
            for (int i = 0; i + 1 < n; ++i) r.line(i, i + 1);
            if (n >= 2) r.line(n - 1, 0);
            break;
        case PrimitiveMode::Triangles:
            for (int i = 0; i + 2 < n; i += 3) r.triangle(i, i + 1, i + 2, kAllEdges);
            break;
        case PrimitiveMode::TriangleStrip:
            // Odd triangles swap their first two vertices to keep the winding; edge flags do not
            // apply to strips and fans.
            for (int i = 0; i + 2 < n; ++i) {
                if (i & 1) r.triangle(i + 1, i, i + 2, kAllEdges);
                else r.triangle(i, i + 1, i + 2, kAllEdges);
            }
            break;
        case PrimitiveMode::TriangleFan:
            for (int i = 0; i + 2 < n; ++i) r.triangle(0, i + 1, i + 2, kAllEdges);
            break;
        case PrimitiveMode::Quads:
            for (int i = 0; i + 3 < n; i += 4) {
                if (direct_quads) {
                    r.triangle(i, i + 1, i + 2, kEdge01 | kEdge12);
                    r.triangle(i, i + 2, i + 3, kEdge12 | kEdge20);
                } else {
                    r.triangle(i, i + 1, i + 3, kEdge01 | kEdge20);
                    r.triangle(i + 1, i + 2, i + 3, kEdge01 | kEdge12);
                }
            }
            break;
        case PrimitiveMode::QuadStrip:
            // Quad (i+2, i, i+1, i+3) keeps GL's winding with the provoking vertex i+3 last.
            for (int i = 0; i + 3 < n; i += 2) {
                if (direct_quads) {  // as llvmpipe's direct path: (i, i+1, i+3), (i, i+3, i+2)
                    r.triangle(i, i + 1, i + 3, kEdge01 | kEdge12);
                    r.triangle(i, i + 3, i + 2, kEdge12 | kEdge20);
                } else {
                    r.triangle(i + 2, i, i + 3, kEdge01 | kEdge20);
                    r.triangle(i, i + 1, i + 3, kEdge01 | kEdge12);
                }
            }
            break;
        case PrimitiveMode::Polygon:
            // Triangles (i+1, i+2, 0): vertex 0, GL's provoking vertex for polygons, comes last.
            for (int i = 0; i + 2 < n; ++i) {
                unsigned edges = kEdge01;
                if (i + 3 == n) edges |= kEdge12;
                if (i == 0) edges |= kEdge20;
                r.triangle(i + 1, i + 2, 0, edges);
            }
            break;
    }
}

}  // namespace

void assemble_and_draw(const PrimitiveState& s, PrimitiveMode mode, std::vector<PipelineVertex>& v) {
    // The one tracing branch of a batch: a traced batch runs the instantiation with the hooks.
    if (s.trace) assemble(s, mode, v, trace::TracedFragmentSink{&s.fragment, s.trace});
    else assemble(s, mode, v, FragmentSink{&s.fragment});
}

}  // namespace fixpipe
