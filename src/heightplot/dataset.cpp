#include <fixpipe/heightplot.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fixpipe::heightplot {
namespace {

void check_shape(long long nx, long long ny) {
    if (nx < 2 || ny < 2)
        throw std::invalid_argument("a dataset needs at least 2 x 2 samples");
    if (nx > max_samples_per_axis || ny > max_samples_per_axis || nx * ny > max_samples_total)
        throw std::invalid_argument(std::to_string(nx) + " x " + std::to_string(ny) +
                                    " samples is too large (at most " + std::to_string(max_samples_per_axis) +
                                    " per axis and " + std::to_string(max_samples_total) + " in all)");
}

void check_axis(const std::vector<double> &v, const char *axis) {
    for (std::size_t k = 0; k < v.size(); ++k) {
        if (!std::isfinite(v[k]))
            throw std::invalid_argument(std::string("the ") + axis + " positions must be finite");
        if (k > 0 && !(v[k - 1] < v[k]))
            throw std::invalid_argument(std::string("the ") + axis + " positions must be strictly increasing");
    }
}

} // namespace

Dataset::Dataset(double xmin, double xmax, double ymin, double ymax, int nx, int ny) {
    check_shape(nx, ny);
    if (!std::isfinite(xmin) || !std::isfinite(xmax) || !std::isfinite(ymin) || !std::isfinite(ymax) ||
        !(xmin < xmax) || !(ymin < ymax))
        throw std::invalid_argument("the domain must be finite with xmin < xmax and ymin < ymax");
    xs_.resize(static_cast<std::size_t>(nx));
    ys_.resize(static_cast<std::size_t>(ny));
    for (int i = 0; i < nx; ++i)
        xs_[static_cast<std::size_t>(i)] = i == nx - 1 ? xmax : xmin + (xmax - xmin) * i / (nx - 1);
    for (int j = 0; j < ny; ++j)
        ys_[static_cast<std::size_t>(j)] = j == ny - 1 ? ymax : ymin + (ymax - ymin) * j / (ny - 1);
    check_axis(xs_, "x"); // a tiny domain can round two positions together
    check_axis(ys_, "y");
    z_.assign(xs_.size() * ys_.size(), 0.0);
}

Dataset Dataset::nonuniform(std::vector<double> xs, std::vector<double> ys) {
    check_shape(static_cast<long long>(xs.size()), static_cast<long long>(ys.size()));
    check_axis(xs, "x");
    check_axis(ys, "y");
    Dataset d;
    d.xs_ = std::move(xs);
    d.ys_ = std::move(ys);
    d.uniform_ = false;
    d.z_.assign(d.xs_.size() * d.ys_.size(), 0.0);
    return d;
}

Bounds Dataset::bounds(bool include_base_plane) const {
    Bounds b{xmin(), xmax(), ymin(), ymax(), 0, 0};
    bool any = false;
    for (double v : z_) {
        if (!std::isfinite(v))
            continue;
        b.zmin = any ? std::min(b.zmin, v) : v;
        b.zmax = any ? std::max(b.zmax, v) : v;
        any = true;
    }
    if (include_base_plane) {
        b.zmin = std::min(b.zmin, 0.0);
        b.zmax = std::max(b.zmax, 0.0);
    }
    return b;
}

} // namespace fixpipe::heightplot
