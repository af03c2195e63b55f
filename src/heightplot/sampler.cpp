#include <fixpipe/heightplot.hpp>

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace fixpipe::heightplot {

double gaussian(double x, double y) { return std::exp(-(x * x + y * y)); }

double ripple(double x, double y) {
    const double r2 = x * x + y * y;
    return r2 == 0 ? 0.0 : std::sin(1.0 / r2);
}

namespace {

double sinc_r(double r) { return r == 0 ? 1.0 : std::sin(std::numbers::pi * r) / (std::numbers::pi * r); }

double peaks(double x, double y) {
    const double u = 3 * x, v = 3 * y;
    return (3 * (1 - u) * (1 - u) * std::exp(-u * u - (v + 1) * (v + 1)) -
            10 * (u / 5 - u * u * u - std::pow(v, 5)) * std::exp(-u * u - v * v) -
            std::exp(-(u + 1) * (u + 1) - v * v) / 3) /
           8;
}

} // namespace

std::vector<std::string> builtin_function_names() {
    return {"gaussian", "ripple", "saddle", "sinc", "peaks", "paraboloid"};
}

std::optional<Function> builtin_function(const std::string &name) {
    if (name == "gaussian")
        return Function{name, gaussian, [](double x, double y) {
                            const double f = gaussian(x, y);
                            return std::array<double, 2>{-2 * x * f, -2 * y * f};
                        }};
    if (name == "ripple")
        return Function{name, ripple, [](double x, double y) {
                            const double r2 = x * x + y * y;
                            if (r2 == 0)
                                return std::array<double, 2>{0, 0};
                            const double c = -std::cos(1.0 / r2) / (r2 * r2);
                            return std::array<double, 2>{2 * x * c, 2 * y * c};
                        }};
    if (name == "saddle")
        return Function{name, [](double x, double y) { return x * x - y * y; },
                        [](double x, double y) { return std::array<double, 2>{2 * x, -2 * y}; }};
    if (name == "paraboloid")
        return Function{name, [](double x, double y) { return x * x + y * y; },
                        [](double x, double y) { return std::array<double, 2>{2 * x, 2 * y}; }};
    if (name == "sinc")
        return Function{name, [](double x, double y) { return sinc_r(std::sqrt(x * x + y * y)); }, {}};
    if (name == "peaks")
        return Function{name, peaks, {}};
    return std::nullopt;
}

Function expression_function(const std::string &expression) {
    // One parser per Function (muparser keeps pointers to the variables); copies share it, which is
    // fine as rendering is single-threaded per process.
    struct State {
        mu::Parser parser;
        double x = 0, y = 0;
    };
    auto state = std::make_shared<State>();
    try {
        state->parser.DefineVar("x", &state->x);
        state->parser.DefineVar("y", &state->y);
        state->parser.DefineConst("pi", std::numbers::pi);
        state->parser.DefineConst("e", std::numbers::e);
        state->parser.SetExpr(expression);
        state->parser.Eval(); // syntax and unknown names are reported here
    } catch (const mu::Parser::exception_type &e) {
        // muparser counts positions from 0; the caret line shows where.
        const std::size_t pos = std::min<std::size_t>(static_cast<std::size_t>(e.GetPos()), expression.size());
        throw std::invalid_argument("bad expression '" + expression + "': " + e.GetMsg() + "\n  " + expression + "\n  " +
                                    std::string(pos, ' ') + "^");
    }
    return Function{expression,
                    [state](double x, double y) {
                        state->x = x;
                        state->y = y;
                        try {
                            return state->parser.Eval();
                        } catch (const mu::Parser::exception_type &) {
                            return std::numeric_limits<double>::quiet_NaN();
                        }
                    },
                    {}};
}

Dataset sample_uniform(const HeightFunction &f, double xmin, double xmax, double ymin, double ymax, int nx, int ny) {
    Dataset d(xmin, xmax, ymin, ymax, nx, ny);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            d.set_z(i, j, f(d.x(i), d.y(j)));
    return d;
}

std::vector<double> radial_positions(double lo, double hi, int n, double focus) {
    if (n < 2 || !(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(focus))
        throw std::invalid_argument("radial sampling needs n >= 2 and a finite lo < hi and focus");
    // g(t) = sign(t) |t|^3, g^-1(u) = sign(u) |u|^(1/3); the axis is [focus + s g(t0), focus + s g(t1)].
    const double s = std::max(std::abs(hi - focus), std::abs(lo - focus));
    auto g = [](double t) { return t * t * t; };
    auto ginv = [](double u) { return std::cbrt(u); };
    const double t0 = ginv((lo - focus) / s), t1 = ginv((hi - focus) / s);
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
        v[static_cast<std::size_t>(k)] = focus + s * g(t0 + (t1 - t0) * k / (n - 1));
    v.front() = lo;
    v.back() = hi;
    return v;
}

Dataset sample_radial(const HeightFunction &f, double xmin, double xmax, double ymin, double ymax, int nx, int ny,
                      double focus_x, double focus_y) {
    Dataset d = Dataset::nonuniform(radial_positions(xmin, xmax, nx, focus_x), radial_positions(ymin, ymax, ny, focus_y));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            d.set_z(i, j, f(d.x(i), d.y(j)));
    return d;
}

} // namespace fixpipe::heightplot
