// heightplot-png-probe FILE W H [--figure-2.1]
// Test helper for the heightplot CLI tests: exits 0 when FILE is a PNG of W x H pixels and, with
// --figure-2.1, when its pixels are what the unlit Figure 2.1 scene must give; otherwise prints
// what is wrong and exits 1.

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace {

struct Rgb {
    int r, g, b;
};

// The plot colour (0.3, 0.8, 0.37) in 8 bits: 0.8f * 255 -> 204, 0.37f * 255 -> 94.35 -> 94. For red,
// 0.3f * 255 is exactly 76.5 in float, right on the rounding boundary: round-half-even gives 76 (which
// llvmpipe produces at every pixel), but perspective-correct interpolation (c/w interpolated, then
// divided by the interpolated 1/w) may land an ulp above 76.5 and give 77. Accepting 77 for red only
// is that one ulp, and within the 1 level the project allows against llvmpipe (issue 2).
bool is_plot(const Rgb &p) { return (p.r == 76 || p.r == 77) && p.g == 204 && p.b == 94; }
bool is_grid(const Rgb &p) { return p.r == 255 && p.g == 0 && p.b == 0; }
bool is_background(const Rgb &p) { return p.r == 0 && p.g == 0 && p.b == 0; }

// printf-style, to stay clear of GCC 12's false -Wrestrict on std::string concatenation.
__attribute__((format(printf, 2, 3))) int fail(const char *file, const char *format, ...) {
    std::fprintf(stderr, "%s: ", file);
    va_list args;
    va_start(args, format);
    std::vfprintf(stderr, format, args);
    va_end(args);
    std::fputc('\n', stderr);
    return 1;
}

} // namespace

int main(int argc, char **argv) {
    if (argc != 4 && !(argc == 5 && std::strcmp(argv[4], "--figure-2.1") == 0)) {
        std::fprintf(stderr, "usage: %s FILE WIDTH HEIGHT [--figure-2.1]\n", argv[0]);
        return 2;
    }
    const char *file = argv[1];
    const int want_w = std::atoi(argv[2]), want_h = std::atoi(argv[3]);

    FILE *f = std::fopen(file, "rb");
    if (!f)
        return fail(file, "cannot open");
    unsigned char signature[8] = {};
    const bool is_png = std::fread(signature, 1, 8, f) == 8 && std::memcmp(signature, "\x89PNG\r\n\x1a\n", 8) == 0;
    std::fclose(f);
    if (!is_png)
        return fail(file, "not a PNG file (bad signature)");

    int w = 0, h = 0, channels = 0;
    unsigned char *pixels = stbi_load(file, &w, &h, &channels, 3);
    if (!pixels)
        return fail(file, "cannot decode: %s", stbi_failure_reason());
    int status = 0;
    if (w != want_w || h != want_h) {
        status = fail(file, "size %dx%d, expected %dx%d", w, h, want_w, want_h);
    } else if (argc == 5) {
        auto at = [&](int x, int y) { // y = 0 is the top row
            const unsigned char *p = pixels + (static_cast<std::size_t>(y) * w + x) * 3;
            return Rgb{p[0], p[1], p[2]};
        };
        long plot = 0, grid = 0;
        int lowest_grid_row = -1, lowest_plot_row = -1, highest_plot_row = -1;
        for (int y = 0; y < h && status == 0; ++y) {
            for (int x = 0; x < w; ++x) {
                const Rgb p = at(x, y);
                if (is_plot(p)) {
                    ++plot;
                    if (highest_plot_row < 0)
                        highest_plot_row = y;
                    lowest_plot_row = y;
                } else if (is_grid(p)) {
                    ++grid;
                    lowest_grid_row = y;
                } else if (!is_background(p)) {
                    status = fail(file, "pixel (%d, %d) from the top left is (%d, %d, %d): neither background, plot nor grid colour",
                                  x, y, p.r, p.g, p.b);
                    break;
                }
            }
        }
        const Rgb centre = at(w / 2, h / 2);
        if (status == 0 && !is_plot(centre))
            status = fail(file, "the centre pixel is not the plot colour");
        if (status == 0 && !(is_background(at(0, 0)) && is_background(at(w - 1, 0)) &&
                             is_background(at(0, h - 1)) && is_background(at(w - 1, h - 1))))
            status = fail(file, "the corners are not background");
        if (status == 0 && grid == 0)
            status = fail(file, "no pixel of the red domain grid is visible");
        // Seen from above, the grid at z = 0 shows below the plot's near edge: the lowest coloured row
        // is red. This catches an image written upside down.
        if (status == 0 && !(lowest_grid_row > lowest_plot_row))
            status = fail(file, "the red grid is not below the plot (image upside down?)");
        if (status == 0 && !(highest_plot_row < h / 2 && lowest_plot_row > h / 2))
            status = fail(file, "the plot does not straddle the image's middle row");
        if (status == 0)
            std::printf("%s: %dx%d, %ld plot and %ld grid pixels\n", file, w, h, plot, grid);
    }
    stbi_image_free(pixels);
    return status;
}
