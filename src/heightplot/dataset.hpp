// A uniformly sampled height-plot dataset: the book's matrix of samples plus Xmin, Xmax, Ymin, Ymax,
// Nx, Ny (chapter 2, section 2.1). GL-free: sampling and loading fill it, drawing reads it.
#pragma once

#include <cstddef>
#include <vector>

namespace heightplot {

// An axis-aligned box in scene coordinates.
struct Bounds {
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0, zmin = 0, zmax = 0;
};

// Samples z(i, j) = f(x_i, y_j) with x_i = xmin + i * (xmax - xmin) / (nx - 1), likewise y_j.
class UniformGrid {
public:
    // Throws std::invalid_argument unless nx, ny >= 2 and xmin < xmax, ymin < ymax (all finite).
    UniformGrid(double xmin, double xmax, double ymin, double ymax, int nx, int ny);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double xmin() const { return xmin_; }
    double xmax() const { return xmax_; }
    double ymin() const { return ymin_; }
    double ymax() const { return ymax_; }

    // Position of sample column i / row j; the last one is exactly xmax / ymax.
    double x(int i) const;
    double y(int j) const;

    double z(int i, int j) const { return z_[index(i, j)]; }
    void set_z(int i, int j, double value) { z_[index(i, j)] = value; }

    // The box holding every sample; when include_base_plane is set it also holds z = 0, where the
    // domain grid is drawn.
    Bounds bounds(bool include_base_plane) const;

private:
    std::size_t index(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
    }

    double xmin_, xmax_, ymin_, ymax_;
    int nx_, ny_;
    std::vector<double> z_;
};

} // namespace heightplot
