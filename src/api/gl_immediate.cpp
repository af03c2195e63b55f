// Immediate mode (GL 1.5 section 2.6-2.7): glBegin/glEnd and the current vertex attributes.
// glVertex appends the vertex with the current attributes to the context's batch; a full batch or
// glEnd sends it down the pipeline.
#include <cstdint>

#include "api/api_support.hpp"
#include "vertex/pipeline_vertex.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;

namespace fixpipe::api {
void track_color_material(Context& ctx);  // gl_lighting.cpp: GL_COLOR_MATERIAL follows the current colour
}

namespace {

// Integer colour and normal components to float, GL 1.5 table 2.9 (signed types map 2c+1).
float to_float(GLfloat v) { return v; }
float to_float(GLdouble v) { return static_cast<float>(v); }
float to_float(GLubyte v) { return static_cast<float>(v) / 255.0f; }
float to_float(GLbyte v) { return (2.0f * v + 1.0f) * (1.0f / 255.0f); }
float to_float(GLushort v) { return static_cast<float>(v) * (1.0f / 65535.0f); }
float to_float(GLshort v) { return (2.0f * v + 1.0f) * (1.0f / 65535.0f); }
float to_float(GLuint v) { return static_cast<float>(v * (1.0 / 4294967295.0)); }
float to_float(GLint v) { return static_cast<float>((2.0 * v + 1.0) * (1.0 / 4294967295.0)); }

// Positions and texture coordinates convert integers by value.
template <class T>
float value(T v) { return static_cast<float>(v); }

void emit_vertex(float x, float y, float z, float w) {
    FIXPIPE_COMPILE_INTO_LIST(emit_vertex(x, y, z, w));
    Context* ctx = context();
    if (!ctx) return;
    ImmediateState& im = ctx->immediate;
    // Outside glBegin/glEnd a glVertex has no effect (GL 1.5 section 2.6.3 leaves it undefined).
    if (!im.inside_begin_end) return;
    const CurrentAttributes& cur = ctx->current;
    SubmittedVertex& v = im.batch.emplace_back();
    v.position = {x, y, z, w};
    v.color = cur.color;
    v.normal = cur.normal;
    v.texcoord = cur.texcoord;
    v.edge_flag = cur.edge_flag;
    v.material = ctx->lighting.vertex_material;  // per-vertex material (gl_lighting.cpp)
    v.fog_coord = ctx->fragment_ops.current_fog_coord;
    v.secondary_color = cur.secondary_color;
    v.element = im.next_element;
    im.next_element = SubmittedVertex::kNoElement;
    if (im.batch.size() >= static_cast<std::size_t>(limits::kVertexBatchSize)) fixpipe::api::flush_immediate(*ctx, false);
}

void set_color(float r, float g, float b, float a) {
    FIXPIPE_COMPILE_INTO_LIST(set_color(r, g, b, a));
    if (Context* ctx = context()) {
        ctx->current.color = {r, g, b, a};
        if (ctx->immediate.inside_begin_end) ctx->immediate.per_vertex_slots |= 0xFu << kVaryingColor;
        if (ctx->color_material_enabled) fixpipe::api::track_color_material(*ctx);  // gl_lighting.cpp
    }
}

void set_normal(float x, float y, float z) {
    FIXPIPE_COMPILE_INTO_LIST(set_normal(x, y, z));
    if (Context* ctx = context()) ctx->current.normal = {x, y, z};
}

void set_texcoord(float s, float t, float r, float q) {
    FIXPIPE_COMPILE_INTO_LIST(set_texcoord(s, t, r, q));
    if (Context* ctx = context()) {
        ctx->current.texcoord[0] = {s, t, r, q};
        if (ctx->immediate.inside_begin_end) ctx->immediate.per_vertex_slots |= 0xFu << kVaryingTexcoord;
    }
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glBegin(GLenum mode) {
    FIXPIPE_COMPILE_INTO_LIST(glBegin(mode));
    Context* ctx = context();
    if (!ctx) return;
    if (ctx->immediate.inside_begin_end) return error(ctx, GL_INVALID_OPERATION);
    if (mode > GL_POLYGON) return error(ctx, GL_INVALID_ENUM);
    ctx->immediate.inside_begin_end = true;
    ctx->immediate.mode = static_cast<PrimitiveMode>(mode);
    ctx->immediate.batch.clear();
    ctx->immediate.loop_continued = false;
    ctx->immediate.indexed = false;
    ctx->immediate.per_vertex_slots = 0;
    ctx->lighting.begin_primitive();  // no per-vertex materials yet (gl_lighting.cpp)
}

GLAPI void GLAPIENTRY glEnd(void) {
    FIXPIPE_COMPILE_INTO_LIST(glEnd());
    Context* ctx = context();
    if (!ctx) return;
    if (!ctx->immediate.inside_begin_end) return error(ctx, GL_INVALID_OPERATION);
    fixpipe::api::flush_immediate(*ctx, true);
    ctx->immediate.inside_begin_end = false;
    ctx->lighting.begin_primitive();  // per-vertex materials end with the primitive (gl_lighting.cpp)
}

GLAPI void GLAPIENTRY glEdgeFlag(GLboolean flag) {
    FIXPIPE_COMPILE_INTO_LIST(glEdgeFlag(flag));
    if (Context* ctx = context()) ctx->current.edge_flag = flag != GL_FALSE;
}
GLAPI void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) { if (flag) glEdgeFlag(*flag); }

// glVertex{2,3,4}{s,i,f,d}[v]
#define FIXPIPE_VERTEX(suffix, T)                                                                            \
    GLAPI void GLAPIENTRY glVertex2##suffix(T x, T y) { emit_vertex(value(x), value(y), 0.0f, 1.0f); }       \
    GLAPI void GLAPIENTRY glVertex3##suffix(T x, T y, T z) { emit_vertex(value(x), value(y), value(z), 1.0f); } \
    GLAPI void GLAPIENTRY glVertex4##suffix(T x, T y, T z, T w) {                                            \
        emit_vertex(value(x), value(y), value(z), value(w));                                                 \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glVertex2##suffix##v(const T* v) { if (v) glVertex2##suffix(v[0], v[1]); }          \
    GLAPI void GLAPIENTRY glVertex3##suffix##v(const T* v) { if (v) glVertex3##suffix(v[0], v[1], v[2]); }    \
    GLAPI void GLAPIENTRY glVertex4##suffix##v(const T* v) { if (v) glVertex4##suffix(v[0], v[1], v[2], v[3]); }
FIXPIPE_VERTEX(s, GLshort)
FIXPIPE_VERTEX(i, GLint)
FIXPIPE_VERTEX(f, GLfloat)
FIXPIPE_VERTEX(d, GLdouble)
#undef FIXPIPE_VERTEX

// glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]
#define FIXPIPE_COLOR(suffix, T)                                                                             \
    GLAPI void GLAPIENTRY glColor3##suffix(T r, T g, T b) { set_color(to_float(r), to_float(g), to_float(b), 1.0f); } \
    GLAPI void GLAPIENTRY glColor4##suffix(T r, T g, T b, T a) {                                             \
        set_color(to_float(r), to_float(g), to_float(b), to_float(a));                                       \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glColor3##suffix##v(const T* v) { if (v) glColor3##suffix(v[0], v[1], v[2]); }      \
    GLAPI void GLAPIENTRY glColor4##suffix##v(const T* v) { if (v) glColor4##suffix(v[0], v[1], v[2], v[3]); }
FIXPIPE_COLOR(b, GLbyte)
FIXPIPE_COLOR(s, GLshort)
FIXPIPE_COLOR(i, GLint)
FIXPIPE_COLOR(f, GLfloat)
FIXPIPE_COLOR(d, GLdouble)
FIXPIPE_COLOR(ub, GLubyte)
FIXPIPE_COLOR(us, GLushort)
FIXPIPE_COLOR(ui, GLuint)
#undef FIXPIPE_COLOR

// glNormal3{b,s,i,f,d}[v]
#define FIXPIPE_NORMAL(suffix, T)                                                                            \
    GLAPI void GLAPIENTRY glNormal3##suffix(T x, T y, T z) { set_normal(to_float(x), to_float(y), to_float(z)); } \
    GLAPI void GLAPIENTRY glNormal3##suffix##v(const T* v) { if (v) glNormal3##suffix(v[0], v[1], v[2]); }
FIXPIPE_NORMAL(b, GLbyte)
FIXPIPE_NORMAL(s, GLshort)
FIXPIPE_NORMAL(i, GLint)
FIXPIPE_NORMAL(f, GLfloat)
FIXPIPE_NORMAL(d, GLdouble)
#undef FIXPIPE_NORMAL

// glTexCoord{1,2,3,4}{s,i,f,d}[v]: unit 0's current texture coordinates.
#define FIXPIPE_TEXCOORD(suffix, T)                                                                          \
    GLAPI void GLAPIENTRY glTexCoord1##suffix(T s) { set_texcoord(value(s), 0.0f, 0.0f, 1.0f); }              \
    GLAPI void GLAPIENTRY glTexCoord2##suffix(T s, T t) { set_texcoord(value(s), value(t), 0.0f, 1.0f); }     \
    GLAPI void GLAPIENTRY glTexCoord3##suffix(T s, T t, T r) { set_texcoord(value(s), value(t), value(r), 1.0f); } \
    GLAPI void GLAPIENTRY glTexCoord4##suffix(T s, T t, T r, T q) {                                          \
        set_texcoord(value(s), value(t), value(r), value(q));                                                \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glTexCoord1##suffix##v(const T* v) { if (v) glTexCoord1##suffix(v[0]); }            \
    GLAPI void GLAPIENTRY glTexCoord2##suffix##v(const T* v) { if (v) glTexCoord2##suffix(v[0], v[1]); }      \
    GLAPI void GLAPIENTRY glTexCoord3##suffix##v(const T* v) { if (v) glTexCoord3##suffix(v[0], v[1], v[2]); } \
    GLAPI void GLAPIENTRY glTexCoord4##suffix##v(const T* v) { if (v) glTexCoord4##suffix(v[0], v[1], v[2], v[3]); }
FIXPIPE_TEXCOORD(s, GLshort)
FIXPIPE_TEXCOORD(i, GLint)
FIXPIPE_TEXCOORD(f, GLfloat)
FIXPIPE_TEXCOORD(d, GLdouble)
#undef FIXPIPE_TEXCOORD

// glMultiTexCoord{1,2,3,4}{s,i,f,d}[v] (and the ARB names): unit `target`'s current coordinates;
// an enum that names no unit is GL_INVALID_ENUM.
static void set_multi_texcoord(GLenum target, float s, float t, float r, float q) {
    FIXPIPE_COMPILE_INTO_LIST(set_multi_texcoord(target, s, t, r, q));
    Context* ctx = context();
    if (!ctx) return;
    if (target < GL_TEXTURE0 || target >= GL_TEXTURE0 + static_cast<GLenum>(limits::kTextureUnits))
        return error(ctx, GL_INVALID_ENUM);
    ctx->current.texcoord[target - GL_TEXTURE0] = {s, t, r, q};
    if (ctx->immediate.inside_begin_end)
        ctx->immediate.per_vertex_slots |= 0xFu << (kVaryingTexcoord + 4 * static_cast<int>(target - GL_TEXTURE0));
}
#define FIXPIPE_MULTITEXCOORD(suffix, T, ARB)                                                                 \
    GLAPI void GLAPIENTRY glMultiTexCoord1##suffix##ARB(GLenum u, T s) { set_multi_texcoord(u, value(s), 0.0f, 0.0f, 1.0f); } \
    GLAPI void GLAPIENTRY glMultiTexCoord2##suffix##ARB(GLenum u, T s, T t) {                                \
        set_multi_texcoord(u, value(s), value(t), 0.0f, 1.0f);                                               \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glMultiTexCoord3##suffix##ARB(GLenum u, T s, T t, T r) {                           \
        set_multi_texcoord(u, value(s), value(t), value(r), 1.0f);                                           \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glMultiTexCoord4##suffix##ARB(GLenum u, T s, T t, T r, T q) {                      \
        set_multi_texcoord(u, value(s), value(t), value(r), value(q));                                       \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glMultiTexCoord1##suffix##v##ARB(GLenum u, const T* v) { if (v) set_multi_texcoord(u, value(v[0]), 0.0f, 0.0f, 1.0f); } \
    GLAPI void GLAPIENTRY glMultiTexCoord2##suffix##v##ARB(GLenum u, const T* v) {                          \
        if (v) set_multi_texcoord(u, value(v[0]), value(v[1]), 0.0f, 1.0f);                                  \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glMultiTexCoord3##suffix##v##ARB(GLenum u, const T* v) {                          \
        if (v) set_multi_texcoord(u, value(v[0]), value(v[1]), value(v[2]), 1.0f);                           \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glMultiTexCoord4##suffix##v##ARB(GLenum u, const T* v) {                          \
        if (v) set_multi_texcoord(u, value(v[0]), value(v[1]), value(v[2]), value(v[3]));                    \
    }
FIXPIPE_MULTITEXCOORD(s, GLshort, )
FIXPIPE_MULTITEXCOORD(i, GLint, )
FIXPIPE_MULTITEXCOORD(f, GLfloat, )
FIXPIPE_MULTITEXCOORD(d, GLdouble, )
FIXPIPE_MULTITEXCOORD(s, GLshort, ARB)
FIXPIPE_MULTITEXCOORD(i, GLint, ARB)
FIXPIPE_MULTITEXCOORD(f, GLfloat, ARB)
FIXPIPE_MULTITEXCOORD(d, GLdouble, ARB)
#undef FIXPIPE_MULTITEXCOORD

// glRect{s,i,f,d}[v]: GL 1.5 section 2.10, a polygon with the current attributes.
#define FIXPIPE_RECT(suffix, T)                                                                              \
    GLAPI void GLAPIENTRY glRect##suffix(T x1, T y1, T x2, T y2) {                                           \
        Context* ctx = context();                                                                            \
        if (!ctx) return;                                                                                    \
        if (ctx->immediate.inside_begin_end) return error(ctx, GL_INVALID_OPERATION);                        \
        glBegin(GL_POLYGON);                                                                                 \
        emit_vertex(value(x1), value(y1), 0.0f, 1.0f);                                                       \
        emit_vertex(value(x2), value(y1), 0.0f, 1.0f);                                                       \
        emit_vertex(value(x2), value(y2), 0.0f, 1.0f);                                                       \
        emit_vertex(value(x1), value(y2), 0.0f, 1.0f);                                                       \
        glEnd();                                                                                             \
    }                                                                                                        \
    GLAPI void GLAPIENTRY glRect##suffix##v(const T* v1, const T* v2) {                                      \
        if (v1 && v2) glRect##suffix(v1[0], v1[1], v2[0], v2[1]);                                            \
    }
FIXPIPE_RECT(s, GLshort)
FIXPIPE_RECT(i, GLint)
FIXPIPE_RECT(f, GLfloat)
FIXPIPE_RECT(d, GLdouble)
#undef FIXPIPE_RECT

// glSecondaryColor3{b,s,i,f,d,ub,us,ui}[v] (GL 1.4): the current secondary colour, added to the
// primary colour by the colour sum when GL_COLOR_SUM is on and lighting is off.
static void set_secondary(float r, float g, float b) {
    FIXPIPE_COMPILE_INTO_LIST(set_secondary(r, g, b));
    if (Context* ctx = context()) {
        ctx->current.secondary_color = {r, g, b, 1.0f};
        if (ctx->immediate.inside_begin_end) ctx->immediate.per_vertex_slots |= 0xFu << kVaryingSecondary;
    }
}
#define FIXPIPE_SECONDARY(suffix, T)                                                                          \
    GLAPI void GLAPIENTRY glSecondaryColor3##suffix(T r, T g, T b) { set_secondary(to_float(r), to_float(g), to_float(b)); } \
    GLAPI void GLAPIENTRY glSecondaryColor3##suffix##v(const T* v) { if (v) glSecondaryColor3##suffix(v[0], v[1], v[2]); }
FIXPIPE_SECONDARY(b, GLbyte)
FIXPIPE_SECONDARY(s, GLshort)
FIXPIPE_SECONDARY(i, GLint)
FIXPIPE_SECONDARY(f, GLfloat)
FIXPIPE_SECONDARY(d, GLdouble)
FIXPIPE_SECONDARY(ub, GLubyte)
FIXPIPE_SECONDARY(us, GLushort)
FIXPIPE_SECONDARY(ui, GLuint)
#undef FIXPIPE_SECONDARY

}  // extern "C"
