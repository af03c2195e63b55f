#include "dataset.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace heightplot {

UniformGrid::UniformGrid(double xmin, double xmax, double ymin, double ymax, int nx, int ny)
    : xmin_(xmin), xmax_(xmax), ymin_(ymin), ymax_(ymax), nx_(nx), ny_(ny) {
    if (nx < 2 || ny < 2)
        throw std::invalid_argument("a grid needs at least 2 x 2 samples");
    if (!std::isfinite(xmin) || !std::isfinite(xmax) || !std::isfinite(ymin) || !std::isfinite(ymax) ||
        !(xmin < xmax) || !(ymin < ymax))
        throw std::invalid_argument("the grid domain must be finite with xmin < xmax and ymin < ymax");
    z_.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0.0);
}

double UniformGrid::x(int i) const {
    return i == nx_ - 1 ? xmax_ : xmin_ + (xmax_ - xmin_) * i / (nx_ - 1);
}

double UniformGrid::y(int j) const {
    return j == ny_ - 1 ? ymax_ : ymin_ + (ymax_ - ymin_) * j / (ny_ - 1);
}

Bounds UniformGrid::bounds(bool include_base_plane) const {
    Bounds b{xmin_, xmax_, ymin_, ymax_, z_.front(), z_.front()};
    for (double v : z_) {
        b.zmin = std::min(b.zmin, v);
        b.zmax = std::max(b.zmax, v);
    }
    if (include_base_plane) {
        b.zmin = std::min(b.zmin, 0.0);
        b.zmax = std::max(b.zmax, 0.0);
    }
    return b;
}

} // namespace heightplot
