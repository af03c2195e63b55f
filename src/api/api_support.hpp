// Helpers shared by the GL entry points: find the current context, reject calls that are not
// allowed between glBegin and glEnd, record errors. With no current context every entry point is
// a no-op (and a query returns zero).
#pragma once

#include <GL/gl.h>

#include <limits>

#include "raster/scene.hpp"
#include "state/context.hpp"

namespace fixpipe::api {

// The current context, or null. Entry points return immediately on null.
inline Context* context() { return current_context(); }

// The current context if the call is legal outside glBegin/glEnd; otherwise records
// GL_INVALID_OPERATION and returns null.
inline Context* context_outside_begin_end() {
    Context* ctx = current_context();
    if (ctx && ctx->immediate.inside_begin_end) {
        ctx->record_error(GL_INVALID_OPERATION);
        return nullptr;
    }
    return ctx;
}

inline void error(Context* ctx, GLenum e) { ctx->record_error(e); }

// A floating-point GL argument as an integer (an enum, level, shift, list name): truncated towards
// zero, NaN gives 0 and values beyond T's range saturate; a plain cast is undefined behaviour there
// (found by the gl_stream fuzzer, docs/robustness.md).
template <typename T>
inline T saturating_cast(double v) {
    if (!(v == v)) return 0;
    if (v <= static_cast<double>(std::numeric_limits<T>::min())) return std::numeric_limits<T>::min();
    if (v >= static_cast<double>(std::numeric_limits<T>::max())) return std::numeric_limits<T>::max();
    return static_cast<T>(v);
}

// Display-list compilation (GL 1.5 section 5.4), placed first in every command that lists compile:
// while glNewList is open, the call is recorded with its arguments (copied now: pass copies of
// any arrays the arguments point to); in GL_COMPILE mode the command then returns without
// executing. Commands replayed by glCallList are not recorded again.
#define FIXPIPE_COMPILE_INTO_LIST(...)                                                                      \
    do {                                                                                                    \
        ::fixpipe::Context* list_ctx_ = ::fixpipe::current_context();                                       \
        if (list_ctx_ && list_ctx_->lists.building && list_ctx_->lists.replay_depth == 0) {                  \
            list_ctx_->lists.building->commands.emplace_back([=] { __VA_ARGS__; });                         \
            if (!list_ctx_->lists.execute) return;                                                          \
        }                                                                                                   \
    } while (0)

// An error found by a command that validates before FIXPIPE_COMPILE_INTO_LIST. A compiled command
// reports its errors when the list executes, as if it were issued then (GL 1.5 section 5.4), so
// under GL_COMPILE the error is recorded into the list and raised by glCallList; with no list open,
// under GL_COMPILE_AND_EXECUTE and during replay it is raised now (as Mesa does).
inline void compiled_error(Context* ctx, GLenum e) {
    if (ctx->lists.building && ctx->lists.replay_depth == 0 && !ctx->lists.execute) {
        ctx->lists.building->commands.emplace_back([e] {
            if (Context* c = current_context()) c->record_error(e);
        });
        return;
    }
    ctx->record_error(e);
}

// For a compiled command that runs other GL commands when it executes (glEvalMesh, ...): while it
// executes under GL_COMPILE_AND_EXECUTE, those inner commands must not be recorded a second time.
struct ListRecordingPause {
    Context* ctx;
    ListRecordingPause() : ctx(current_context()) { if (ctx) ++ctx->lists.replay_depth; }
    ~ListRecordingPause() { if (ctx) --ctx->lists.replay_depth; }
    ListRecordingPause(const ListRecordingPause&) = delete;
    ListRecordingPause& operator=(const ListRecordingPause&) = delete;
};

// Send the vertices collected by immediate mode down the pipeline (api/draw_dispatch.cpp).
void flush_immediate(Context& ctx, bool final_flush);
// Draws everything the context's deferred frame holds (raster/scene.hpp). Called before anything
// reads or writes the framebuffer outside the draw path, before texture images change, and where
// GL makes the pixels observable (glFinish, glFlush, OSMesa buffer access).
void flush_rendering(Context& ctx);
// glClear into the deferred frame: drawn per tile, in order with the primitives.
void defer_clear(Context& ctx, const raster::SceneClear& clear);
// glDrawArrays / glDrawElements over whole arrays (api/gl_arrays.cpp): `vertices` are the draw's
// distinct array elements, each through the vertex stage once; `elements` index them in draw
// order (null: `vertices` in order).
void draw_vertex_arrays(Context& ctx, PrimitiveMode mode, const VertexBatch& vertices, const std::uint32_t* elements,
                        int count);

// The tracer (api/gl_trace.cpp): start the FIXPIPE_TRACE trace of a context being made current,
// write and drop a context's trace, and tell it of framebuffer writes outside the fragment
// pipeline (glClear, glDrawPixels, ...). All are no-ops for untraced contexts.
void start_environment_trace(Context& ctx);
void finish_trace(Context& ctx);
void note_framebuffer_write(Context& ctx, const char* what);

}  // namespace fixpipe::api
