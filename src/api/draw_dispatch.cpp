// From recorded GL state to the typed per-batch state of the pipeline stages, then the stages:
// vertex -> primitive assembly, clipping, culling -> rasterization -> fragments.
#include <algorithm>
#include <cmath>

#include "api/api_support.hpp"
#include "primitive/assembly.hpp"
#include "api/fragment_dispatch.hpp"
#include "api/gl_texture.hpp"
#include "raster/scene.hpp"
#include "raster/thread_pool.hpp"
#include "trace/trace_recorder.hpp"
#include "vertex/transform.hpp"

namespace fixpipe::api {

namespace {

raster::CullMode cull_mode(const RasterState& r) {
    if (!r.cull_enabled) return raster::CullMode::None;
    switch (r.cull_face) {
        case FaceSet::Front: return raster::CullMode::Front;
        case FaceSet::Back: return raster::CullMode::Back;
        case FaceSet::FrontAndBack: return raster::CullMode::FrontAndBack;
    }
    return raster::CullMode::None;
}

PrimitiveState primitive_state(Context& ctx) {
    PrimitiveState s;
    const int fb_w = ctx.framebuffer.width(), fb_h = ctx.framebuffer.height();
    s.viewport = ViewportTransform::make(ctx.viewport.x, ctx.viewport.y, ctx.viewport.width, ctx.viewport.height, fb_h,
                                         ctx.depth.range_near, ctx.depth.range_far);
    // Pixels may land anywhere in the framebuffer (no viewport scissor), limited by the scissor box
    // given in GL window coordinates (y up) and converted to top-down rows.
    raster::PixelRect r{0, 0, fb_w, fb_h};
    if (ctx.scissor_enabled) {
        const ScissorBox& b = ctx.scissor;
        r.x0 = std::max(r.x0, b.x);
        r.x1 = std::min<long long>(r.x1, static_cast<long long>(b.x) + b.width);
        r.y0 = std::max<long long>(r.y0, static_cast<long long>(fb_h) - (static_cast<long long>(b.y) + b.height));
        r.y1 = std::min<long long>(r.y1, static_cast<long long>(fb_h) - b.y);
    }
    s.clip_rect = r;
    s.varyings.add(kVaryingColor, 4);
    // Lighting: two-sided colours, and the secondary colour for separate specular (added to the
    // primary colour after texturing, the colour sum of section 3.9).
    if (ctx.lighting_enabled) {
        s.two_sided = ctx.lighting.two_side;
        if (ctx.lighting.separate_specular) {
            s.varyings.add(kVaryingSecondary, 4);
            s.fragment.color_sum = true;
        }
    } else if (ctx.color_sum_enabled) {  // GL_COLOR_SUM: the current/array secondary colour
        s.varyings.add(kVaryingSecondary, 4);
        s.fragment.color_sum = true;
    }
    s.flat_shading = ctx.raster.shade_model == ShadeModel::Flat;
    s.front_face_ccw = ctx.raster.front_face_ccw;
    s.cull = cull_mode(ctx.raster);
    s.front_mode = ctx.raster.polygon_mode_front;
    s.back_mode = ctx.raster.polygon_mode_back;
    // Clamped to the implementation's range; a NaN size or width (glPointSize/glLineWidth keep it)
    // draws as 1, as on Mesa.
    s.point_size = std::isnan(ctx.raster.point_size) ? 1.0f : std::clamp(ctx.raster.point_size, 1.0f, limits::kMaxPointSize);
    s.line_width = std::isnan(ctx.raster.line_width) ? 1.0f : std::clamp(ctx.raster.line_width, 1.0f, limits::kMaxLineWidth);

    FragmentState& f = s.fragment;
    f.color = ctx.framebuffer.color.pixels ? &ctx.framebuffer.color : nullptr;
    f.depth = &ctx.framebuffer.depth;
    f.depth_test = ctx.depth.test_enabled && ctx.framebuffer.depth.format != DepthFormat::None;
    f.depth_func = ctx.depth.func;
    f.depth_write = ctx.depth.write_mask;
    f.color_mask = ctx.color.write_mask;
    make_fragment_config(ctx, f.ops);    // issue 6: alpha, stencil, fog, blend, logic op
    make_primitive_ops(ctx, s.frag_ops);  // issue 6: polygon offset, user clip planes, stipple
    add_fragment_varyings(ctx, s.varyings);
    // Texturing (api/gl_texture.cpp): the coordinates of the units with a complete texture, and
    // their samplers and environments.
    add_texture_varyings(ctx, s.varyings);
    f.texture = prepare_texture_stage(ctx);
    return s;
}

// Varying slots that hold the same value at every vertex of the batch because their attribute was
// never given inside glBegin/glEnd and no per-vertex computation changes it: unlit colours,
// texture coordinates without texgen. Mesa treats such attributes as constants, which come out
// exactly instead of through the perspective interpolation.
std::uint32_t constant_slots(const Context& ctx) {
    const std::uint32_t per_vertex = ctx.immediate.per_vertex_slots;
    std::uint32_t c = 0;
    if (!ctx.lighting_enabled) c |= 0xFFu << kVaryingColor;  // primary and secondary colour
    for (int u = 0; u < limits::kTextureUnits; ++u) {
        const auto& gen = ctx.texture.unit[u].gen;
        if (!gen[0].enabled && !gen[1].enabled && !gen[2].enabled && !gen[3].enabled)
            c |= 0xFu << (kVaryingTexcoord + 4 * u);
    }
    return c & ~per_vertex;
}

// How many vertices of an unfinished primitive must start the next batch when a full batch is
// flushed in the middle of glBegin/glEnd, and which ones.
void carry_over(PrimitiveMode mode, VertexBatch& batch, VertexBatch& next, std::size_t& flush_count) {
    const std::size_t n = batch.size();
    flush_count = n;
    next.clear();
    switch (mode) {
        case PrimitiveMode::Points: break;
        case PrimitiveMode::Lines: flush_count = n - n % 2; break;
        case PrimitiveMode::Triangles: flush_count = n - n % 3; break;
        case PrimitiveMode::Quads: flush_count = n - n % 4; break;
        case PrimitiveMode::LineStrip:
        case PrimitiveMode::LineLoop:
            next.push_back(batch[n - 1]);
            break;
        case PrimitiveMode::TriangleStrip:
        case PrimitiveMode::QuadStrip:
            // Keep an even number of vertices flushed so strip parity (winding) is unchanged.
            if (n % 2) { flush_count = n - 1; next.push_back(batch[n - 3]); next.push_back(batch[n - 2]); next.push_back(batch[n - 1]); }
            else { next.push_back(batch[n - 2]); next.push_back(batch[n - 1]); }
            return;
        case PrimitiveMode::TriangleFan:
        case PrimitiveMode::Polygon:
            next.push_back(batch[0]);
            next.push_back(batch[n - 1]);
            break;
    }
    for (std::size_t i = flush_count; i < n; ++i) next.push_back(batch[i]);
}

// The vertex stage's per-batch state: matrices, lighting (decoded once into `lighting`), texture
// coordinate generation and the fog-coordinate source.
VertexStageState vertex_stage_state(Context& ctx, LightingSetup& lighting) {
    VertexStageState vs;
    vs.modelview = ctx.modelview.top();
    vs.modelview_projection = multiply(ctx.projection.top(), ctx.modelview.top());
    vs.fog_from_coordinate = ctx.fragment_ops.fog.source == FogSource::FogCoordinate;
    if (ctx.lighting_enabled) {
        prepare_lighting(ctx.lighting, ctx.modelview.top(), ctx.normalize, ctx.rescale_normal, ctx.color_material_enabled,
                         lighting);
        vs.lighting = &lighting;
    }
    vs.texcoords = prepare_texcoords(ctx);  // texgen and texture matrices of the textured units
    return vs;
}

// The vertex stage of a batch. glDrawElements repeats vertices (a grid's vertex is in six
// triangles): a vertex whose element and every input equal an earlier one's in the batch is
// copied from it instead of computed again, which gives the same vertex. Large batches run in
// chunks on the worker threads; each vertex depends only on itself.
void run_vertex_stage_for_batch(const VertexStageState& vs, const VertexBatch& batch, std::vector<PipelineVertex>& out) {
    const std::size_t n = batch.size();
    out.resize(n);
    static thread_local std::vector<std::uint32_t> work, alias, table;
    work.clear();
    alias.assign(n, 0);
    bool reused = false;
    if (n >= 64 && batch[0].element != SubmittedVertex::kNoElement) {
        std::size_t size = 64;
        while (size < 2 * n) size *= 2;
        table.assign(size, SubmittedVertex::kNoElement);  // open addressing: element -> position
        for (std::size_t k = 0; k < n; ++k) {
            alias[k] = static_cast<std::uint32_t>(k);
            const std::uint32_t e = batch[k].element;
            if (e != SubmittedVertex::kNoElement) {
                std::size_t h = (e * 2654435761u) & (size - 1);
                while (table[h] != SubmittedVertex::kNoElement && batch[table[h]].element != e) h = (h + 1) & (size - 1);
                if (table[h] == SubmittedVertex::kNoElement) {
                    table[h] = static_cast<std::uint32_t>(k);
                } else if (batch[table[h]] == batch[k]) {
                    alias[k] = table[h];
                    reused = true;
                    continue;
                }
            }
            work.push_back(static_cast<std::uint32_t>(k));
        }
    } else {
        for (std::size_t k = 0; k < n; ++k) {
            alias[k] = static_cast<std::uint32_t>(k);
            work.push_back(static_cast<std::uint32_t>(k));
        }
    }
    static constexpr std::size_t kVertexChunk = 512;
    // (A lambda does not capture a thread_local: on a worker, `work` or `out` would name the
    // worker's own vector. Pass pointers.)
    PipelineVertex* const dst = out.data();
    const std::uint32_t* const list = work.data();
    const std::size_t count = work.size();
    if (count >= 2 * kVertexChunk && raster::rasterizer_threads() > 1) {
        const int chunks = static_cast<int>((count + kVertexChunk - 1) / kVertexChunk);
        raster::parallel_for(chunks, [&vs, &batch, dst, list, count](int c) {
            const std::size_t begin = static_cast<std::size_t>(c) * kVertexChunk;
            run_vertex_stage_list(vs, batch, dst, list + begin, std::min(count - begin, kVertexChunk));
        });
    } else {
        run_vertex_stage_list(vs, batch, dst, list, count);
    }
    if (reused)
        for (std::size_t k = 0; k < n; ++k)
            if (alias[k] != k) out[k] = out[alias[k]];
}

raster::SceneQueue& scenes_of(Context& ctx) {
    if (!ctx.scenes) ctx.scenes = std::make_shared<raster::SceneQueue>();
    return *ctx.scenes;
}

void run_pipeline(Context& ctx, PrimitiveMode mode, const VertexBatch& batch, const std::uint32_t* elements = nullptr,
                  int element_count = 0) {
    if (batch.empty() || ctx.framebuffer.width() == 0) return;
    static thread_local LightingSetup lighting;
    raster::SceneQueue& scenes = scenes_of(ctx);
    raster::Scene& scene = scenes.binning(ctx.framebuffer.width(), ctx.framebuffer.height());
    // The processed vertices stay in the scene for as long as binned triangles point into them.
    std::vector<PipelineVertex> processed = scene.take_vertex_array();
    const VertexStageState vs = vertex_stage_state(ctx, lighting);
    run_vertex_stage_for_batch(vs, batch, processed);
    PrimitiveState ps = primitive_state(ctx);
    ps.indexed = ctx.immediate.indexed;
    ps.constant_slots = constant_slots(ctx);
    ps.elements = elements;
    ps.element_count = element_count;
    if (ctx.select_feedback.mode != RenderMode::Render) {
        ctx.select_feedback.framebuffer_height = ctx.framebuffer.height();
        ps.select_feedback = &ctx.select_feedback;
    }
    // Tracing (src/trace): decided here, once per batch. A traced batch is drawn at once, on the
    // pixels of everything drawn before it.
    trace::TraceRecorder* recorder = ctx.trace && ctx.trace->active() && !ps.select_feedback ? ctx.trace.get() : nullptr;
    if (recorder) {
        scenes.finish();
        recorder->begin_batch(ctx.framebuffer, batch, processed, vs, ps.viewport, mode, ctx.immediate.continuing, ctx.immediate.indexed);
        ps.trace = recorder;
        ps.framebuffer = &ctx.framebuffer;
    } else if (!ps.select_feedback) {
        ps.scene = &scene;
    }
    assemble_and_draw(ps, mode, processed);
    if (recorder) recorder->end_batch(ctx.framebuffer);
    if (ps.scene) {
        scene.keep_vertex_array(std::move(processed));
        if (scene.full()) scenes.submit();
    } else {
        scene.keep_spare(std::move(processed));
    }
}

}  // namespace

// Issue 6, pixel rectangles (api/gl_pixels.cpp): the per-batch state a draw would use, and one
// vertex through the vertex stage as run_pipeline sets it up (glRasterPos).
PrimitiveState pixel_primitive_state(Context& ctx) { return primitive_state(ctx); }

PipelineVertex raster_pos_vertex(Context& ctx, const SubmittedVertex& sv) {
    LightingSetup lighting;
    std::vector<PipelineVertex> out;
    run_vertex_stage(vertex_stage_state(ctx, lighting), VertexBatch{sv}, out);
    return out[0];
}

void draw_vertex_arrays(Context& ctx, PrimitiveMode mode, const VertexBatch& vertices, const std::uint32_t* elements,
                        int count) {
    run_pipeline(ctx, mode, vertices, elements, count);
}

void defer_clear(Context& ctx, const raster::SceneClear& clear) {
    raster::SceneQueue& scenes = scenes_of(ctx);
    raster::Scene& scene = scenes.binning(ctx.framebuffer.width(), ctx.framebuffer.height());
    scene.clear(clear);
    if (scene.full()) scenes.submit();
}

void flush_rendering(Context& ctx) {
    if (ctx.scenes) ctx.scenes->finish();
}

void flush_immediate(Context& ctx, bool final_flush) {
    ImmediateState& im = ctx.immediate;
    if (final_flush) {
        PrimitiveMode mode = im.mode;
        if (im.loop_continued && mode == PrimitiveMode::LineLoop) {
            // The loop was split across batches: finish it as a strip back to its first vertex.
            im.batch.push_back(im.loop_first);
            mode = PrimitiveMode::LineStrip;
        }
        run_pipeline(ctx, mode, im.batch);
        im.batch.clear();
        im.loop_continued = false;
        im.continuing = false;
        return;
    }
    // The carried vertices go back into the same vector afterwards, which keeps its capacity: a
    // fresh vector per flush cost an allocation and its page faults for every 4096 vertices.
    static thread_local VertexBatch next;
    std::size_t flush_count = 0;
    carry_over(im.mode, im.batch, next, flush_count);
    if (im.mode == PrimitiveMode::LineLoop && !im.loop_continued) {
        im.loop_first = im.batch[0];
        im.loop_continued = true;
    }
    im.batch.resize(flush_count);
    run_pipeline(ctx, im.mode == PrimitiveMode::LineLoop ? PrimitiveMode::LineStrip : im.mode, im.batch);
    im.continuing = true;  // the next batch belongs to the same draw
    im.batch.assign(next.begin(), next.end());
}

}  // namespace fixpipe::api
