// OSMesa entry points: contexts that render into memory the application owns.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <unordered_set>

#include "api/api_support.hpp"

using namespace fixpipe;

struct osmesa_context {
    std::unique_ptr<Context> gl;
    GLenum format = OSMESA_RGBA;
    GLenum type = GL_UNSIGNED_BYTE;
    int depth_bits = 0, stencil_bits = 0, accum_bits = 0;
};

namespace {

bool decode_format(GLenum format, ColorFormat& out) {
    switch (format) {
        case OSMESA_RGBA: out = ColorFormat::RGBA; return true;
        case OSMESA_BGRA: out = ColorFormat::BGRA; return true;
        case OSMESA_ARGB: out = ColorFormat::ARGB; return true;
        case OSMESA_RGB: out = ColorFormat::RGB; return true;
        case OSMESA_BGR: out = ColorFormat::BGR; return true;
        default: return false;  // colour index and 5-6-5 are not supported
    }
}

// The contexts created and not yet destroyed, for all threads. A handle that is not in it (already
// destroyed, or never created) is refused by every entry point that takes one, instead of being
// used after it was freed. (A new context may get a destroyed one's address; it is then that one.)
std::mutex g_live_mutex;
std::unordered_set<OSMesaContext>& live_contexts() {
    static auto* set = new std::unordered_set<OSMesaContext>;  // never destroyed: usable at exit
    return *set;
}
bool is_live(OSMesaContext c) {
    const std::lock_guard<std::mutex> lock(g_live_mutex);
    return c && live_contexts().count(c) != 0;
}

OSMesaContext create(GLenum format, int depth_bits, int stencil_bits, int accum_bits) {
    ColorFormat cf;
    if (!decode_format(format, cf) || depth_bits < 0 || stencil_bits < 0 || accum_bits < 0) return nullptr;
    auto* c = new (std::nothrow) osmesa_context;
    if (!c) return nullptr;
    c->gl.reset(new (std::nothrow) Context(cf, choose_depth_format(depth_bits, stencil_bits)));
    if (!c->gl) {
        delete c;
        return nullptr;
    }
    c->format = format;
    c->depth_bits = c->gl->framebuffer.depth.bits();
    c->stencil_bits = c->gl->framebuffer.depth.stencil_bits();
    c->accum_bits = accum_bits > 0 ? 16 : 0;
    c->gl->framebuffer.accum.present = accum_bits > 0;
    try {
        const std::lock_guard<std::mutex> lock(g_live_mutex);
        live_contexts().insert(c);
    } catch (const std::bad_alloc&) {
        delete c;
        return nullptr;
    }
    return c;
}

thread_local OSMesaContext t_current = nullptr;

}  // namespace

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext) {
    return create(format, 24, 8, 0);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                      GLint accumBits, OSMesaContext) {
    return create(format, depthBits, stencilBits, accumBits);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList, OSMesaContext) {
    GLenum format = OSMESA_RGBA;
    int depth = 24, stencil = 8, accum = 0, major = 1, minor = 0;
    bool core = false;
    for (int i = 0; attribList && attribList[i]; i += 2) {
        const int v = attribList[i + 1];
        switch (attribList[i]) {
            case OSMESA_FORMAT: format = static_cast<GLenum>(v); break;
            case OSMESA_DEPTH_BITS: depth = v; break;
            case OSMESA_STENCIL_BITS: stencil = v; break;
            case OSMESA_ACCUM_BITS: accum = v; break;
            case OSMESA_PROFILE: core = (v == OSMESA_CORE_PROFILE); if (v != OSMESA_CORE_PROFILE && v != OSMESA_COMPAT_PROFILE) return nullptr; break;
            case OSMESA_CONTEXT_MAJOR_VERSION: major = v; break;
            case OSMESA_CONTEXT_MINOR_VERSION: minor = v; break;
            default: return nullptr;  // unknown attribute, as Mesa rejects it
        }
    }
    // fixpipe is a GL 1.5 compatibility implementation: no core profile, nothing above 1.5.
    if (core || major > 1 || (major == 1 && minor > 5)) return nullptr;
    return create(format, depth, stencil, accum);
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
    {
        const std::lock_guard<std::mutex> lock(g_live_mutex);
        if (!ctx || live_contexts().erase(ctx) == 0) return;  // NULL, or destroyed already
    }
    fixpipe::api::flush_rendering(*ctx->gl);  // what is binned goes to the buffer first
    fixpipe::api::finish_trace(*ctx->gl);  // a traced context writes its trace now
    if (t_current == ctx) {
        t_current = nullptr;
        set_current_context(nullptr);
    }
    delete ctx;
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                             GLsizei height) {
    // The context that stops being current, and this one if it is bound to another buffer, draw
    // what they have binned into the buffer it was binned for.
    if (t_current) fixpipe::api::flush_rendering(*t_current->gl);
    if (!ctx && !buffer) {  // release the current context
        t_current = nullptr;
        set_current_context(nullptr);
        return GL_TRUE;
    }
    if (!ctx || !buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1 ||
        width > limits::kMaxFramebufferDim || height > limits::kMaxFramebufferDim || !is_live(ctx))
        return GL_FALSE;
    Context& gl = *ctx->gl;
    fixpipe::api::flush_rendering(gl);
    ColorBuffer& cb = gl.framebuffer.color;
    cb.pixels = static_cast<std::uint8_t*>(buffer);
    if (cb.width != width || cb.height != height || gl.framebuffer.depth.width != width ||
        gl.framebuffer.depth.height != height) {
        cb.width = width;
        cb.height = height;
        gl.framebuffer.depth.resize(width, height);
        gl.framebuffer.accum.resize(width, height);
    }
    ctx->type = type;
    if (!gl.ever_bound) {  // GL: the first binding sets viewport and scissor to the window size
        gl.viewport = {0, 0, width, height};
        gl.scissor = {0, 0, width, height};
        gl.ever_bound = true;
    }
    t_current = ctx;
    set_current_context(&gl);
    fixpipe::api::start_environment_trace(gl);  // FIXPIPE_TRACE: trace unmodified programs
    return GL_TRUE;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) { return t_current; }

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
    if (!t_current) return;
    fixpipe::api::flush_rendering(*t_current->gl);  // binned primitives use the old addressing
    ColorBuffer& cb = t_current->gl->framebuffer.color;
    switch (pname) {
        case OSMESA_ROW_LENGTH:
            if (value >= 0) cb.row_length = value;
            break;
        case OSMESA_Y_UP: cb.y_up = value != 0; break;
        default: break;
    }
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
    if (!value) return;
    const OSMesaContext c = t_current;
    const ColorBuffer* cb = c ? &c->gl->framebuffer.color : nullptr;
    switch (pname) {
        case OSMESA_WIDTH: *value = cb ? cb->width : 0; break;
        case OSMESA_HEIGHT: *value = cb ? cb->height : 0; break;
        case OSMESA_FORMAT: *value = c ? static_cast<GLint>(c->format) : 0; break;
        case OSMESA_TYPE: *value = c ? static_cast<GLint>(c->type) : 0; break;
        case OSMESA_ROW_LENGTH: *value = cb ? cb->row_length : 0; break;
        case OSMESA_Y_UP: *value = cb ? (cb->y_up ? 1 : 0) : 0; break;
        case OSMESA_MAX_WIDTH: *value = limits::kMaxFramebufferDim; break;
        case OSMESA_MAX_HEIGHT: *value = limits::kMaxFramebufferDim; break;
        default: break;
    }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* bytesPerValue,
                                                void** buffer) {
    if (!is_live(c) || c->gl->framebuffer.depth.format == DepthFormat::None || c->gl->framebuffer.depth.width == 0) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (bytesPerValue) *bytesPerValue = 0;
        if (buffer) *buffer = nullptr;
        return GL_FALSE;
    }
    fixpipe::api::flush_rendering(*c->gl);
    DepthBuffer& d = c->gl->framebuffer.depth;
    if (width) *width = d.width;
    if (height) *height = d.height;
    if (bytesPerValue) *bytesPerValue = d.bytes_per_value();
    if (buffer) *buffer = d.data();
    return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* format,
                                                void** buffer) {
    if (!is_live(c) || !c->gl->framebuffer.color.pixels) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (format) *format = 0;
        if (buffer) *buffer = nullptr;
        return GL_FALSE;
    }
    fixpipe::api::flush_rendering(*c->gl);
    const ColorBuffer& cb = c->gl->framebuffer.color;
    if (width) *width = cb.width;
    if (height) *height = cb.height;
    if (format) *format = static_cast<GLint>(c->format);
    if (buffer) *buffer = cb.pixels;
    return GL_TRUE;
}

// Every exported gl*, glu* and OSMesa* function is reachable by name: look the symbol up in the
// library that holds this function (libfixpipe.so, or the executable for static builds).
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
    if (!funcName || std::strncmp(funcName, "gl", 2) != 0) {
        if (!funcName || std::strncmp(funcName, "OSMesa", 6) != 0) return nullptr;
    }
    Dl_info info;
    void* self = nullptr;
    if (dladdr(reinterpret_cast<void*>(&OSMesaGetProcAddress), &info) && info.dli_fname)
        self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    void* sym = dlsym(self ? self : RTLD_DEFAULT, funcName);
    if (self) dlclose(self);
    return reinterpret_cast<OSMESAproc>(sym);
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean) {}  // colours are always clamped for 8-bit buffers

GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext, const char*, unsigned) {}  // no filters exist

}  // extern "C"
