#include "framebuffer/clear.hpp"

#include <algorithm>
#include <cstring>

namespace fixpipe {

void clear_color(ColorBuffer& cb, const ClearRegion& r, const std::array<float, 4>& value,
                 const std::array<bool, 4>& mask) {
    if (!cb.pixels || r.x0 >= r.x1 || r.y0 >= r.y1) return;
    std::uint8_t pixel[4] = {0, 0, 0, 0};
    bool all = true;
    for (int c = 0; c < 4; ++c) {
        if (cb.offset[c] < 0) continue;
        pixel[cb.offset[c]] = float_to_ubyte(value[c]);
        all = all && mask[c];
    }
    const int bpp = cb.bytes_per_pixel;
    for (int row = r.y0; row < r.y1; ++row) {
        std::uint8_t* p = cb.address(r.x0, row);
        if (all) {
            for (int x = r.x0; x < r.x1; ++x, p += bpp) std::memcpy(p, pixel, bpp);
        } else {
            for (int x = r.x0; x < r.x1; ++x, p += bpp)
                for (int c = 0; c < 4; ++c)
                    if (cb.offset[c] >= 0 && mask[c]) p[cb.offset[c]] = pixel[cb.offset[c]];
        }
    }
}

void clear_depth(DepthBuffer& db, const ClearRegion& r, double value) {
    if (db.format == DepthFormat::None || r.x0 >= r.x1 || r.y0 >= r.y1) return;
    const std::uint32_t z = quantize_depth_clear(db.format, value);
    for (int row = r.y0; row < r.y1; ++row)
        for (int x = r.x0; x < r.x1; ++x) db.set(x, row, z);
}

}  // namespace fixpipe
