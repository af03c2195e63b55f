// PNG output (stb_image_write), written atomically: the image goes to a temporary file in the same
// folder, which is renamed over the destination only once it is complete. On any error the
// temporary file is removed and the destination is left as it was. GL-free.
#pragma once

#include <fixpipe/heightplot.hpp>

#include <string>

namespace fixpipe::heightplot {

// Writes the RGB channels of image (the alpha channel is dropped, so the background is opaque as in
// the book's figures), or all four with keep_alpha. Throws std::runtime_error with a message naming the file.
void write_png_atomically(const Image &image, const std::string &path, bool keep_alpha = false);

} // namespace fixpipe::heightplot
