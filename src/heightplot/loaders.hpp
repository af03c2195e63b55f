// --data FILE: height matrices from files. GL-free.
//
//   text   CSV (,), semicolon, TSV or whitespace-separated numbers, one row of the matrix per line;
//          '#' comment lines and blank lines are skipped; "nan" marks a hole. Line 1 is y = ymin.
//   PGM    P2 (text) and P5 (binary), maxval up to 65535 (16-bit big-endian); z = value / maxval.
//          The top row of the image is y = ymax (the picture seen from above).
//   PNG    grey (or grey + alpha, alpha ignored), 8 or 16 bits; z = value / (2^bits - 1); top = ymax.
//   NPY    NumPy .npy version 1-3, 2-D, float32/float64/(u)int8..64, either byte order, C or
//          Fortran order; shape (ny, nx), a[0] is y = ymin.
// The format is recognised from the file's first bytes, not its name. Errors are std::runtime_error
// with "FILE:LINE:COLUMN: what" (text formats) or "FILE: what"; sizes are checked against the
// limits of Dataset before anything is allocated.
#pragma once

#include <fixpipe/heightplot.hpp>

#include <string>

namespace fixpipe::heightplot {

enum class NanPolicy { skip, error };

struct Domain {
    double xmin = -1, xmax = 1, ymin = -1, ymax = 1;
};

Dataset load_data(const std::string &path, const Domain &domain, NanPolicy nan);

// Grey 8- or 16-bit PNG (or PGM) as an 8-bit luminance texture for --texture FILE (16-bit values are
// rounded to 8 bits). Sides must be powers of two, at most 4096.
LuminanceTexture load_texture(const std::string &path);

} // namespace fixpipe::heightplot
