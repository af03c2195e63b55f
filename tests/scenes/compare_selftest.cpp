// Unit tests of the cross-check metrics (tools/compare): synthetic image pairs whose differences are
// known exactly, so every metric and every tolerance limit is checked against a hand count.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "image.hpp"
#include "json.hpp"
#include "metrics.hpp"

#include <cmath>
#include <doctest/doctest.h>

using namespace fpcmp;

namespace {

Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t *p = im.at(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = a;
    }
  return im;
}

} // namespace

TEST_CASE("identical images: all zero, infinite PSNR, within the default tolerance") {
  Image a = filled(10, 10, 10, 20, 30, 255);
  Metrics m;
  std::string err, why;
  Image heat;
  REQUIRE(compare_images(a, a, m, &heat, err));
  CHECK(m.pixels == 100);
  CHECK(m.differing == 0);
  CHECK(m.over1 == 0);
  CHECK(m.max_diff == 0);
  CHECK(m.coverage_mismatches == 0);
  CHECK(std::isinf(m.psnr));
  CHECK(m.first_x == -1);
  CHECK(within(m, Tolerance{}, why));
  // Heat map: identical touched pixels are grey 40 + lum/4; lum = (10*77 + 20*150 + 30*29) >> 8 = 18.
  CHECK(heat.at(3, 3)[0] == 40 + 18 / 4);
  CHECK(heat.at(3, 3)[3] == 255);
}

TEST_CASE("counts of differing, > 1 and > 8 levels, max difference, bounding box, PSNR") {
  Image a = filled(100, 10, 100, 100, 100, 255), b = a; // 1000 pixels
  b.at(5, 2)[0] = 101;  // 1 level
  b.at(6, 2)[1] = 98;   // 2 levels
  b.at(7, 3)[2] = 109;  // 9 levels
  b.at(90, 8)[0] = 103; // 3 levels
  Metrics m;
  std::string err, why;
  REQUIRE(compare_images(a, b, m, nullptr, err));
  CHECK(m.differing == 4);
  CHECK(m.over1 == 3);
  CHECK(m.over8 == 1);
  CHECK(m.max_diff == 9);
  CHECK(m.coverage_mismatches == 0);
  CHECK(m.bbox_x0 == 5);
  CHECK(m.bbox_x1 == 90);
  CHECK(m.bbox_y0 == 2);
  CHECK(m.bbox_y1 == 8);
  CHECK(m.first_x == 5);
  CHECK(m.first_y == 2);
  CHECK(m.first_b[0] == 101);
  // MSE over 3000 channel values: (1 + 4 + 81 + 9) / 3000.
  double expect = 10.0 * std::log10(255.0 * 255.0 / (95.0 / 3000.0));
  CHECK(m.psnr == doctest::Approx(expect).epsilon(1e-12));
  CHECK_FALSE(within(m, Tolerance{}, why)); // 0.3% > 1 level and max 9 > 2
  CHECK(why.find("0.3000% of pixels") != std::string::npos);
  CHECK(why.find("max difference 9") != std::string::npos);
}

TEST_CASE("default tolerance boundaries: 0.1% of pixels at 2 levels pass, one more fails, 3 levels fail") {
  Image a = filled(100, 100, 50, 50, 50, 255), b = a; // 10000 pixels: 0.1% = 10
  for (int i = 0; i < 10; ++i) b.at(i, 0)[1] = 52;
  Metrics m;
  std::string err, why;
  REQUIRE(compare_images(a, b, m, nullptr, err));
  CHECK(m.over1 == 10);
  CHECK(within(m, Tolerance{}, why));
  b.at(10, 0)[1] = 52;
  REQUIRE(compare_images(a, b, m, nullptr, err));
  CHECK_FALSE(within(m, Tolerance{}, why));
  b = a;
  b.at(0, 0)[2] = 53;
  REQUIRE(compare_images(a, b, m, nullptr, err));
  CHECK(m.over1 == 1);
  CHECK_FALSE(within(m, Tolerance{}, why)); // 3 levels > max 2
  // Every pixel 1 level off is allowed by the default tolerance, not by a zero one.
  b = filled(100, 100, 51, 50, 50, 255);
  REQUIRE(compare_images(a, b, m, nullptr, err));
  CHECK(m.differing == 10000);
  CHECK(m.over1 == 0);
  CHECK(within(m, Tolerance{}, why));
  Tolerance exact{0, 0.0, 0};
  CHECK_FALSE(within(m, exact, why));
}

TEST_CASE("coverage mismatches via alpha 0 = untouched") {
  Image a = filled(8, 8, 0, 0, 0, 0), b = a;
  b.at(2, 3)[0] = 0;
  b.at(2, 3)[3] = 255; // touched by b only, colour black: still a mismatch
  a.at(4, 4)[3] = 255;
  a.at(4, 4)[1] = 200; // touched by a only
  Metrics m;
  std::string err, why;
  Image heat;
  REQUIRE(compare_images(a, b, m, &heat, err));
  CHECK(m.coverage_mismatches == 2);
  CHECK(m.max_diff_same_coverage == 0);
  CHECK(m.over8 == 2);
  CHECK_FALSE(within(m, Tolerance{}, why));
  CHECK(why.find("2 coverage mismatches") != std::string::npos);
  CHECK(heat.at(2, 3)[0] == 255);
  CHECK(heat.at(2, 3)[1] == 0);
  CHECK(heat.at(2, 3)[2] == 255);
  CHECK(heat.at(0, 0)[0] == 0); // untouched by both: black
  Tolerance loose{2, 0.05, 2};
  CHECK(within(m, loose, why));
}

TEST_CASE("different sizes are an error") {
  Metrics m;
  std::string err;
  CHECK_FALSE(compare_images(Image(4, 4), Image(4, 5), m, nullptr, err));
  CHECK(err.find("4x4 vs 4x5") != std::string::npos);
}

TEST_CASE("PNG round trip and base64") {
  Image a = filled(3, 2, 1, 2, 3, 4);
  a.at(2, 1)[0] = 250;
  std::string err, path = "compare_selftest_roundtrip.png";
  REQUIRE(write_png(path, a, err));
  Image b;
  REQUIRE(load_png(path, b, err));
  CHECK(b.width == 3);
  CHECK(b.height == 2);
  CHECK(b.rgba == a.rgba);
  std::remove(path.c_str());
  CHECK_FALSE(load_png("does-not-exist.png", b, err));
  CHECK(err.find("does-not-exist.png") != std::string::npos);
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foobar") == "Zm9vYmFy");
}

TEST_CASE("JSON reader") {
  Json j;
  std::string err;
  REQUIRE(parse_json("{\"a\": [1, 2.5, -3e2], \"s\": \"x\\\"y\\u0041\", \"t\": true, \"n\": null}", j, err));
  REQUIRE(j.get("a"));
  CHECK(j.get("a")->array.size() == 3);
  CHECK(j.get("a")->array[2].number == -300.0);
  CHECK(j.get("s")->string == "x\"yA");
  CHECK(j.get("t")->boolean);
  CHECK_FALSE(parse_json("{\"a\": 1,\n \"b\" 2}", j, err));
  CHECK(err.find("line 2") != std::string::npos);
  CHECK_FALSE(parse_json("[1] x", j, err));
  CHECK(json_quote("a\"b\\c\n") == "\"a\\\"b\\\\c\\n\"");
}
