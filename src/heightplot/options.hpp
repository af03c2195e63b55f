// The command line of heightplot (CLI11). GL-free. Exit codes: 0 after --help, 2 for a usage error.
#pragma once

#include "loaders.hpp"

#include <fixpipe/heightplot.hpp>

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fixpipe::heightplot {

// OSMesa's largest buffer side (Mesa's OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT and fixpipe's limit).
inline constexpr int max_image_side = 16384;
inline constexpr int max_frames = 1000000;

struct Options {
    std::string output;          // -o / --output (required unless --figures)
    int width = 640, height = 480; // --size WxH
    std::string figure;          // --figure N (already expanded into the options below)
    std::string figures_dir;     // --figures DIR

    std::string function = "gaussian"; // --function NAME|EXPR
    std::string data;                  // --data FILE
    Domain domain;                     // --domain
    NanPolicy nan = NanPolicy::skip;
    double zscale = 1;
    int nx = 30, ny = 30;              // --samples NX[xNY]
    bool radial = false;               // --sampling radial[:FX,FY]
    double focus_x = 0, focus_y = 0;
    std::optional<NormalMethod> normals; // default: analytic for a function, average for data

    Style style;                       // shading, colour, texture, grid, blending, light
    std::string texture;               // "" none, "checker[:N]", or a file
    ViewportMode viewport = ViewportMode::fit;
    std::optional<double> aspect;      // --aspect: the view area's aspect; default the window's
    bool split_viewports = false;      // Figure 2.11: stretch | fit side by side

    std::optional<Vec3> eye, center, up;
    std::optional<double> fov, near_plane, far_plane;
    bool ortho = false;

    int frames = 0;                    // --frames N (0: a single image)
    double orbit_degrees = 360;
    std::optional<std::pair<int, int>> frame_range; // [A, B)
    int jobs = 0;                      // 0: all cores
    bool keep_alpha = false;

    // The pipeline tracer (fixpipe only; docs/tracing.md).
    std::string trace;                     // --trace FILE.json|.html|.txt, or a FIXPIPE_TRACE spec
    std::vector<std::string> trace_pixels; // --trace-pixel X,Y (GL window coordinates)
    long long trace_limit = 0;             // --trace-limit N (0: the tracer's default)
    long long step = -1;                   // --step K: draw only the first K primitives
    long long step_fragments = -1;         // --step-fragments K
    bool tracing() const { return !trace.empty() || step >= 0 || step_fragments >= 0; }
};

// The tracer's spec (FIXPIPE_TRACE syntax) for the trace and step options; "" when not tracing.
std::string trace_spec(const Options &o);

struct ParseOutcome {
    std::optional<Options> options; // set when the program should run
    int exit_code = 0;              // otherwise: exit with this code (0 help, 2 usage error)
};

// The figures of chapter 2, in order, and the options each stands for.
const std::vector<std::string> &figure_names();
std::vector<std::string> figure_arguments(const std::string &figure); // empty if unknown

// Parses argv. Help goes to out; usage errors go to err as "<program>: <what>" plus a hint. A
// --figure N is replaced by its options, placed before the others so that they can override them.
ParseOutcome parse_command_line(int argc, const char *const *argv, std::ostream &out, std::ostream &err);

// Parses "WxH" (decimal, 1..max_image_side each); nullopt when malformed or out of range.
std::optional<std::pair<int, int>> parse_size(const std::string &text);
// "a,b,c..." with exactly n (or, when n_alt > 0, n_alt) finite numbers.
std::optional<std::vector<double>> parse_numbers(const std::string &text, std::size_t n, std::size_t n_alt = 0);
// black | white | #RRGGBB
std::optional<Rgba> parse_background(const std::string &text);

} // namespace fixpipe::heightplot
