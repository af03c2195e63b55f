#include <fixpipe/heightplot.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fixpipe::heightplot {
namespace {

// Control points sampled at t = 0, 1/8, ..., 1 from the published maps (viridis and magma: matplotlib's
// perceptual maps; coolwarm: Moreland's diverging map), interpolated linearly in between.
struct Stop {
    float r, g, b;
};
constexpr Stop viridis_stops[9] = {{0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
                                   {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
                                   {0.135f, 0.659f, 0.518f}, {0.267f, 0.749f, 0.441f}, {0.993f, 0.906f, 0.144f}};
constexpr Stop magma_stops[9] = {{0.001f, 0.000f, 0.014f}, {0.113f, 0.065f, 0.277f}, {0.317f, 0.071f, 0.485f},
                                 {0.513f, 0.148f, 0.508f}, {0.716f, 0.215f, 0.475f}, {0.904f, 0.310f, 0.388f},
                                 {0.987f, 0.536f, 0.382f}, {0.996f, 0.775f, 0.537f}, {0.987f, 0.991f, 0.750f}};
constexpr Stop coolwarm_stops[9] = {{0.230f, 0.299f, 0.754f}, {0.348f, 0.466f, 0.888f}, {0.484f, 0.622f, 0.975f},
                                    {0.619f, 0.744f, 0.999f}, {0.865f, 0.865f, 0.865f}, {0.958f, 0.769f, 0.677f},
                                    {0.958f, 0.604f, 0.484f}, {0.899f, 0.407f, 0.317f}, {0.706f, 0.016f, 0.150f}};

Rgba lerp_stops(const Stop *s, double t) {
    const double u = t * 8;
    const int k = std::min(7, static_cast<int>(u));
    const float w = static_cast<float>(u - k);
    return {s[k].r + (s[k + 1].r - s[k].r) * w, s[k].g + (s[k + 1].g - s[k].g) * w,
            s[k].b + (s[k + 1].b - s[k].b) * w, 1.0f};
}

} // namespace

std::optional<Colormap> colormap_from_name(const std::string &name) {
    if (name == "viridis") return Colormap::viridis;
    if (name == "magma") return Colormap::magma;
    if (name == "coolwarm") return Colormap::coolwarm;
    if (name == "gray" || name == "grey") return Colormap::gray;
    if (name == "rainbow") return Colormap::rainbow;
    return std::nullopt;
}

Rgba colormap_color(Colormap map, double t) {
    t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
    switch (map) {
    case Colormap::viridis: return lerp_stops(viridis_stops, t);
    case Colormap::magma: return lerp_stops(magma_stops, t);
    case Colormap::coolwarm: return lerp_stops(coolwarm_stops, t);
    case Colormap::gray: return {static_cast<float>(t), static_cast<float>(t), static_cast<float>(t), 1.0f};
    case Colormap::rainbow: {
        // Hue from blue (240 degrees) at 0 to red (0) at 1, full saturation and value.
        const double h = (1.0 - t) * 4.0; // sextant 0..4
        const int k = std::min(3, static_cast<int>(h));
        const float f = static_cast<float>(h - k);
        switch (k) {
        case 0: return {1.0f, f, 0.0f, 1.0f};        // red -> yellow
        case 1: return {1.0f - f, 1.0f, 0.0f, 1.0f}; // yellow -> green
        case 2: return {0.0f, 1.0f, f, 1.0f};        // green -> cyan
        default: return {0.0f, 1.0f - f, 1.0f, 1.0f}; // cyan -> blue
        }
    }
    }
    return {};
}

LuminanceTexture checker_texture(int n) {
    if (n < 1 || n > 256)
        throw std::invalid_argument("checker: the number of squares must be 1..256");
    LuminanceTexture t;
    t.width = t.height = 256;
    t.texels.resize(256 * 256);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            t.texels[static_cast<std::size_t>(y) * 256 + static_cast<std::size_t>(x)] =
                ((x * n / 256) + (y * n / 256)) % 2 == 0 ? 255 : 0;
    return t;
}

} // namespace fixpipe::heightplot
