// RGBA8 images for the cross-check: PNG reading (stb_image) and writing (stb_image_write).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fpcmp {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba; // width * height * 4 bytes, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::uint8_t *at(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const std::uint8_t *at(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

// Reads any PNG stb_image understands, converted to RGBA8. On failure returns false and sets error
// to a message naming the file.
bool load_png(const std::string &path, Image &out, std::string &error);

// Writes an RGBA PNG to a temporary name in the same directory and renames it into place.
bool write_png(const std::string &path, const Image &image, std::string &error);

// The bytes of a file (for inlining PNGs into HTML); false if unreadable.
bool read_file(const std::string &path, std::string &bytes);

std::string base64(const std::string &bytes);

} // namespace fpcmp
