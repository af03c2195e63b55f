#include "sampler.hpp"

#include <cmath>

namespace heightplot {

double gaussian(double x, double y) { return std::exp(-(x * x + y * y)); }

UniformGrid sample_uniform(const HeightFunction &f, double xmin, double xmax, double ymin, double ymax, int nx,
                           int ny) {
    UniformGrid grid(xmin, xmax, ymin, ymax, nx, ny);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            grid.set_z(i, j, f(grid.x(i), grid.y(j)));
    return grid;
}

} // namespace heightplot
