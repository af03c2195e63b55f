#include <fixpipe/heightplot.hpp>

#include <cmath>

namespace fixpipe::heightplot {
namespace {

Vec3 sub(const Vec3 &a, const Vec3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross(const Vec3 &a, const Vec3 &b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length(const Vec3 &v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
Vec3 unit_or_up(const Vec3 &v) {
    const double l = length(v);
    return l > 0 && std::isfinite(l) ? Vec3{v.x / l, v.y / l, v.z / l} : Vec3{0, 0, 1};
}
Vec3 from_gradient(double fx, double fy) { return unit_or_up({-fx, -fy, 1}); }

} // namespace

Vec3 quad_normal_raw(const Dataset &d, int i, int j) {
    const Vec3 p0{d.x(i), d.y(j), d.z(i, j)}, p1{d.x(i + 1), d.y(j), d.z(i + 1, j)};
    const Vec3 p2{d.x(i + 1), d.y(j + 1), d.z(i + 1, j + 1)}, p3{d.x(i), d.y(j + 1), d.z(i, j + 1)};
    if (!std::isfinite(p0.z) || !std::isfinite(p1.z) || !std::isfinite(p2.z) || !std::isfinite(p3.z))
        return {0, 0, 0};
    // (p2 - p0) x (p3 - p1): for a planar quad, twice its area along its normal (+z for a height field).
    return cross(sub(p2, p0), sub(p3, p1));
}

std::vector<Vec3> vertex_normals(const Dataset &d, NormalMethod method, const Function *fn) {
    const int nx = d.nx(), ny = d.ny();
    std::vector<Vec3> n(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
    auto at = [&](int i, int j) -> Vec3 & { return n[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)]; };

    if (method == NormalMethod::analytic) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                const double x = d.x(i), y = d.y(j);
                double fx = 0, fy = 0;
                if (fn && fn->gradient) {
                    const auto g = fn->gradient(x, y);
                    fx = g[0];
                    fy = g[1];
                } else if (fn && fn->f) {
                    // Central differences of f, step a millionth of the neighbouring cell.
                    const double hx = 1e-6 * (d.x(i < nx - 1 ? i + 1 : i) - d.x(i > 0 ? i - 1 : i));
                    const double hy = 1e-6 * (d.y(j < ny - 1 ? j + 1 : j) - d.y(j > 0 ? j - 1 : j));
                    fx = (fn->f(x + hx, y) - fn->f(x - hx, y)) / (2 * hx);
                    fy = (fn->f(x, y + hy) - fn->f(x, y - hy)) / (2 * hy);
                } else {
                    // Differences of the samples (one-sided at the border).
                    const int i0 = i > 0 ? i - 1 : i, i1 = i < nx - 1 ? i + 1 : i;
                    const int j0 = j > 0 ? j - 1 : j, j1 = j < ny - 1 ? j + 1 : j;
                    fx = (d.z(i1, j) - d.z(i0, j)) / (d.x(i1) - d.x(i0));
                    fy = (d.z(i, j1) - d.z(i, j0)) / (d.y(j1) - d.y(j0));
                }
                at(i, j) = std::isfinite(fx) && std::isfinite(fy) ? from_gradient(fx, fy) : Vec3{0, 0, 1};
            }
        }
        return n;
    }

    // Accumulate each quad's normal (unit for eq. 2.7, raw = 2 * area * unit for eq. 2.8; the common
    // factor 2 does not change the direction) into its four corners, then normalize.
    for (int j = 0; j + 1 < ny; ++j) {
        for (int i = 0; i + 1 < nx; ++i) {
            Vec3 q = quad_normal_raw(d, i, j);
            const double l = length(q);
            if (!(l > 0) || !std::isfinite(l))
                continue;
            if (method == NormalMethod::average)
                q = {q.x / l, q.y / l, q.z / l};
            for (const auto &[di, dj] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}}) {
                Vec3 &v = at(i + di, j + dj);
                v = {v.x + q.x, v.y + q.y, v.z + q.z};
            }
        }
    }
    for (Vec3 &v : n)
        v = unit_or_up(v);
    return n;
}

} // namespace fixpipe::heightplot
