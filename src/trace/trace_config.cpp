#include "trace/trace_config.hpp"

#include <charconv>

namespace fixpipe::trace {

namespace {

bool parse_int(const std::string& s, long long& v) {
    const char* end = s.data() + s.size();
    auto [p, ec] = std::from_chars(s.data(), end, v);
    return ec == std::errc() && p == end && !s.empty();
}

bool ends_with(const std::string& s, const char* suffix) {
    const std::string t(suffix);
    return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

}  // namespace

bool parse_trace_config(const std::string& spec, TraceConfig& cfg, std::string& error) {
    cfg = TraceConfig{};
    if (spec.find('=') == std::string::npos) {
        cfg.out = spec;
    } else {
        std::size_t pos = 0;
        while (pos <= spec.size()) {
            std::size_t semi = spec.find(';', pos);
            if (semi == std::string::npos) semi = spec.size();
            const std::string item = spec.substr(pos, semi - pos);
            pos = semi + 1;
            if (item.empty()) continue;
            const std::size_t eq = item.find('=');
            if (eq == std::string::npos) {
                error = "expected key=value, got '" + item + "'";
                return false;
            }
            const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
            long long a = 0, b = 0;
            if (key == "out") {
                cfg.out = value;
            } else if (key == "pixel") {
                const std::size_t comma = value.find(',');
                if (comma == std::string::npos || !parse_int(value.substr(0, comma), a) ||
                    !parse_int(value.substr(comma + 1), b) || a < 0 || b < 0 || a > 1 << 20 || b > 1 << 20) {
                    error = "pixel=X,Y expects two non-negative integers, got '" + value + "'";
                    return false;
                }
                cfg.pixels.push_back({static_cast<int>(a), static_cast<int>(b)});
            } else if (key == "draws") {
                const std::size_t dash = value.find('-');
                const bool ok = dash == std::string::npos
                                    ? parse_int(value, a) && (b = a, true)
                                    : parse_int(value.substr(0, dash), a) &&
                                          (dash + 1 == value.size() ? (b = std::numeric_limits<long long>::max(), true)
                                                                    : parse_int(value.substr(dash + 1), b));
                if (!ok || a < 0 || b < a) {
                    error = "draws=A-B expects draw numbers 0 <= A <= B (or A, or A-), got '" + value + "'";
                    return false;
                }
                cfg.first_draw = a;
                cfg.last_draw = b;
            } else if (key == "limit" || key == "step" || key == "step_fragments") {
                if (!parse_int(value, a) || a < (key == "limit" ? 1 : 0)) {
                    error = key + "= expects a " + (key == "limit" ? "positive" : "non-negative") + " integer, got '" +
                            value + "'";
                    return false;
                }
                (key == "limit" ? cfg.limit : key == "step" ? cfg.step : cfg.step_fragments) = a;
            } else {
                error = "unknown key '" + key + "' (expected out, pixel, draws, limit, step, step_fragments)";
                return false;
            }
        }
    }
    if (cfg.out.empty()) {
        if (cfg.step >= 0 || cfg.step_fragments >= 0) return true;  // step mode alone writes no file
        error = "no output file: give out=FILE.json, FILE.html or FILE.txt";
        return false;
    }
    if (ends_with(cfg.out, ".html") || ends_with(cfg.out, ".htm")) cfg.format = OutputFormat::Html;
    else if (ends_with(cfg.out, ".txt")) cfg.format = OutputFormat::Text;
    else if (ends_with(cfg.out, ".json")) cfg.format = OutputFormat::Json;
    else {
        error = "output '" + cfg.out + "' must end in .json, .html or .txt";
        return false;
    }
    return true;
}

}  // namespace fixpipe::trace
