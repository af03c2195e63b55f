// 4x4 matrices as GL stores them: column-major, m[col*4 + row].
//
// The arithmetic order of every operation here is fixed on purpose: Mesa computes its matrices in
// single precision in a particular order, and the cross-check against Mesa's images is only
// bit-exact when the products and sums are rounded the same way. (GLM's operators group the sums
// differently, so GLM types are used for storage elsewhere but not for these products.)
#pragma once

#include <array>

namespace fixpipe {

struct Matrix {
    std::array<float, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

    float& at(int row, int col) { return m[col * 4 + row]; }
    float at(int row, int col) const { return m[col * 4 + row]; }
    static Matrix identity() { return Matrix{}; }
    bool operator==(const Matrix&) const = default;
};

// a * b, each element summed left to right: ((a_i0*b_0j + a_i1*b_1j) + a_i2*b_2j) + a_i3*b_3j.
Matrix multiply(const Matrix& a, const Matrix& b);
Matrix transpose(const Matrix& a);
// General inverse; returns false (and leaves out untouched) when the matrix is singular.
bool invert(const Matrix& a, Matrix& out);

// In-place updates of the current matrix, as glTranslate and glScale define them (M = M * T).
void translate(Matrix& m, float x, float y, float z);
void scale(Matrix& m, float x, float y, float z);

// The matrices glRotate, glFrustum and glOrtho multiply onto the current matrix.
Matrix rotation(float angle_degrees, float x, float y, float z);
Matrix frustum(float left, float right, float bottom, float top, float near_val, float far_val);
Matrix ortho(float left, float right, float bottom, float top, float near_val, float far_val);

}  // namespace fixpipe
