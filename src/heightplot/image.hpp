// An 8-bit RGBA image, rows stored top to bottom (the PNG order). GL-free.
#pragma once

#include <cstdint>
#include <vector>

namespace heightplot {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4 bytes, row 0 is the top row
};

} // namespace heightplot
