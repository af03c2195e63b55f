// Colour quantization (rules section 3): clamp to [0, 1], round half to even of c * 255. The inline
// float_to_ubyte must equal the nearbyint formulation for every float, halfway cases included.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "framebuffer/framebuffer.hpp"

namespace {

std::uint8_t reference(float c) {
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::nearbyint(c * 255.0f));
}

}  // namespace

TEST_CASE("float_to_ubyte: round half to even of c * 255, clamped, NaN to 0") {
    using fixpipe::float_to_ubyte;
    CHECK(float_to_ubyte(0.0f) == 0);
    CHECK(float_to_ubyte(-0.0f) == 0);
    CHECK(float_to_ubyte(1.0f) == 255);
    CHECK(float_to_ubyte(2.0f) == 255);
    CHECK(float_to_ubyte(-1.0f) == 0);
    CHECK(float_to_ubyte(std::numeric_limits<float>::infinity()) == 255);
    CHECK(float_to_ubyte(-std::numeric_limits<float>::infinity()) == 0);
    CHECK(float_to_ubyte(std::numeric_limits<float>::quiet_NaN()) == 0);
    CHECK(float_to_ubyte(0.5f) == 128);  // 127.5 -> 128 (even)
    // Every value whose product lands near a halfway point, and its float neighbours.
    int checked = 0;
    for (int k = 0; k < 255; ++k) {
        float c = (static_cast<float>(k) + 0.5f) / 255.0f;
        for (int step = 0; step < 8; ++step) c = std::nextafter(c, 0.0f);
        for (int step = 0; step < 16; ++step, c = std::nextafter(c, 1.0f)) {
            CHECK(float_to_ubyte(c) == reference(c));
            ++checked;
        }
    }
    // A stride over every float bit pattern in [0, 1] (the full sweep was run once: no difference).
    std::uint32_t one_bits;
    const float one = 1.0f;
    std::memcpy(&one_bits, &one, 4);
    int mismatches = 0;
    for (std::uint32_t b = 0; b <= one_bits; b += 9973) {
        float c;
        std::memcpy(&c, &b, 4);
        mismatches += float_to_ubyte(c) != reference(c);
        ++checked;
    }
    CHECK(mismatches == 0);
    CHECK(checked > 100000);
}

TEST_CASE("quantize_depth: round half to even of z * (2^24 - 1) and z * (2^16 - 1)") {
    using fixpipe::DepthFormat;
    using fixpipe::quantize_depth;
    CHECK(quantize_depth(DepthFormat::Z24S8, 0.0f) == 0u);
    CHECK(quantize_depth(DepthFormat::Z24S8, 1.0f) == 0xFFFFFFu);
    CHECK(quantize_depth(DepthFormat::Z16, 1.0f) == 0xFFFFu);
    std::uint32_t one_bits;
    const float one = 1.0f;
    std::memcpy(&one_bits, &one, 4);
    int mismatches = 0, checked = 0;
    for (std::uint32_t b = 0; b <= one_bits; b += 7919) {
        float z;
        std::memcpy(&z, &b, 4);
        mismatches += quantize_depth(DepthFormat::Z24X8, z) != static_cast<std::uint32_t>(std::nearbyint(z * 16777215.0f));
        mismatches += quantize_depth(DepthFormat::Z16, z) != static_cast<std::uint32_t>(std::nearbyint(z * 65535.0f));
        ++checked;
    }
    // Around 2^23 / (2^24 - 1), where the 24-bit path switches from rounding to truncation.
    float z = 8388608.0f / 16777215.0f;
    for (int i = 0; i < 64; ++i) z = std::nextafter(z, 0.0f);
    for (int i = 0; i < 128; ++i, z = std::nextafter(z, 1.0f))
        mismatches += quantize_depth(DepthFormat::Z24X8, z) != static_cast<std::uint32_t>(std::nearbyint(z * 16777215.0f));
    CHECK(mismatches == 0);
    CHECK(checked > 100000);
}
