// What to trace, from the FIXPIPE_TRACE syntax (docs/tracing.md):
//   out=FILE[.json|.html|.txt];pixel=X,Y;pixel=X,Y;draws=A-B;limit=N;step=K;step_fragments=K
// Pixels are GL window coordinates (origin bottom-left). Parsing is separate from recording so
// that the tools, the extension entry point and the environment share one grammar.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace fixpipe::trace {

enum class OutputFormat { Json, Html, Text };

struct TracedPixel {
    int x = 0, y = 0;
};

struct TraceConfig {
    std::string out;  // the output file; its extension chooses the format
    OutputFormat format = OutputFormat::Json;
    std::vector<TracedPixel> pixels;
    long long first_draw = 0, last_draw = std::numeric_limits<long long>::max();  // draws=A-B, inclusive
    long long limit = 1000;         // primitives recorded, and fragments recorded per pixel
    long long step = -1;            // step=K: draw only the first K primitives (-1: all)
    long long step_fragments = -1;  // step_fragments=K: only the first K fragments reach the tests
};

// Parses `spec`; on error returns false and says what is wrong in `error`. A spec without "out="
// is an error unless it asks for step mode only (nothing is then written); a bare file name (no
// '=') is accepted as out=FILE.
bool parse_trace_config(const std::string& spec, TraceConfig& out, std::string& error);

}  // namespace fixpipe::trace
