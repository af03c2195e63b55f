#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace fpcmp {

bool compare_images(const Image &a, const Image &b, Metrics &m, Image *heat, std::string &error) {
  if (a.width != b.width || a.height != b.height) {
    error = "image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
            std::to_string(b.width) + "x" + std::to_string(b.height);
    return false;
  }
  m = Metrics{};
  m.width = a.width;
  m.height = a.height;
  m.pixels = static_cast<long>(a.width) * a.height;
  if (heat) *heat = Image(a.width, a.height);
  double squared = 0.0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t *pa = a.at(x, y), *pb = b.at(x, y);
      bool ta = touched(pa), tb = touched(pb);
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(static_cast<int>(pa[c]) - static_cast<int>(pb[c])));
      for (int c = 0; c < 3; ++c) {
        double e = static_cast<double>(pa[c]) - static_cast<double>(pb[c]);
        squared += e * e;
      }
      bool mismatch = ta != tb;
      if (mismatch) ++m.coverage_mismatches;
      else m.max_diff_same_coverage = std::max(m.max_diff_same_coverage, d);
      m.max_diff = std::max(m.max_diff, d);
      if (d > 0 || mismatch) {
        ++m.differing;
        if (m.first_x < 0) {
          m.first_x = x;
          m.first_y = y;
          std::copy(pa, pa + 4, m.first_a);
          std::copy(pb, pb + 4, m.first_b);
        }
        if (m.bbox_x1 < m.bbox_x0) {
          m.bbox_x0 = m.bbox_x1 = x;
          m.bbox_y0 = m.bbox_y1 = y;
        } else {
          m.bbox_x0 = std::min(m.bbox_x0, x);
          m.bbox_x1 = std::max(m.bbox_x1, x);
          m.bbox_y0 = std::min(m.bbox_y0, y);
          m.bbox_y1 = std::max(m.bbox_y1, y);
        }
      }
      if (d > 1 || mismatch) ++m.over1;
      if (d > 8 || mismatch) ++m.over8;
      if (heat) {
        std::uint8_t *h = heat->at(x, y);
        std::uint8_t r = 0, g = 0, bl = 0;
        if (mismatch) {
          r = 255, g = 0, bl = 255;
        } else if (d == 0) {
          if (ta) {
            int lum = (pa[0] * 77 + pa[1] * 150 + pa[2] * 29) >> 8;
            r = g = bl = static_cast<std::uint8_t>(40 + lum / 4);
          }
        } else if (d == 1) {
          r = 0, g = 90, bl = 255;
        } else if (d == 2) {
          r = 0, g = 220, bl = 220;
        } else if (d <= 8) {
          r = 255, g = 220, bl = 0;
        } else {
          r = 255, g = 0, bl = 0;
        }
        h[0] = r, h[1] = g, h[2] = bl, h[3] = 255;
      }
    }
  }
  if (squared == 0.0) {
    m.psnr = std::numeric_limits<double>::infinity();
  } else {
    double mse = squared / (3.0 * static_cast<double>(m.pixels));
    m.psnr = 10.0 * std::log10(255.0 * 255.0 / mse);
  }
  return true;
}

bool within(const Metrics &m, const Tolerance &t, std::string &why) {
  why.clear();
  char buf[256];
  if (m.coverage_mismatches > t.coverage_mismatches) {
    std::snprintf(buf, sizeof buf, "%ld coverage mismatches (allowed %ld)", m.coverage_mismatches,
                  t.coverage_mismatches);
    why += buf;
  }
  if (m.share_over1() > t.share_over1) {
    if (!why.empty()) why += "; ";
    std::snprintf(buf, sizeof buf, "%.4f%% of pixels more than 1 level off (allowed %.4f%%)",
                  100.0 * m.share_over1(), 100.0 * t.share_over1);
    why += buf;
  }
  if (m.max_diff_same_coverage > t.max_diff) {
    if (!why.empty()) why += "; ";
    std::snprintf(buf, sizeof buf, "max difference %d levels (allowed %d)", m.max_diff_same_coverage, t.max_diff);
    why += buf;
  }
  return why.empty();
}

} // namespace fpcmp
