// mat3<T>: a 3x3 matrix for column vectors, v' = M v; products compose right to left (A * B applies B first).
// Storage: column-major, m[3 * col + row] (the layout of Eigen's default, GLM and OpenGL); read and write elements
// with m(row, col). Fixed point: every entry of a product is one exact 64-bit sum rounded once (<= 0.5 LSB) and
// saturates to the format's range; rotation matrices (|entries| <= 1) never saturate in q2_30 / q2_14 / q16_16.
#ifndef QORIENT_MAT_HPP
#define QORIENT_MAT_HPP

#include <cstddef>

#include <qorient/detail/exact.hpp>
#include <qorient/math.hpp>
#include <qorient/scalar.hpp>
#include <qorient/status.hpp>
#include <qorient/vec.hpp>

namespace qorient {

template <typename T>
struct mat3 {
  T m[9];  // column-major: m[3 * col + row]

  constexpr T& operator()(std::size_t row, std::size_t col) noexcept { return m[3 * col + row]; }
  constexpr T operator()(std::size_t row, std::size_t col) const noexcept { return m[3 * col + row]; }

  constexpr vec3<T> col(std::size_t c) const noexcept { return {m[3 * c], m[3 * c + 1], m[3 * c + 2]}; }
  constexpr vec3<T> row(std::size_t r) const noexcept { return {m[r], m[3 + r], m[6 + r]}; }

  // Elements listed row by row, as a matrix is written on paper.
  static constexpr mat3 from_rows(T m00, T m01, T m02, T m10, T m11, T m12, T m20, T m21, T m22) noexcept {
    return {{m00, m10, m20, m01, m11, m21, m02, m12, m22}};
  }
  static constexpr mat3 from_cols(vec3<T> c0, vec3<T> c1, vec3<T> c2) noexcept {
    return {{c0.x, c0.y, c0.z, c1.x, c1.y, c1.z, c2.x, c2.y, c2.z}};
  }
  static constexpr mat3 identity() noexcept {
    return {{T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)}};
  }

  friend constexpr mat3 operator+(const mat3& a, const mat3& b) noexcept {
    mat3 r{};
    for (std::size_t i = 0; i < 9; ++i) r.m[i] = a.m[i] + b.m[i];
    return r;
  }
  friend constexpr mat3 operator-(const mat3& a, const mat3& b) noexcept {
    mat3 r{};
    for (std::size_t i = 0; i < 9; ++i) r.m[i] = a.m[i] - b.m[i];
    return r;
  }
  friend constexpr mat3 operator*(const mat3& a, T s) noexcept {
    mat3 r{};
    for (std::size_t i = 0; i < 9; ++i) r.m[i] = a.m[i] * s;
    return r;
  }
  friend constexpr mat3 operator*(T s, const mat3& a) noexcept { return a * s; }

  // M v.
  friend constexpr vec3<T> operator*(const mat3& a, vec3<T> v) noexcept {
    return {detail::sp3(a.m[0], v.x, a.m[3], v.y, a.m[6], v.z), detail::sp3(a.m[1], v.x, a.m[4], v.y, a.m[7], v.z),
            detail::sp3(a.m[2], v.x, a.m[5], v.y, a.m[8], v.z)};
  }
  // A B: apply B, then A. Measured per entry for rotations: float 1.1e-7, double 1.9e-16, fixed 0.5 LSB.
  friend constexpr mat3 operator*(const mat3& a, const mat3& b) noexcept {
    mat3 r{};
    for (std::size_t c = 0; c < 3; ++c) {
      const T b0 = b.m[3 * c], b1 = b.m[3 * c + 1], b2 = b.m[3 * c + 2];
      for (std::size_t i = 0; i < 3; ++i) r.m[3 * c + i] = detail::sp3(a.m[i], b0, a.m[3 + i], b1, a.m[6 + i], b2);
    }
    return r;
  }
  friend constexpr bool operator==(const mat3& a, const mat3& b) noexcept {
    for (std::size_t i = 0; i < 9; ++i)
      if (!(a.m[i] == b.m[i])) return false;
    return true;
  }
  friend constexpr bool operator!=(const mat3& a, const mat3& b) noexcept { return !(a == b); }
};

using mat3f = mat3<float>;
using mat3d = mat3<double>;
using mat3_q30 = mat3<q2_30>;
using mat3_q14 = mat3<q2_14>;
using mat3_q16 = mat3<q16_16>;

// The transpose (exact); for a rotation it is the inverse.
template <typename T>
constexpr mat3<T> transpose(const mat3<T>& a) noexcept {
  return {{a.m[0], a.m[3], a.m[6], a.m[1], a.m[4], a.m[7], a.m[2], a.m[5], a.m[8]}};
}

// m00 + m11 + m22 (fixed: saturating sums).
template <typename T>
constexpr T trace(const mat3<T>& a) noexcept {
  return a.m[0] + a.m[4] + a.m[8];
}

// det = c0 . (c1 x c2). Fixed: the cofactors and the final dot are each rounded once (<= 2 LSB for entries <= 1);
// saturates when |det| leaves the format (q2_30: |det| >= 2).
template <typename T>
constexpr T determinant(const mat3<T>& a) noexcept {
  return dot(a.col(0), cross(a.col(1), a.col(2)));
}

// True when M^T M == I within tol per entry and det > 0 (so M is a proper rotation to that tolerance).
// tol is absolute; 8 * epsilon is right for matrices made by to_mat3 in every supported type.
template <typename T>
constexpr bool is_rotation(const mat3<T>& a, T tol) noexcept {
  const vec3<T> c[3] = {a.col(0), a.col(1), a.col(2)};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i; j < 3; ++j) {
      const T d = dot(c[i], c[j]) - (i == j ? T(1) : T(0));
      if (!(abs(d) <= tol)) return false;  // also rejects NaN
    }
  }
  return determinant(a) > T(0);
}

// The rotation nearest a matrix that drifted from one (accumulated products, integrated gyro updates).
// Symmetric Gram-Schmidt as in the DCM renormalisation of Premerlani and Bizard, "Direction Cosine Matrix IMU:
// Theory" (2009): the orthogonality error e = c0.c1 is split evenly between c0 and c1, c2 = c0 x c1,
// columns normalised; repeated until |e| <= epsilon (at most 4 passes; one pass squares e). For a drift of d per
// entry the result is within ~d of the polar factor (exactly it when the drift is symmetric in c0, c1).
// Status not_rotation (value: identity) when a column is zero, c0 and c1 are parallel, or the input is not finite;
// a matrix with det < 0 is a reflection and is also rejected (not_rotation). Asserted: a rotation drifted by up to
// 1e-3 per entry comes back within 4e-3 of it and is_rotation to 16 units (tests/lib/mat_test.cpp).
namespace detail {
// The steps of orthonormalize: out of line on ARMv6-M, where the inlined normalisations would otherwise share one
// large stack frame (docs/firmware.md, stack); the compiler's choice elsewhere (the same operations either way).
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr result<vec3<T>> ortho_unit(const vec3<T>& v) noexcept {
  return normalize(v);
}
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr bool ortho_positive(const mat3<T>& a) noexcept {
  return determinant(a) > T(0);
}
// One symmetric Gram-Schmidt pass on the unit n0, n1; false when they are orthogonal to epsilon already.
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr bool ortho_pass(result<vec3<T>>& n0, result<vec3<T>>& n1) noexcept {
  const T he = dot(n0.value, n1.value) * scalar_traits<T>::from(0.5);
  if (abs(he) <= scalar_traits<T>::epsilon()) return false;
  const vec3<T> c0 = n0.value - n1.value * he;
  const vec3<T> c1 = n1.value - n0.value * he;
  n0 = ortho_unit(c0);
  n1 = ortho_unit(c1);
  return true;
}
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr result<vec3<T>> ortho_third(const vec3<T>& c0, const vec3<T>& c1) noexcept {
  return normalize(cross(c0, c1));
}
}  // namespace detail

template <typename T>
constexpr result<mat3<T>> orthonormalize(const mat3<T>& a) noexcept {
  const result<mat3<T>> fail{mat3<T>::identity(), status::not_rotation};
  if (!detail::ortho_positive(a)) return fail;
  result<vec3<T>> n0 = detail::ortho_unit(a.col(0));
  result<vec3<T>> n1 = detail::ortho_unit(a.col(1));
  for (int pass = 0; pass < 4 && n0.ok() && n1.ok(); ++pass)
    if (!detail::ortho_pass(n0, n1)) break;
  if (!n0.ok() || !n1.ok()) return fail;
  const vec3<T> c0 = n0.value, c1 = n1.value;
  const result<vec3<T>> n2 = detail::ortho_third(c0, c1);
  if (!n2.ok()) return fail;
  return {mat3<T>::from_cols(c0, c1, n2.value), status::ok};
}

}  // namespace qorient

#endif
