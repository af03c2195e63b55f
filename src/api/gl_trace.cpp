// The tracer's front end (docs/tracing.md): the extension entry points of <fixpipe/trace.h>, the
// FIXPIPE_TRACE environment variable for unmodified programs, and writing traces when a context
// is destroyed or the process exits.
#include <fixpipe/trace.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include "api/api_support.hpp"
#include "trace/trace_recorder.hpp"

namespace fixpipe::api {

namespace {

thread_local std::string t_message;

// Every started trace, so that those of contexts never destroyed are written at exit.
struct TraceRegistry {
    std::mutex mutex;
    std::vector<std::weak_ptr<trace::TraceRecorder>> traces;
    int env_contexts = 0;  // contexts the environment variable has traced so far
    bool atexit_installed = false;
};
TraceRegistry& registry() {
    static TraceRegistry* r = new TraceRegistry;  // never destroyed: used from the atexit handler
    return *r;
}

void report(const trace::TraceRecorder& r, bool ok, const std::string& error) {
    if (!ok) std::fprintf(stderr, "fixpipe: trace: %s\n", error.c_str());
    else if (std::getenv("FIXPIPE_TRACE")) std::fprintf(stderr, "fixpipe: trace written to %s\n", r.config().out.c_str());
}

void write_all_at_exit() {
    std::vector<std::shared_ptr<trace::TraceRecorder>> live;
    {
        std::lock_guard<std::mutex> lock(registry().mutex);
        for (auto& w : registry().traces)
            if (auto p = w.lock()) live.push_back(p);
    }
    for (auto& r : live) {
        if (r->written()) continue;
        std::string error;
        const bool ok = r->write(nullptr, error);  // the colour buffer may be gone: use the snapshots
        report(*r, ok, error);
    }
}

void start(Context& ctx, const trace::TraceConfig& cfg) {
    flush_rendering(ctx);  // the recording starts on the pixels of everything drawn before
    ctx.trace = std::make_shared<trace::TraceRecorder>(cfg);
    std::lock_guard<std::mutex> lock(registry().mutex);
    registry().traces.push_back(ctx.trace);
    if (!registry().atexit_installed) {
        registry().atexit_installed = true;
        std::atexit(write_all_at_exit);
    }
}

// "t.html" -> "t.ctx2.html" for the second context a FIXPIPE_TRACE run traces.
std::string numbered(const std::string& out, int n) {
    if (n <= 1) return out;
    const std::size_t dot = out.rfind('.');
    const std::string suffix = ".ctx" + std::to_string(n);
    return dot == std::string::npos ? out + suffix : out.substr(0, dot) + suffix + out.substr(dot);
}

}  // namespace

void start_environment_trace(Context& ctx) {
    if (ctx.trace) return;
    const char* spec = std::getenv("FIXPIPE_TRACE");
    if (!spec || !*spec) return;
    trace::TraceConfig cfg;
    std::string error;
    if (!trace::parse_trace_config(spec, cfg, error)) {
        static std::once_flag once;
        std::call_once(once, [&] { std::fprintf(stderr, "fixpipe: FIXPIPE_TRACE: %s; not tracing\n", error.c_str()); });
        return;
    }
    int n;
    {
        std::lock_guard<std::mutex> lock(registry().mutex);
        n = ++registry().env_contexts;
    }
    cfg.out = numbered(cfg.out, n);
    start(ctx, cfg);
}

void finish_trace(Context& ctx) {
    if (!ctx.trace) return;
    if (!ctx.trace->written()) {
        std::string error;
        const bool ok = ctx.trace->write(nullptr, error);
        report(*ctx.trace, ok, error);
    }
    ctx.trace.reset();
}

void note_framebuffer_write(Context& ctx, const char* what) {
    if (ctx.trace && ctx.trace->active()) ctx.trace->framebuffer_changed(ctx.framebuffer, what);
}

}  // namespace fixpipe::api

using namespace fixpipe;

extern "C" {

GLAPI GLboolean GLAPIENTRY glTraceBeginFIXPIPE(const char* spec) {
    api::t_message.clear();
    Context* ctx = api::context();
    if (!ctx) {
        api::t_message = "no current context";
        return GL_FALSE;
    }
    if (ctx->immediate.inside_begin_end || (ctx->trace && ctx->trace->active())) {
        api::t_message = ctx->immediate.inside_begin_end ? "called between glBegin and glEnd" : "already tracing";
        api::error(ctx, GL_INVALID_OPERATION);
        return GL_FALSE;
    }
    trace::TraceConfig cfg;
    if (!spec || !trace::parse_trace_config(spec, cfg, api::t_message)) {
        if (!spec) api::t_message = "spec is NULL";
        api::error(ctx, GL_INVALID_VALUE);
        return GL_FALSE;
    }
    api::start(*ctx, cfg);
    return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY glTraceEndFIXPIPE(void) {
    api::t_message.clear();
    Context* ctx = api::context();
    if (!ctx || !ctx->trace || !ctx->trace->active()) {
        api::t_message = ctx ? "not tracing" : "no current context";
        return GL_FALSE;
    }
    std::string error;
    api::flush_rendering(*ctx);
    const bool ok = ctx->trace->write(&ctx->framebuffer, error);  // the buffer is bound: read it
    ctx->trace.reset();
    if (!ok) api::t_message = error;
    return ok ? GL_TRUE : GL_FALSE;
}

GLAPI const char* GLAPIENTRY glTraceMessageFIXPIPE(void) { return api::t_message.c_str(); }

}  // extern "C"
