// Image-pair metrics and tolerances of the Mesa cross-check (fixpipe issue 3).
#pragma once

#include "image.hpp"

#include <string>

namespace fpcmp {

// A pixel was touched by an implementation iff its alpha is non-zero: scenes clear to alpha 0 and
// draw with alpha 1 (tests/scenes/scenes.h).
inline bool touched(const std::uint8_t *p) { return p[3] != 0; }

struct Metrics {
  int width = 0, height = 0;
  long pixels = 0;
  long coverage_mismatches = 0; // touched by exactly one of the two images
  long differing = 0;           // any channel differs at all (coverage mismatches included)
  long over1 = 0;               // largest channel difference > 1 (coverage mismatches included)
  long over8 = 0;               // largest channel difference > 8 (coverage mismatches included)
  int max_diff = 0;             // largest channel difference over all pixels
  int max_diff_same_coverage = 0; // largest channel difference over pixels with equal coverage
  double psnr = 0.0;            // over the RGB channels of all pixels, dB; infinity when identical
  // Where the errors are: bounding box of the pixels with any difference (top-down rows);
  // empty (x0 > x1) when identical.
  int bbox_x0 = 0, bbox_y0 = 0, bbox_x1 = -1, bbox_y1 = -1;
  // First differing pixel in reading order (top-down), with both values: for the report.
  int first_x = -1, first_y = -1;
  std::uint8_t first_a[4] = {0, 0, 0, 0}, first_b[4] = {0, 0, 0, 0};

  double share_differing() const { return pixels ? static_cast<double>(differing) / pixels : 0.0; }
  double share_over1() const { return pixels ? static_cast<double>(over1) / pixels : 0.0; }
  double share_over8() const { return pixels ? static_cast<double>(over8) / pixels : 0.0; }
};

// The tolerance a scene is judged by. Default (issue 3): identical coverage, at most 0.1% of the
// pixels more than 1 level off, and no channel more than 2 levels off on pixels both images
// touched (or both left untouched).
struct Tolerance {
  long coverage_mismatches = 0;
  double share_over1 = 0.001;
  int max_diff = 2;

  bool operator==(const Tolerance &) const = default;
};

// Compares a (the reference: Mesa) with b (fixpipe). Sizes must match: otherwise returns false with
// a message. heat (if not null) receives the amplified difference map:
//   black: untouched by both; dim grey: identical (a's luminance, darkened);
//   blue: 1 level; cyan: 2 levels; yellow: 3..8 levels; red: more than 8 levels;
//   magenta: touched by exactly one image (coverage mismatch).
bool compare_images(const Image &a, const Image &b, Metrics &m, Image *heat, std::string &error);

// True when m is within t; otherwise false and why lists every violated limit.
bool within(const Metrics &m, const Tolerance &t, std::string &why);

} // namespace fpcmp
