// fixpipe's pipeline tracer from C++ (docs/tracing.md): a thin layer over the extension entry
// points of <fixpipe/trace.h> (extension string GL_FIXPIPE_trace), looked up through
// OSMesaGetProcAddress, so that a program built against Mesa compiles, runs, and is told that
// tracing is not available. Create a Session while the context to trace is current.
//
//   fixpipe::trace::Options o;
//   o.out = "trace.html";
//   o.pixels = {{320, 240}};
//   fixpipe::trace::Session t(o);     // starts tracing the current context
//   ... draw ...
//   if (!t.finish()) std::cerr << t.message() << "\n";   // writes trace.html
#pragma once

#include <GL/osmesa.h>

#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "fixpipe/trace.h"

namespace fixpipe::trace {

struct Options {
    std::string out;                        // FILE.json, FILE.html or FILE.txt
    std::vector<std::array<int, 2>> pixels; // GL window coordinates, origin bottom-left
    long long first_draw = 0, last_draw = -1;  // draws to record (-1: to the end)
    long long limit = 0;                    // cap on recorded primitives / history entries (0: default)
    long long step = -1;                    // draw only the first `step` primitives (-1: all)
    long long step_fragments = -1;          // only the first `step_fragments` fragments (-1: all)

    // The FIXPIPE_TRACE form of these options.
    std::string spec() const {
        std::string s = "out=" + out;
        for (const auto& p : pixels) s += ";pixel=" + std::to_string(p[0]) + "," + std::to_string(p[1]);
        if (first_draw != 0 || last_draw >= 0)
            s += ";draws=" + std::to_string(first_draw) + "-" + (last_draw >= 0 ? std::to_string(last_draw) : "");
        if (limit > 0) s += ";limit=" + std::to_string(limit);
        if (step >= 0) s += ";step=" + std::to_string(step);
        if (step_fragments >= 0) s += ";step_fragments=" + std::to_string(step_fragments);
        return s;
    }
};

class Session {
public:
    explicit Session(const Options& options) : Session(options.spec()) {}
    explicit Session(const std::string& spec) {
        // Mesa hands out a dispatch entry for any gl* name, so ask for the extension, as GL programs do.
        const GLubyte* ext = glGetString(GL_EXTENSIONS);
        if (!ext || !std::strstr(reinterpret_cast<const char*>(ext), "GL_FIXPIPE_trace")) {
            message_ = ext ? "tracing needs fixpipe (this GL has no GL_FIXPIPE_trace extension)" : "no current GL context";
            return;
        }
        begin_ = reinterpret_cast<PFNGLTRACEBEGINFIXPIPEPROC>(OSMesaGetProcAddress("glTraceBeginFIXPIPE"));
        end_ = reinterpret_cast<PFNGLTRACEENDFIXPIPEPROC>(OSMesaGetProcAddress("glTraceEndFIXPIPE"));
        msg_ = reinterpret_cast<PFNGLTRACEMESSAGEFIXPIPEPROC>(OSMesaGetProcAddress("glTraceMessageFIXPIPE"));
        if (!begin_ || !end_ || !msg_) {
            message_ = "tracing needs fixpipe (this GL has no glTraceBeginFIXPIPE)";
            return;
        }
        active_ = begin_(spec.c_str()) == GL_TRUE;
        if (!active_) message_ = msg_();
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;
    ~Session() { finish(); }

    bool active() const { return active_; }
    // Stops tracing and writes the file; true when it was written.
    bool finish() {
        if (!active_) return false;
        active_ = false;
        if (end_() == GL_TRUE) return true;
        message_ = msg_();
        return false;
    }
    const std::string& message() const { return message_; }

private:
    PFNGLTRACEBEGINFIXPIPEPROC begin_ = nullptr;
    PFNGLTRACEENDFIXPIPEPROC end_ = nullptr;
    PFNGLTRACEMESSAGEFIXPIPEPROC msg_ = nullptr;
    bool active_ = false;
    std::string message_;
};

}  // namespace fixpipe::trace
