// fixpipe heightplot: the height plot of chapter 2 ("the book") as a C++ library.
//
//   data      Dataset: the book's matrix of samples with its sample positions; uniform (Xmin, Xmax,
//             Ymin, Ymax, Nx, Ny of section 2.1) or nonuniform (explicit positions per axis).
//   sampling  a function z = f(x, y) -> Dataset, uniformly or with a density that grows towards a
//             focus point (Figure 2.3b).
//   normals   analytic (from the gradient), averaged (equation 2.7) or area-weighted (equation 2.8).
//   drawing   GL_QUADS through the OpenGL 1.x C API into the current context (flat or Gouraud
//             shading, lighting, a colour or a colormap by height, texture, grid, blending, viewport).
//
// Everything but draw_scene() and its helpers is GL-free. draw_scene() only calls the public GL/GLU C
// entry points, so the same code runs on fixpipe and on Mesa.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fixpipe::heightplot {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

// An axis-aligned box in scene coordinates.
struct Bounds {
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0, zmin = 0, zmax = 0;
};

// Largest dataset accepted by the samplers and loaders (checked before allocating).
inline constexpr long long max_samples_per_axis = 1 << 16;
inline constexpr long long max_samples_total = 1LL << 26;

// z(i, j) at (x_i, y_j), i < nx along x, j < ny along y. Positions are strictly increasing. A NaN
// sample is a hole: the quads touching it are not drawn.
class Dataset {
public:
    // Uniform: x_i = xmin + i * (xmax - xmin) / (nx - 1), the last one exactly xmax; likewise y.
    // Throws std::invalid_argument unless 2 <= nx, ny, the size is within the limits above and
    // xmin < xmax, ymin < ymax (all finite). z starts at 0.
    Dataset(double xmin, double xmax, double ymin, double ymax, int nx, int ny);
    // Nonuniform: the given positions (at least 2 per axis, finite, strictly increasing).
    static Dataset nonuniform(std::vector<double> xs, std::vector<double> ys);

    int nx() const { return static_cast<int>(xs_.size()); }
    int ny() const { return static_cast<int>(ys_.size()); }
    double x(int i) const { return xs_[static_cast<std::size_t>(i)]; }
    double y(int j) const { return ys_[static_cast<std::size_t>(j)]; }
    double xmin() const { return xs_.front(); }
    double xmax() const { return xs_.back(); }
    double ymin() const { return ys_.front(); }
    double ymax() const { return ys_.back(); }
    bool is_uniform() const { return uniform_; }
    const std::vector<double> &xs() const { return xs_; }
    const std::vector<double> &ys() const { return ys_; }

    double z(int i, int j) const { return z_[index(i, j)]; }
    void set_z(int i, int j, double value) { z_[index(i, j)] = value; }
    const std::vector<double> &values() const { return z_; }

    // The box of every finite sample (z range 0..0 if none); include_base_plane adds z = 0, where
    // the domain grid is drawn.
    Bounds bounds(bool include_base_plane) const;

private:
    Dataset() = default;
    std::size_t index(int i, int j) const {
        return static_cast<std::size_t>(j) * xs_.size() + static_cast<std::size_t>(i);
    }
    std::vector<double> xs_, ys_, z_;
    bool uniform_ = true;
};
using UniformGrid = Dataset; // the name of the first version

// ---- functions and sampling ------------------------------------------------------------------
using HeightFunction = std::function<double(double x, double y)>;
// (df/dx, df/dy) at (x, y).
using GradientFunction = std::function<std::array<double, 2>(double x, double y)>;

struct Function {
    std::string name;
    HeightFunction f;
    GradientFunction gradient; // empty: normals come from central differences of f
};

// The book's running example, f(x, y) = exp(-(x^2 + y^2)).
double gaussian(double x, double y);
// Figure 2.3's rapidly varying function sin(1/(x^2 + y^2)), 0 at the origin.
double ripple(double x, double y);

// Built-in functions: gaussian, ripple, saddle (x^2 - y^2), sinc (sin(pi r) / (pi r)), peaks
// (MATLAB's, on [-1,1]^2: x and y scaled by 3, z by 1/8), paraboloid (x^2 + y^2). nullopt otherwise.
std::optional<Function> builtin_function(const std::string &name);
std::vector<std::string> builtin_function_names();
// An expression in x and y (muparser syntax, e.g. "sin(x)*cos(y)", "x^2-y^2"). Throws
// std::invalid_argument with muparser's message and the 1-based position on a bad expression.
Function expression_function(const std::string &expression);

Dataset sample_uniform(const HeightFunction &f, double xmin, double xmax, double ymin, double ymax, int nx, int ny);

// Positions along one axis, denser towards focus (which may lie outside [lo, hi]): the samples
// x = focus + s * g(t), g(t) = sign(t) |t|^3, for t uniform between the two ends, so that the local
// density grows as distance^(-2/3) towards the focus. Exactly lo and hi at the ends.
std::vector<double> radial_positions(double lo, double hi, int n, double focus);
// Nonuniform tensor grid from radial_positions along both axes (Figure 2.3b).
Dataset sample_radial(const HeightFunction &f, double xmin, double xmax, double ymin, double ymax, int nx, int ny,
                      double focus_x, double focus_y);

// ---- normals ---------------------------------------------------------------------------------
enum class NormalMethod { analytic, average, area };

// Unnormalized normal of quad (i, j)..(i+1, j+1): the cross product of its diagonals, pointing to
// +z, with length twice the quad's area (exact for planar quads). Zero if a corner is NaN.
Vec3 quad_normal_raw(const Dataset &d, int i, int j);
// Unit normal per sample (row-major like the values). analytic: (-fx, -fy, 1) normalized with the
// gradient of fn (fn->gradient, else central differences of fn->f with a step of 1e-6 of the cell;
// without fn, central differences of the samples, one-sided at the border); average: equation
// 2.7, the mean of the unit normals of the quads sharing the sample; area: equation 2.8, weighted
// by the quads' areas. Quads touching NaN samples do not count; (0, 0, 1) when none is left.
std::vector<Vec3> vertex_normals(const Dataset &d, NormalMethod method, const Function *fn = nullptr);

// ---- colour ----------------------------------------------------------------------------------
struct Rgba {
    float r = 0, g = 0, b = 0, a = 1;
};
enum class Colormap { viridis, magma, coolwarm, gray, rainbow };
std::optional<Colormap> colormap_from_name(const std::string &name);
// t in [0, 1] (clamped; NaN -> 0).
Rgba colormap_color(Colormap map, double t);

// ---- images ------------------------------------------------------------------------------------
// 8-bit RGBA, rows top to bottom.
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};
// 8-bit luminance texture (rows bottom to top, the GL order).
struct LuminanceTexture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> texels;
};
// n x n squares (1 <= n <= 256) on a 256 x 256 texture, white in the corner at (0, 0).
LuminanceTexture checker_texture(int n);

// ---- camera ------------------------------------------------------------------------------------
struct Camera {
    Vec3 eye, center, up{0, 0, 1};
    double fovy_degrees = 45;
    double near_plane = 0.1, far_plane = 10;
    bool orthographic = false; // glOrtho with the fov's extent at the centre's distance
};
// The book's default camera: centre = the box's centre, up = +z, the eye 1.1 box diagonals away,
// front-right (azimuth -60 degrees) at an elevation of 30 degrees; the field of view keeps the box in
// a view area of the given aspect (width / height), near and far enclose it.
Camera default_camera(const Bounds &scene, double aspect);
// Sets the field of view (fit_fov: every corner of the box in view with a 5% margin) and/or the near
// and far planes (fit_planes: just outside the box, near at least 1/1000 of the eye's distance).
void fit_to_bounds(Camera &camera, const Bounds &scene, double aspect, bool fit_fov, bool fit_planes);
// The camera turned by degrees about the vertical axis (up) through the centre.
Camera orbit(const Camera &camera, double degrees);

// ---- drawing -----------------------------------------------------------------------------------
enum class Shading { flat, gouraud };
enum class TexEnv { modulate, replace, decal, blend };
enum class Blend { over, additive };
enum class ViewportMode { fit, stretch };

struct Style {
    Shading shading = Shading::flat;
    bool lighting = true;
    Rgba color{0.3f, 0.8f, 0.37f, 1.0f}; // the book's green (section 2.3); a is --alpha
    std::optional<Colormap> colormap;    // colour by height instead of color (alpha from color.a)
    bool draw_plot = true;
    bool draw_grid = false;              // the sample domain at z = 0, framed in red
    Rgba grid_color{1, 0, 0, 1};
    Rgba background{0, 0, 0, 0};         // alpha 0, so that untouched pixels stay transparent
    Blend blend = Blend::over;           // used when color.a < 1
    std::optional<LuminanceTexture> texture;
    double texscale = 2;                 // texcoords (x, y) -> [0, texscale] over the domain
    TexEnv texenv = TexEnv::modulate;
    std::array<float, 4> light{-1, -1, 2, 0}; // GL_POSITION in scene coordinates
    float ambient = 0.2f;                // GL_LIGHT_MODEL_AMBIENT grey level
    float specular = 0;                  // material specular grey level
    float shininess = 32;
};

struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
};
// The viewport for a view area of aspect view_aspect in a window: stretch fills the window; fit is
// the largest centred rectangle of that aspect (section 2.6, Figure 2.11).
Viewport compute_viewport(ViewportMode mode, double view_aspect, int window_x, int window_y, int window_width,
                          int window_height);

// Into the current GL context: the camera on a viewport, then grid and plot. normals: one per sample
// (vertex_normals()); may be empty when style.lighting is off. view_aspect is the projection's aspect.
void draw_plot(const Dataset &data, const std::vector<Vec3> &normals, const Camera &camera, const Style &style,
               const Viewport &viewport, double view_aspect);
// glClear with the style's background (colour and depth), then draw_plot on the whole window.
void draw_scene(const Dataset &data, const std::vector<Vec3> &normals, const Camera &camera, const Style &style,
                int width, int height);

} // namespace fixpipe::heightplot
