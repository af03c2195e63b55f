// heightplot-png-compare REFERENCE.png TEST.png
// Test helper: compares two RGBA PNGs (heightplot --keep-alpha) at the project's default tolerance
// (docs/cross-check.md): identical coverage (alpha 0 in both or in neither), at most 0.1% of the
// pixels with a colour channel more than 1 level off, and no colour channel more than 2 levels off
// anywhere. The colour channels are R, G, B: heightplot's product is an RGB PNG, and the alpha channel
// is only written (--keep-alpha) to tell the touched pixels from the background; its own largest
// difference is printed as information.
// Prints the metrics; exits 0 within tolerance, 1 outside it, 2 on bad input.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

int main(int argc, char **argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s REFERENCE.png TEST.png\n", argv[0]);
        return 2;
    }
    int w[2], h[2], n[2];
    unsigned char *px[2];
    for (int k = 0; k < 2; ++k) {
        px[k] = stbi_load(argv[1 + k], &w[k], &h[k], &n[k], 4);
        if (!px[k]) {
            std::fprintf(stderr, "%s: cannot read: %s\n", argv[1 + k], stbi_failure_reason());
            return 2;
        }
        if (n[k] != 4) {
            std::fprintf(stderr, "%s: %d channels; the comparison needs RGBA (heightplot --keep-alpha)\n", argv[1 + k], n[k]);
            return 2;
        }
    }
    if (w[0] != w[1] || h[0] != h[1]) {
        std::fprintf(stderr, "sizes differ: %dx%d vs %dx%d\n", w[0], h[0], w[1], h[1]);
        return 1;
    }
    const long pixels = static_cast<long>(w[0]) * h[0];
    long coverage = 0, over1 = 0, differing = 0;
    int max_diff = 0, max_alpha_diff = 0, first_x = -1, first_y = -1;
    for (long p = 0; p < pixels; ++p) {
        const unsigned char *a = px[0] + p * 4, *b = px[1] + p * 4;
        if ((a[3] != 0) != (b[3] != 0))
            ++coverage;
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(a[c] - b[c]));
        max_alpha_diff = std::max(max_alpha_diff, std::abs(a[3] - b[3]));
        if (d > 0) {
            ++differing;
            if (first_x < 0) {
                first_x = static_cast<int>(p % w[0]);
                first_y = static_cast<int>(p / w[0]);
            }
        }
        if (d > 1)
            ++over1;
        max_diff = std::max(max_diff, d);
    }
    const double share = static_cast<double>(over1) / static_cast<double>(pixels);
    std::printf("%s vs %s: %ld pixels, %ld differ, %ld coverage mismatches, %ld (%.4f%%) more than 1 level off, "
                "max difference %d (alpha: %d)",
                argv[1], argv[2], pixels, differing, coverage, over1, 100.0 * share, max_diff, max_alpha_diff);
    if (first_x >= 0)
        std::printf(", first difference at (%d, %d) from the top left", first_x, first_y);
    std::printf("\n");
    stbi_image_free(px[0]);
    stbi_image_free(px[1]);
    const bool ok = coverage == 0 && share <= 0.001 && max_diff <= 2;
    if (!ok)
        std::printf("OUTSIDE the default tolerance (coverage 0, <= 0.1%% over 1 level, max 2)\n");
    return ok ? 0 : 1;
}
