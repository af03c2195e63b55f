// Render modes (GL 1.5 sections 5.2-5.3): glRenderMode, selection (name stack and hit records) and
// feedback. The pipeline reports primitives to Context::select_feedback while not in GL_RENDER.
#include "api/api_support.hpp"

using namespace fixpipe;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;

extern "C" {

GLAPI GLint GLAPIENTRY glRenderMode(GLenum mode) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return 0;
    SelectFeedbackState& s = ctx->select_feedback;
    RenderMode next;
    switch (mode) {
        case GL_RENDER: next = RenderMode::Render; break;
        case GL_SELECT: next = RenderMode::Select; break;
        case GL_FEEDBACK: next = RenderMode::Feedback; break;
        default: error(ctx, GL_INVALID_ENUM); return 0;
    }
    if (next == RenderMode::Select && !s.select_buffer) { error(ctx, GL_INVALID_OPERATION); return 0; }
    if (next == RenderMode::Feedback && !s.feedback_buffer) { error(ctx, GL_INVALID_OPERATION); return 0; }
    // Leaving a mode returns its count (-1 on overflow) and resets it.
    GLint result = 0;
    if (s.mode == RenderMode::Select) {
        s.flush_hit();
        result = s.select_overflow ? -1 : s.hits;
    } else if (s.mode == RenderMode::Feedback) {
        result = s.feedback_overflow ? -1 : s.feedback_count;
    }
    s.select_count = 0;
    s.hits = 0;
    s.select_overflow = false;
    s.hit = false;
    s.hit_min_z = 1.0f;
    s.hit_max_z = 0.0f;
    s.feedback_count = 0;
    s.feedback_overflow = false;
    if (next == RenderMode::Select) s.name_depth = 0;
    s.mode = next;
    return result;
}

GLAPI void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (size < 0) return error(ctx, GL_INVALID_VALUE);
    if (ctx->select_feedback.mode == RenderMode::Select) return error(ctx, GL_INVALID_OPERATION);
    ctx->select_feedback.select_buffer = buffer;
    ctx->select_feedback.select_size = buffer ? size : 0;
}

GLAPI void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    FeedbackType t;
    switch (type) {
        case GL_2D: t = FeedbackType::Xy; break;
        case GL_3D: t = FeedbackType::Xyz; break;
        case GL_3D_COLOR: t = FeedbackType::XyzColor; break;
        case GL_3D_COLOR_TEXTURE: t = FeedbackType::XyzColorTexture; break;
        case GL_4D_COLOR_TEXTURE: t = FeedbackType::XyzwColorTexture; break;
        default: return error(ctx, GL_INVALID_ENUM);
    }
    if (size < 0) return error(ctx, GL_INVALID_VALUE);
    if (ctx->select_feedback.mode == RenderMode::Feedback) return error(ctx, GL_INVALID_OPERATION);
    ctx->select_feedback.feedback_buffer = buffer;
    ctx->select_feedback.feedback_size = buffer ? size : 0;
    ctx->select_feedback.feedback_type = t;
}

GLAPI void GLAPIENTRY glPassThrough(GLfloat token) {
    FIXPIPE_COMPILE_INTO_LIST(glPassThrough(token));
    Context* ctx = context_outside_begin_end();
    if (!ctx || ctx->select_feedback.mode != RenderMode::Feedback) return;
    ctx->select_feedback.write_feedback(static_cast<GLfloat>(GL_PASS_THROUGH_TOKEN));
    ctx->select_feedback.write_feedback(token);
}

// The name stack: effective only in GL_SELECT; each change first writes the pending hit record.
GLAPI void GLAPIENTRY glInitNames(void) {
    FIXPIPE_COMPILE_INTO_LIST(glInitNames());
    Context* ctx = context_outside_begin_end();
    if (!ctx || ctx->select_feedback.mode != RenderMode::Select) return;
    ctx->select_feedback.flush_hit();
    ctx->select_feedback.name_depth = 0;
}

GLAPI void GLAPIENTRY glLoadName(GLuint name) {
    FIXPIPE_COMPILE_INTO_LIST(glLoadName(name));
    Context* ctx = context_outside_begin_end();
    if (!ctx || ctx->select_feedback.mode != RenderMode::Select) return;
    SelectFeedbackState& s = ctx->select_feedback;
    if (s.name_depth == 0) return error(ctx, GL_INVALID_OPERATION);
    s.flush_hit();
    s.name_stack[s.name_depth - 1] = name;
}

GLAPI void GLAPIENTRY glPushName(GLuint name) {
    FIXPIPE_COMPILE_INTO_LIST(glPushName(name));
    Context* ctx = context_outside_begin_end();
    if (!ctx || ctx->select_feedback.mode != RenderMode::Select) return;
    SelectFeedbackState& s = ctx->select_feedback;
    s.flush_hit();
    if (s.name_depth >= limits::kMaxNameStackDepth) return error(ctx, GL_STACK_OVERFLOW);
    s.name_stack[s.name_depth++] = name;
}

GLAPI void GLAPIENTRY glPopName(void) {
    FIXPIPE_COMPILE_INTO_LIST(glPopName());
    Context* ctx = context_outside_begin_end();
    if (!ctx || ctx->select_feedback.mode != RenderMode::Select) return;
    SelectFeedbackState& s = ctx->select_feedback;
    s.flush_hit();
    if (s.name_depth == 0) return error(ctx, GL_STACK_UNDERFLOW);
    --s.name_depth;
}

}  // extern "C"
