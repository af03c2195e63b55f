// Fuzz target expression: the path of heightplot --function EXPR (docs/robustness.md "Fuzzing").
// The input (at most 1024 bytes) is the expression text; as in job.cpp, a built-in name is looked up
// first, anything else goes to fixpipe::heightplot::expression_function (muparser). A bad expression
// must be reported as std::invalid_argument; a good one is sampled on an 8 x 6 grid with
// sample_uniform and evaluated at a few extreme points (NaN, +-Inf, 1e308, 0), where any double is a
// valid result.
#include <fixpipe/heightplot.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 1024) return 0;
    namespace hp = fixpipe::heightplot;
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::optional<hp::Function> fn = hp::builtin_function(text);
    if (!fn) {
        try {
            fn = hp::expression_function(text);
        } catch (const std::invalid_argument&) {
            return 0;  // reported to the user as a bad expression
        }
    }
    const hp::Dataset d = hp::sample_uniform(fn->f, -1, 1, -1, 1, 8, 6);
    (void)d.bounds(false);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const double points[][2] = {{nan, 0}, {inf, -inf}, {1e308, -1e308}, {0, 0}, {-0.0, 5e-324}};
    for (const auto& p : points) (void)fn->f(p[0], p[1]);
    return 0;
}
