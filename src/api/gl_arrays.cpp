// Vertex arrays (GL 1.5 section 2.8): array pointers, client state, glArrayElement, glDrawArrays,
// glDrawElements and friends. A drawn array element is exactly the sequence of immediate-mode
// calls the specification says it stands for (current attributes, then the vertex), so arrays
// and glBegin/glEnd share one path into the pipeline.
#include <algorithm>
#include <cstring>

#include "api/api_support.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;

namespace {

bool decode_type(GLenum type, ComponentType& out) {
    switch (type) {
        case GL_BYTE: out = ComponentType::Byte; return true;
        case GL_UNSIGNED_BYTE: out = ComponentType::UnsignedByte; return true;
        case GL_SHORT: out = ComponentType::Short; return true;
        case GL_UNSIGNED_SHORT: out = ComponentType::UnsignedShort; return true;
        case GL_INT: out = ComponentType::Int; return true;
        case GL_UNSIGNED_INT: out = ComponentType::UnsignedInt; return true;
        case GL_FLOAT: out = ComponentType::Float; return true;
        case GL_DOUBLE: out = ComponentType::Double; return true;
        default: return false;
    }
}

// Which component types each array accepts (GL 1.5 table 2.4), as a bit per ComponentType.
constexpr unsigned bit(ComponentType t) { return 1u << static_cast<unsigned>(t); }
constexpr unsigned kVertexTypes = bit(ComponentType::Short) | bit(ComponentType::Int) | bit(ComponentType::Float) | bit(ComponentType::Double);
constexpr unsigned kNormalTypes = bit(ComponentType::Byte) | kVertexTypes;
constexpr unsigned kColorTypes = 0xFFu;
constexpr unsigned kIndexTypes = bit(ComponentType::UnsignedByte) | kVertexTypes;
constexpr unsigned kFogTypes = bit(ComponentType::Float) | bit(ComponentType::Double);

void set_pointer(ArrayPointer& a, Context& ctx, GLint size, GLenum type, GLsizei stride,
                 const void* pointer, unsigned allowed_types, int min_size, int max_size) {
    ComponentType t;
    if (!decode_type(type, t) || !(allowed_types & bit(t))) return error(&ctx, GL_INVALID_ENUM);
    if (size < min_size || size > max_size || stride < 0) return error(&ctx, GL_INVALID_VALUE);
    a.size = size;
    a.type = t;
    a.type_enum = type;
    a.stride = stride;
    a.pointer = pointer;
    a.buffer = ctx.buffers.array_buffer;
}

void set(ArrayPointer& (*select)(Context&), GLint size, GLenum type, GLsizei stride, const void* pointer,
         unsigned allowed, int min_size, int max_size) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    set_pointer(select(*ctx), *ctx, size, type, stride, pointer, allowed, min_size, max_size);
}

// Address of element i of an array, resolving buffer offsets; null when out of the buffer.
const std::uint8_t* element_address(Context& ctx, const ArrayPointer& a, long long i) {
    const std::size_t offset = static_cast<std::size_t>(i) * static_cast<std::size_t>(a.effective_stride());
    if (a.buffer) {
        BufferObject* b = ctx.buffers.find(a.buffer);
        const std::size_t start = reinterpret_cast<std::uintptr_t>(a.pointer);
        const std::size_t bytes = static_cast<std::size_t>(a.size) * component_size(a.type);
        if (!b || start + offset + bytes > b->data.size()) return nullptr;
        return b->data.data() + start + offset;
    }
    if (!a.pointer) return nullptr;
    return static_cast<const std::uint8_t*>(a.pointer) + offset;
}

// One component as float: `normalized` maps integers per GL 1.5 table 2.9 (colours, normals).
float component(const std::uint8_t* p, ComponentType t, int k, bool normalized) {
    auto read = [&](auto v) { std::memcpy(&v, p + k * sizeof(v), sizeof(v)); return v; };
    switch (t) {
        case ComponentType::Byte: { const auto v = read(std::int8_t{}); return normalized ? (2.0f * v + 1.0f) * (1.0f / 255.0f) : v; }
        case ComponentType::UnsignedByte: { const auto v = read(std::uint8_t{}); return normalized ? v / 255.0f : v; }
        case ComponentType::Short: { const auto v = read(std::int16_t{}); return normalized ? (2.0f * v + 1.0f) * (1.0f / 65535.0f) : v; }
        case ComponentType::UnsignedShort: { const auto v = read(std::uint16_t{}); return normalized ? v * (1.0f / 65535.0f) : v; }
        case ComponentType::Int: { const auto v = read(std::int32_t{}); return normalized ? static_cast<float>((2.0 * v + 1.0) * (1.0 / 4294967295.0)) : static_cast<float>(v); }
        case ComponentType::UnsignedInt: { const auto v = read(std::uint32_t{}); return normalized ? static_cast<float>(v * (1.0 / 4294967295.0)) : static_cast<float>(v); }
        case ComponentType::Float: return read(float{});
        case ComponentType::Double: return static_cast<float>(read(double{}));
    }
    return 0.0f;
}

bool fetch(Context& ctx, const ArrayPointer& a, long long i, bool normalized, float out[4], const float defaults[4]) {
    const std::uint8_t* p = element_address(ctx, a, i);
    if (!p) return false;
    for (int k = 0; k < 4; ++k) out[k] = k < a.size ? component(p, a.type, k, normalized) : defaults[k];
    return true;
}

// GL 1.5 section 2.8: the commands ArrayElement(i) stands for, vertex last (`with_vertex`
// false: only the current attributes they set).
void array_element(Context& ctx, long long i, bool with_vertex = true) {
    const ClientArrays& ar = ctx.arrays;
    static constexpr float kDefault4[4] = {0, 0, 0, 1};
    static constexpr float kColorDefault[4] = {0, 0, 0, 1};
    float v[4];
    if (ar.edge_flag.enabled) {
        if (const std::uint8_t* p = element_address(ctx, ar.edge_flag, i)) glEdgeFlag(*p ? GL_TRUE : GL_FALSE);
    }
    if (ar.texcoord[0].enabled && fetch(ctx, ar.texcoord[0], i, false, v, kDefault4)) glTexCoord4fv(v);
    if (ar.normal.enabled && fetch(ctx, ar.normal, i, true, v, kDefault4)) glNormal3fv(v);
    if (ar.fog_coord.enabled && fetch(ctx, ar.fog_coord, i, false, v, kDefault4)) glFogCoordf(v[0]);
    if (ar.color.enabled && fetch(ctx, ar.color, i, true, v, kColorDefault)) glColor4fv(v);
    if (ar.secondary_color.enabled && fetch(ctx, ar.secondary_color, i, true, v, kColorDefault)) glSecondaryColor3fv(v);
    if (with_vertex && ar.vertex.enabled && fetch(ctx, ar.vertex, i, false, v, kDefault4)) glVertex4fv(v);
}

// ---- Whole-draw vertex arrays --------------------------------------------------------------
// glDrawArrays and glDrawElements go down the pipeline as whole draws: each distinct array
// element of a chunk of the draw is fetched and goes through the vertex stage once, and the
// primitives index the processed vertices, instead of one glArrayElement (and one vertex-stage
// run) per index. The vertices and the picture are exactly those of the glArrayElement sequence:
// the path is taken only where that sequence is plain (every element fetchable, no edge-flag
// array, not compiling a list, rendering, not traced); otherwise the sequence itself runs.

// Chunks of independent primitives: a multiple of 1, 2, 3 and 4 vertices. Draws of arrays in
// order are cut where immediate-mode batches are cut (the quad diagonal depends on the batch,
// rules section 2); element draws in larger chunks, within which a shared vertex is computed once.
constexpr int kArrayChunk = limits::kVertexBatchSize;
constexpr int kElementChunk = 12 * limits::kVertexBatchSize;

bool independent_primitives(PrimitiveMode m) {
    return m == PrimitiveMode::Points || m == PrimitiveMode::Lines || m == PrimitiveMode::Triangles ||
           m == PrimitiveMode::Quads;
}

bool whole_draw_possible(const Context& ctx) {
    return !ctx.lists.building && ctx.select_feedback.mode == RenderMode::Render && !ctx.trace &&
           !ctx.arrays.edge_flag.enabled;
}

// Every enabled array has elements lo and hi (and so everything between).
bool arrays_cover(Context& ctx, long long lo, long long hi) {
    const ClientArrays& ar = ctx.arrays;
    const ArrayPointer* arrays[] = {&ar.vertex, &ar.normal, &ar.color, &ar.secondary_color, &ar.fog_coord, &ar.texcoord[0]};
    for (const ArrayPointer* a : arrays)
        if (a->enabled && (!element_address(ctx, *a, lo) || !element_address(ctx, *a, hi))) return false;
    return true;
}

// The attributes current before the draw: what elements without an array of their own take.
SubmittedVertex current_vertex(const Context& ctx) {
    const CurrentAttributes& cur = ctx.current;
    SubmittedVertex v{{0, 0, 0, 1}, cur.color, cur.normal, cur.texcoord, cur.edge_flag};
    v.material = ctx.lighting.vertex_material;
    v.fog_coord = ctx.fragment_ops.current_fog_coord;
    v.secondary_color = cur.secondary_color;
    return v;
}

// Vertex i as glArrayElement(i) submits it, on top of `base` (the current attributes).
void array_vertex(Context& ctx, const SubmittedVertex& base, long long i, SubmittedVertex& v) {
    static constexpr float kDefault4[4] = {0, 0, 0, 1};
    const ClientArrays& ar = ctx.arrays;
    float f[4];
    v = base;
    if (ar.texcoord[0].enabled && fetch(ctx, ar.texcoord[0], i, false, f, kDefault4)) v.texcoord[0] = {f[0], f[1], f[2], f[3]};
    if (ar.normal.enabled && fetch(ctx, ar.normal, i, true, f, kDefault4)) v.normal = {f[0], f[1], f[2]};
    if (ar.fog_coord.enabled && fetch(ctx, ar.fog_coord, i, false, f, kDefault4)) v.fog_coord = f[0];
    if (ar.color.enabled && fetch(ctx, ar.color, i, true, f, kDefault4)) v.color = {f[0], f[1], f[2], f[3]};
    if (ar.secondary_color.enabled && fetch(ctx, ar.secondary_color, i, true, f, kDefault4))
        v.secondary_color = {f[0], f[1], f[2], 1.0f};
    if (fetch(ctx, ar.vertex, i, false, f, kDefault4)) v.position = {f[0], f[1], f[2], f[3]};
}

// Begins a whole draw as glBegin would, with the varyings the enabled arrays make per-vertex,
// and leaves the current attributes as the last element's commands leave them.
void begin_whole_draw(Context& ctx, bool indexed, long long last) {
    ctx.lighting.begin_primitive();
    ImmediateState& im = ctx.immediate;
    im.indexed = indexed;
    im.continuing = false;
    im.per_vertex_slots = (ctx.arrays.color.enabled ? 0xFu << kVaryingColor : 0u) |
                          (ctx.arrays.secondary_color.enabled ? 0xFu << kVaryingSecondary : 0u) |
                          (ctx.arrays.texcoord[0].enabled ? 0xFu << kVaryingTexcoord : 0u);
    array_element(ctx, last, false);
}

void end_whole_draw(Context& ctx) {
    ctx.immediate.per_vertex_slots = 0;
    ctx.immediate.indexed = false;
    ctx.lighting.begin_primitive();
}

bool draw_arrays_whole(Context& ctx, PrimitiveMode mode, long long first, long long count) {
    if (!whole_draw_possible(ctx) || count <= 0 || (!independent_primitives(mode) && count > kArrayChunk) ||
        first + count - 1 > 0xFFFFFFFFLL || !arrays_cover(ctx, first, first + count - 1))
        return false;
    const SubmittedVertex base = current_vertex(ctx);
    begin_whole_draw(ctx, false, first + count - 1);
    static thread_local VertexBatch vertices;
    // Whole primitives per chunk, as a full immediate-mode batch is cut (carry_over).
    const int per_primitive = mode == PrimitiveMode::Triangles ? 3 : mode == PrimitiveMode::Quads ? 4 : mode == PrimitiveMode::Lines ? 2 : 1;
    const long long chunk = kArrayChunk - kArrayChunk % per_primitive;
    for (long long start = first; start < first + count; start += chunk) {
        const long long n = std::min<long long>(chunk, first + count - start);
        vertices.resize(static_cast<std::size_t>(n));
        for (long long k = 0; k < n; ++k) array_vertex(ctx, base, start + k, vertices[static_cast<std::size_t>(k)]);
        fixpipe::api::draw_vertex_arrays(ctx, mode, vertices, nullptr, 0);
    }
    end_whole_draw(ctx);
    return true;
}

}  // namespace

namespace {


bool decode_mode(GLenum mode) { return mode <= GL_POLYGON; }

// Index i of an index array of the given type.
bool read_index(Context& ctx, GLenum type, const void* indices, long long i, long long& out) {
    const std::uint8_t* base = static_cast<const std::uint8_t*>(indices);
    const int size = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
    if (ctx.buffers.element_array_buffer) {
        BufferObject* b = ctx.buffers.find(ctx.buffers.element_array_buffer);
        const std::size_t off = reinterpret_cast<std::uintptr_t>(indices) + static_cast<std::size_t>(i) * size;
        if (!b || off + size > b->data.size()) return false;
        base = b->data.data() + off;
    } else {
        if (!base) return false;
        base += static_cast<std::size_t>(i) * size;
    }
    if (size == 1) out = *base;
    else if (size == 2) { std::uint16_t v; std::memcpy(&v, base, 2); out = v; }
    else { std::uint32_t v; std::memcpy(&v, base, 4); out = v; }
    return true;
}

// glDrawElements as a whole draw: false when the glArrayElement sequence must run instead.
bool draw_elements_whole(Context& ctx, PrimitiveMode mode, GLsizei count, GLenum type, const void* indices) {
    if (!whole_draw_possible(ctx) || count <= 0) return false;
    static thread_local std::vector<std::uint32_t> index, local;
    index.resize(static_cast<std::size_t>(count));
    long long lo = 0xFFFFFFFFLL, hi = 0;
    for (GLsizei k = 0; k < count; ++k) {
        long long i;
        if (!read_index(ctx, type, indices, k, i)) return false;  // the sequence stops there
        index[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(i);
        lo = std::min(lo, i);
        hi = std::max(hi, i);
    }
    if (!arrays_cover(ctx, lo, hi)) return false;
    const SubmittedVertex base = current_vertex(ctx);
    begin_whole_draw(ctx, true, index.back());
    // Each chunk's distinct elements once, through a table from element to its vertex (open
    // addressing, sized to twice the chunk).
    static thread_local VertexBatch vertices;
    static thread_local std::vector<std::uint32_t> slot_element, slot_vertex;
    const int chunk = independent_primitives(mode) ? kElementChunk : count;
    std::size_t table = 64;
    while (table < 2 * static_cast<std::size_t>(std::min(chunk, count))) table *= 2;
    for (int start = 0; start < count; start += chunk) {
        const int n = std::min(chunk, count - start);
        slot_element.assign(table, 0);
        slot_vertex.assign(table, 0xFFFFFFFFu);
        vertices.clear();
        local.resize(static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k) {
            const std::uint32_t e = index[static_cast<std::size_t>(start + k)];
            std::size_t h = (e * 2654435761u) & (table - 1);
            while (slot_vertex[h] != 0xFFFFFFFFu && slot_element[h] != e) h = (h + 1) & (table - 1);
            if (slot_vertex[h] == 0xFFFFFFFFu) {
                slot_element[h] = e;
                slot_vertex[h] = static_cast<std::uint32_t>(vertices.size());
                vertices.emplace_back();
                array_vertex(ctx, base, e, vertices.back());
            }
            local[static_cast<std::size_t>(k)] = slot_vertex[h];
        }
        fixpipe::api::draw_vertex_arrays(ctx, mode, vertices, local.data(), n);
    }
    end_whole_draw(ctx);
    return true;
}

void draw_elements(Context& ctx, GLenum mode, GLsizei count, GLenum type, const void* indices) {
    if (!ctx.arrays.vertex.enabled) return;  // nothing to draw without positions
    if (draw_elements_whole(ctx, static_cast<PrimitiveMode>(mode), count, type, indices)) return;
    glBegin(mode);
    ctx.immediate.indexed = true;
    for (GLsizei k = 0; k < count; ++k) {
        long long index;
        if (!read_index(ctx, type, indices, k, index)) break;
        ctx.immediate.next_element = static_cast<std::uint32_t>(index);  // for the vertex stage's reuse
        array_element(ctx, index);
    }
    glEnd();
}

bool valid_draw(Context* ctx, GLenum mode, GLsizei count) {
    // Compiled into a GL_COMPILE list, a bad mode or count is raised when the list executes.
    if (!decode_mode(mode)) { fixpipe::api::compiled_error(ctx, GL_INVALID_ENUM); return false; }
    if (count < 0) { fixpipe::api::compiled_error(ctx, GL_INVALID_VALUE); return false; }
    for (const auto& [name, buffer] : ctx->buffers.objects)
        if (buffer->mapped && (name == ctx->buffers.element_array_buffer || name == ctx->arrays.vertex.buffer)) {
            error(ctx, GL_INVALID_OPERATION);  // GL 1.5 section 2.9.3: no drawing from a mapped buffer
            return false;
        }
    return true;
}

bool valid_index_type(Context* ctx, GLenum type) {
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
        fixpipe::api::compiled_error(ctx, GL_INVALID_ENUM);
        return false;
    }
    return true;
}

ArrayPointer* client_array(Context& ctx, GLenum array) {
    ClientArrays& a = ctx.arrays;
    switch (array) {
        case GL_VERTEX_ARRAY: return &a.vertex;
        case GL_NORMAL_ARRAY: return &a.normal;
        case GL_COLOR_ARRAY: return &a.color;
        case GL_SECONDARY_COLOR_ARRAY: return &a.secondary_color;
        case GL_INDEX_ARRAY: return &a.index;
        case GL_FOG_COORD_ARRAY: return &a.fog_coord;
        case GL_EDGE_FLAG_ARRAY: return &a.edge_flag;
        case GL_TEXTURE_COORD_ARRAY: return &a.texcoord[ctx.texture.client_active];
        default: return nullptr;
    }
}

void set_client_state(GLenum array, bool enabled) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    ArrayPointer* a = client_array(*ctx, array);
    if (!a) return error(ctx, GL_INVALID_ENUM);
    a->enabled = enabled;
}

}  // namespace

namespace fixpipe::api {
// For glIsEnabled and glGet (gl_get.cpp): the client array an enum names, or null.
const ArrayPointer* find_client_array(Context& ctx, GLenum array) { return client_array(ctx, array); }
}  // namespace fixpipe::api

extern "C" {

GLAPI void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    set([](Context& c) -> ArrayPointer& { return c.arrays.vertex; }, size, type, stride, ptr, kVertexTypes, 2, 4);
}
GLAPI void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
    set([](Context& c) -> ArrayPointer& { return c.arrays.normal; }, 3, type, stride, ptr, kNormalTypes, 3, 3);
}
GLAPI void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    set([](Context& c) -> ArrayPointer& { return c.arrays.color; }, size, type, stride, ptr, kColorTypes, 3, 4);
}
GLAPI void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    set([](Context& c) -> ArrayPointer& { return c.arrays.secondary_color; }, size, type, stride, ptr, kColorTypes, 3, 3);
}
GLAPI void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
    set([](Context& c) -> ArrayPointer& { return c.arrays.index; }, 1, type, stride, ptr, kIndexTypes, 1, 1);
}
GLAPI void GLAPIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
    set([](Context& c) -> ArrayPointer& { return c.arrays.fog_coord; }, 1, type, stride, ptr, kFogTypes, 1, 1);
}
GLAPI void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    set([](Context& c) -> ArrayPointer& { return c.arrays.texcoord[c.texture.client_active]; }, size, type,
        stride, ptr, kVertexTypes, 1, 4);
}
GLAPI void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (stride < 0) return error(ctx, GL_INVALID_VALUE);
    ArrayPointer& a = ctx->arrays.edge_flag;
    a.stride = stride;
    a.pointer = ptr;
    a.buffer = ctx->buffers.array_buffer;
}

GLAPI void GLAPIENTRY glEnableClientState(GLenum array) { set_client_state(array, true); }
GLAPI void GLAPIENTRY glDisableClientState(GLenum array) { set_client_state(array, false); }

GLAPI void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    ClientArrays& a = ctx->arrays;
    const ArrayPointer* p = nullptr;
    switch (pname) {
        case GL_VERTEX_ARRAY_POINTER: p = &a.vertex; break;
        case GL_NORMAL_ARRAY_POINTER: p = &a.normal; break;
        case GL_COLOR_ARRAY_POINTER: p = &a.color; break;
        case GL_SECONDARY_COLOR_ARRAY_POINTER: p = &a.secondary_color; break;
        case GL_INDEX_ARRAY_POINTER: p = &a.index; break;
        case GL_FOG_COORD_ARRAY_POINTER: p = &a.fog_coord; break;
        case GL_EDGE_FLAG_ARRAY_POINTER: p = &a.edge_flag; break;
        case GL_TEXTURE_COORD_ARRAY_POINTER: p = &a.texcoord[ctx->texture.client_active]; break;
        default: return error(ctx, GL_INVALID_ENUM);
    }
    if (params) *params = const_cast<GLvoid*>(p->pointer);
}

GLAPI void GLAPIENTRY glArrayElement(GLint i) {
    Context* ctx = context();
    if (!ctx || i < 0) return;
    array_element(*ctx, i);
}

GLAPI void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
    Context* ctx = context_outside_begin_end();
    if (!ctx || !valid_draw(ctx, mode, count)) return;
    // A negative first is no error in GL 1.5 (nor in Mesa); its negative elements are skipped, as
    // glArrayElement skips a negative index.
    if (!ctx->arrays.vertex.enabled) return;
    const long long begin = first < 0 ? 0 : first, end = static_cast<long long>(first) + count;
    if (draw_arrays_whole(*ctx, static_cast<PrimitiveMode>(mode), begin, end - begin)) return;
    glBegin(mode);
    for (long long i = first < 0 ? 0 : first; i < static_cast<long long>(first) + count; ++i) array_element(*ctx, i);
    glEnd();
}

GLAPI void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
    Context* ctx = context_outside_begin_end();
    if (!ctx || !valid_draw(ctx, mode, count) || !valid_index_type(ctx, type)) return;
    draw_elements(*ctx, mode, count, type, indices);
}

GLAPI void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                          const GLvoid* indices) {
    Context* ctx = context_outside_begin_end();
    if (!ctx || !valid_draw(ctx, mode, count) || !valid_index_type(ctx, type)) return;
    if (end < start) return fixpipe::api::compiled_error(ctx, GL_INVALID_VALUE);
    draw_elements(*ctx, mode, count, type, indices);
}

GLAPI void GLAPIENTRY glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (primcount < 0) return fixpipe::api::compiled_error(ctx, GL_INVALID_VALUE);
    for (GLsizei p = 0; p < primcount; ++p) glDrawArrays(mode, first[p], count[p]);
}

GLAPI void GLAPIENTRY glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const GLvoid* const* indices,
                                          GLsizei primcount) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (primcount < 0) return fixpipe::api::compiled_error(ctx, GL_INVALID_VALUE);
    for (GLsizei p = 0; p < primcount; ++p) glDrawElements(mode, count[p], type, indices[p]);
}

// GL 1.5 table 2.5: the 14 interleaved formats.
GLAPI void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (stride < 0) return error(ctx, GL_INVALID_VALUE);
    struct Layout { bool et, ec, en; int st, sc, sv; GLenum tc; int pc, pn, pv, s; };
    const int f = static_cast<int>(sizeof(GLfloat)), c4ub = 4 * static_cast<int>(sizeof(GLubyte));
    Layout L{};
    switch (format) {
        case GL_V2F: L = {false, false, false, 0, 0, 2, 0, 0, 0, 0, 2 * f}; break;
        case GL_V3F: L = {false, false, false, 0, 0, 3, 0, 0, 0, 0, 3 * f}; break;
        case GL_C4UB_V2F: L = {false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, c4ub, c4ub + 2 * f}; break;
        case GL_C4UB_V3F: L = {false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, c4ub, c4ub + 3 * f}; break;
        case GL_C3F_V3F: L = {false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 3 * f, 6 * f}; break;
        case GL_N3F_V3F: L = {false, false, true, 0, 0, 3, 0, 0, 0, 3 * f, 6 * f}; break;
        case GL_C4F_N3F_V3F: L = {false, true, true, 0, 4, 3, GL_FLOAT, 0, 4 * f, 7 * f, 10 * f}; break;
        case GL_T2F_V3F: L = {true, false, false, 2, 0, 3, 0, 0, 0, 2 * f, 5 * f}; break;
        case GL_T4F_V4F: L = {true, false, false, 4, 0, 4, 0, 0, 0, 4 * f, 8 * f}; break;
        case GL_T2F_C4UB_V3F: L = {true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 2 * f, 0, c4ub + 2 * f, c4ub + 5 * f}; break;
        case GL_T2F_C3F_V3F: L = {true, true, false, 2, 3, 3, GL_FLOAT, 2 * f, 0, 5 * f, 8 * f}; break;
        case GL_T2F_N3F_V3F: L = {true, false, true, 2, 0, 3, 0, 0, 2 * f, 5 * f, 8 * f}; break;
        case GL_T2F_C4F_N3F_V3F: L = {true, true, true, 2, 4, 3, GL_FLOAT, 2 * f, 6 * f, 9 * f, 12 * f}; break;
        case GL_T4F_C4F_N3F_V4F: L = {true, true, true, 4, 4, 4, GL_FLOAT, 4 * f, 8 * f, 11 * f, 15 * f}; break;
        default: return error(ctx, GL_INVALID_ENUM);
    }
    const GLsizei s = stride ? stride : L.s;
    const auto* base = static_cast<const std::uint8_t*>(pointer);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glDisableClientState(GL_INDEX_ARRAY);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    if (L.et) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(L.st, GL_FLOAT, s, base);
    } else {
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    if (L.ec) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(L.sc, L.tc, s, base + L.pc);
    } else {
        glDisableClientState(GL_COLOR_ARRAY);
    }
    if (L.en) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, s, base + L.pn);
    } else {
        glDisableClientState(GL_NORMAL_ARRAY);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(L.sv, GL_FLOAT, s, base + L.pv);
}

}  // extern "C"
