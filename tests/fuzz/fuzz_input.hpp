// Byte-stream decoding shared by the fuzz targets (tests/fuzz, docs/robustness.md "Fuzzing").
//
// An exhausted input reads as zeros, so every prefix of an input is itself a valid input and
// libFuzzer's mutations (truncation, insertion) keep most of the meaning of a seed.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace fixpipe::fuzz {

class Input {
public:
    Input(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}

    bool empty() const { return n_ == 0; }
    std::size_t remaining() const { return n_; }

    std::uint8_t u8() {
        if (n_ == 0) return 0;
        --n_;
        return *p_++;
    }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | (static_cast<std::uint32_t>(u16()) << 16); }
    std::uint64_t u64() { return static_cast<std::uint64_t>(u32()) | (static_cast<std::uint64_t>(u32()) << 32); }
    std::uint8_t peek() const { return n_ ? *p_ : 0; }
    bool flag() { return (u8() & 1) != 0; }

    // An integer in [lo, hi] (hi - lo < 2^32).
    std::int64_t range(std::int64_t lo, std::int64_t hi) {
        const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
        const std::uint64_t v = span <= 256 ? u8() : span <= 65536 ? u16() : u32();
        return lo + static_cast<std::int64_t>(v % span);
    }

    // One of n table entries, or (selector 0xF0 and up) a raw 32-bit value: enums of the GL calls.
    template <typename T, std::size_t N>
    T pick_or_raw(const T (&table)[N]) {
        const std::uint8_t s = u8();
        if (s >= 0xF0) return static_cast<T>(u32());
        return table[s % N];
    }
    template <typename T, std::size_t N>
    T pick(const T (&table)[N]) {
        return table[u8() % N];
    }

    // Floats: specials (NaN, +-Inf, +-1e30, 0, -0, 1, -1, 0.5, 1e-30, the smallest denormal, FLT_MAX),
    // raw bits, or a small value on a grid of 1/16 in [-8, 8).
    float f32() {
        const std::uint8_t s = u8();
        static const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                                         std::numeric_limits<float>::infinity(),
                                         -std::numeric_limits<float>::infinity(),
                                         1e30f,
                                         -1e30f,
                                         0.0f,
                                         -0.0f,
                                         1.0f,
                                         -1.0f,
                                         0.5f,
                                         1e-30f,
                                         std::numeric_limits<float>::denorm_min(),
                                         std::numeric_limits<float>::max(),
                                         -std::numeric_limits<float>::max(),
                                         2.0f,
                                         0.25f};
        if (s < 16) return specials[s];
        if (s < 24) {
            const std::uint32_t bits = u32();
            float f;
            std::memcpy(&f, &bits, sizeof f);
            return f;
        }
        return static_cast<float>(static_cast<int>(u8()) - 128) / 16.0f + static_cast<float>(s - 24) / 256.0f;
    }
    double f64() {
        const std::uint8_t s = peek();
        if (s >= 0xFD) u8();
        if (s == 0xFF) {
            const std::uint64_t bits = u64();
            double d;
            std::memcpy(&d, &bits, sizeof d);
            return d;
        }
        if (s == 0xFE) return std::numeric_limits<double>::max();
        if (s == 0xFD) return 1e300;
        return static_cast<double>(f32());  // the selector is a float's
    }
    // A unit-range colour-like value, mostly in [0, 1], sometimes special.
    float unit() {
        const std::uint8_t s = u8();
        if (s >= 0xF8) return f32();
        return static_cast<float>(s) / 247.0f;
    }

    // Integers: mostly small, sometimes negative or at the ends of the int range.
    std::int32_t i32() {
        const std::uint8_t s = u8();
        static const std::int32_t specials[] = {-1,      -2,      std::numeric_limits<std::int32_t>::min(),
                                                std::numeric_limits<std::int32_t>::max(),
                                                1 << 30, 1 << 16, 16384, 16385, 65535, -65536, 1 << 24, 4096};
        if (s < 12) return specials[s];
        if (s < 20) return static_cast<std::int32_t>(u32());
        return static_cast<std::int32_t>(s) - 20;  // 0 .. 235
    }

private:
    const std::uint8_t* p_;
    std::size_t n_;
};

}  // namespace fixpipe::fuzz
