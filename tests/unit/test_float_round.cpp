// pipeline/float_round.hpp: the inline floor and round equal the library functions bit for bit.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

#include "pipeline/float_round.hpp"

TEST_CASE("float rounding: floor_float equals std::floor for every 97th float and the edge cases") {
    int wrong = 0;
    auto check = [&](float x) {
        const float a = fixpipe::floor_float(x), b = std::floor(x);
        const bool same = std::isnan(b) ? std::isnan(a) : std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
        wrong += !same;
    };
    for (std::uint64_t bits = 0; bits <= 0xFFFFFFFFu; bits += 97) check(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
    for (float x : {0.0f, -0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 8388607.5f, -8388607.5f, 8388608.0f, -8388609.0f,
                    2147483648.0f, -2147483904.0f, std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::denorm_min(),
                    -std::numeric_limits<float>::denorm_min(), std::nextafter(1.0f, 0.0f), std::nextafter(-1.0f, 0.0f)})
        check(x);
    CHECK(wrong == 0);
}

TEST_CASE("float rounding: round_to_int64 equals nearbyint (half to even) on the snapping range") {
    int wrong = 0;
    // Window coordinates times 256 as the rasterizer snaps them: every 61st float below 2^31.
    for (std::uint32_t bits = 0; bits < 0x4F000000u; bits += 61) {
        const float x = std::bit_cast<float>(bits);
        wrong += fixpipe::round_to_int64(x) != static_cast<std::int64_t>(std::nearbyint(x));
        wrong += fixpipe::round_to_int64(-x) != static_cast<std::int64_t>(std::nearbyint(-x));
    }
    CHECK(fixpipe::round_to_int64(2.5f) == 2);
    CHECK(fixpipe::round_to_int64(3.5f) == 4);
    CHECK(fixpipe::round_to_int64(-2.5f) == -2);
    CHECK(wrong == 0);
}
