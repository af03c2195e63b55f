// Selection and feedback (GL 1.5 sections 5.2 and 5.3): in these render modes the primitives that
// survive clipping and culling are reported instead of rasterized.
#pragma once

#include <GL/gl.h>

#include <cstdint>

#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

enum class RenderMode : std::uint8_t { Render, Select, Feedback };
enum class FeedbackType : std::uint8_t { Xy, Xyz, XyzColor, XyzColorTexture, XyzwColorTexture };

// Per-context record of the selection hit in progress and the feedback buffer being filled.
struct SelectFeedbackState {
    RenderMode mode = RenderMode::Render;
    // Selection.
    GLuint* select_buffer = nullptr;
    GLsizei select_size = 0;
    GLsizei select_count = 0;  // words written
    GLint hits = 0;
    bool select_overflow = false;
    bool hit = false;
    float hit_min_z = 1.0f, hit_max_z = 0.0f;
    GLuint name_stack[64];
    int name_depth = 0;
    // Feedback.
    GLfloat* feedback_buffer = nullptr;
    GLsizei feedback_size = 0;
    GLsizei feedback_count = 0;
    bool feedback_overflow = false;
    FeedbackType feedback_type = FeedbackType::Xy;  // GL_2D initially (GL 1.5 table 6.31)
    int framebuffer_height = 0;  // feedback reports GL window coordinates (y up)

    // A primitive (after clipping and culling) reached the rasterizer.
    void select_hit(float z) {
        hit = true;
        if (z < hit_min_z) hit_min_z = z;
        if (z > hit_max_z) hit_max_z = z;
    }
    void write_select(GLuint v) {
        if (select_count < select_size) select_buffer[select_count] = v;
        else select_overflow = true;
        ++select_count;
    }
    // Window z as a hit-record word: z * (2^32 - 1) in float, as Mesa computes it (the float
    // constant is 2^32; z = 1 wraps to 0 exactly as Mesa's conversion does on x86-64).
    static GLuint depth_word(float z) {
        const float scaled = 4294967295.0f * z;
        return static_cast<GLuint>(static_cast<std::int64_t>(scaled) & 0xFFFFFFFF);
    }
    // Emit the pending hit record (GL 1.5 section 5.2): name count, min z, max z, names.
    void flush_hit() {
        if (!hit) return;
        write_select(static_cast<GLuint>(name_depth));
        write_select(depth_word(hit_min_z));
        write_select(depth_word(hit_max_z));
        for (int i = 0; i < name_depth; ++i) write_select(name_stack[i]);
        ++hits;
        hit = false;
        hit_min_z = 1.0f;
        hit_max_z = 0.0f;
    }

    void write_feedback(GLfloat v) {
        if (feedback_count < feedback_size) feedback_buffer[feedback_count] = v;
        else feedback_overflow = true;
        ++feedback_count;
    }
    void feedback_vertex(const PipelineVertex& v) {
        write_feedback(v.window[0]);
        write_feedback(static_cast<GLfloat>(framebuffer_height) - v.window[1]);
        if (feedback_type == FeedbackType::Xy) return;
        write_feedback(v.window[2]);
        if (feedback_type == FeedbackType::XyzwColorTexture) write_feedback(v.clip[3]);
        if (feedback_type == FeedbackType::Xyz) return;
        for (int c = 0; c < 4; ++c) write_feedback(v.varying[kVaryingColor + c]);
        if (feedback_type == FeedbackType::XyzColor) return;
        // Texture coordinates of unit 0, divided by q as the spec's feedback does not: reported as is.
        for (int c = 0; c < 4; ++c) write_feedback(v.varying[kVaryingTexcoord + c]);
    }

    // What the rasterizer would have drawn.
    void point(const PipelineVertex& v) {
        if (mode == RenderMode::Select) return select_hit(v.window[2]);
        write_feedback(static_cast<GLfloat>(GL_POINT_TOKEN));
        feedback_vertex(v);
    }
    void line(const PipelineVertex& a, const PipelineVertex& b, bool reset) {
        if (mode == RenderMode::Select) {
            select_hit(a.window[2]);
            return select_hit(b.window[2]);
        }
        write_feedback(static_cast<GLfloat>(reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
        feedback_vertex(a);
        feedback_vertex(b);
    }
    void triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c) {
        if (mode == RenderMode::Select) {
            select_hit(a.window[2]);
            select_hit(b.window[2]);
            return select_hit(c.window[2]);
        }
        write_feedback(static_cast<GLfloat>(GL_POLYGON_TOKEN));
        write_feedback(3.0f);
        feedback_vertex(a);
        feedback_vertex(b);
        feedback_vertex(c);
    }
};

}  // namespace fixpipe
