// Sampling: a function z = f(x, y) becomes a dataset (the book's Listing 2.2 split: data generation
// is decoupled from drawing). GL-free.
#pragma once

#include "dataset.hpp"

#include <functional>

namespace heightplot {

using HeightFunction = std::function<double(double x, double y)>;

// The book's running example, f(x, y) = exp(-(x^2 + y^2)).
double gaussian(double x, double y);

// Evaluates f at every sample of a uniform nx x ny grid over [xmin, xmax] x [ymin, ymax].
UniformGrid sample_uniform(const HeightFunction &f, double xmin, double xmax, double ymin, double ymax, int nx,
                           int ny);

} // namespace heightplot
