// Cyclic Jacobi eigenvalue sweeps for small symmetric matrices (N = 3, 4), heap-free, generic over float, double
// and fixed point (Golub & Van Loan, "Matrix Computations", 4th ed., section 8.5). Each rotation angle comes from
// atan2 (no tan/sqrt formula that would overflow a fixed format), its half-angle sine and cosine from sincos.
#ifndef QORIENT_DETAIL_JACOBI_HPP
#define QORIENT_DETAIL_JACOBI_HPP

#include <qorient/detail/exact.hpp>
#include <qorient/math.hpp>
#include <qorient/scalar.hpp>

namespace qorient {
namespace detail {

// sincos(z) for |z| <= pi/4 (float, double): half_sincos's results without its large-angle path; out of line on
// ARMv6-M, beside the angle's atan2 rather than above it.
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr sin_cos<T> jacobi_sincos(T z) noexcept {
  return sincos_bounded(z);
}
// The rotation (c, s) that zeroes a[p][q] of a symmetric 2x2 block: tan(2 z) = 2 a_pq / (a_qq - a_pp), |2 z| <= pi/2.
// (Rutishauser's t = tan z = sign(r) / (|r| + sqrt(r^2 + 1)) was measured no better in double: |RS - A| of the
// SVD polar 17 ULP(1) against 10 with this one.)
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr sin_cos<T> jacobi_angle(T app, T aqq, T apq) noexcept {
  const T half = scalar_traits<T>::from(0.5);
  const T d = sp2(aqq, half, -app, half);
  const angle_t<T> two_z = d < T(0) ? atan2(-apq, -d) : atan2(apq, d);
  if constexpr (fixed_v<T>) {
    return half_sincos<T>(two_z);
  } else {
    return jacobi_sincos(two_z * T(0.5));
  }
}

// True when a[p][q] no longer matters: (fixed) within 1 LSB of zero, (float) below eps * sqrt(|a_pp a_qq|)
// (relative accuracy of the small eigenvalues, Demmel & Veselic 1992). The float test is out of line on ARMv6-M
// (its soft-float products would sit in jacobi_rotate's frame, above the angle's atan2).
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr bool jacobi_negligible_float(T app, T aqq, T apq) noexcept {
  const T e = scalar_traits<T>::epsilon();
  return apq * apq <= e * e * abs(app * aqq) && abs(apq) <= e * (abs(app) + abs(aqq));
}
template <typename T>
constexpr bool jacobi_negligible(T app, T aqq, T apq) noexcept {
  if (apq == T(0)) return true;
  if constexpr (fixed_v<T>) {
    return abs(apq) <= scalar_traits<T>::epsilon();
  } else {
    return jacobi_negligible_float(app, aqq, apq);
  }
}

// One rotation of jacobi_eigen: zeroes a[p][q] (a J), accumulating J into v; false when a[p][q] was negligible.
// Its steps are out of line on ARMv6-M (Cortex-M0/M0+), where their 64-bit temporaries would otherwise share one
// stack frame under the angle's atan2 (docs/firmware.md); the compiler's choice elsewhere.

// (x, y) <- (c x - s y, s x + c y), each an exact two-term sum rounded once.
template <typename T>
QORIENT_DETAIL_INLINE constexpr void rotate_pair(T& x, T& y, const sin_cos<T>& r) noexcept {
  const T a = x, b = y;
  x = sp2(r.cos, a, -r.sin, b);
  y = sp2(r.sin, a, r.cos, b);
}
// Row k of A J (k not p, q) and its mirror entries a[p][k], a[q][k].
template <typename T, unsigned N>
QORIENT_DETAIL_M0_NOINLINE constexpr void jacobi_off(T (&a)[N][N], unsigned k, unsigned p, unsigned q,
                                                     const sin_cos<T>& r) noexcept {
  rotate_pair(a[k][p], a[k][q], r);
  a[p][k] = a[k][p];
  a[q][k] = a[k][q];
}
// Row k of V J.
template <typename T, unsigned N>
QORIENT_DETAIL_M0_NOINLINE constexpr void jacobi_vec(T (&v)[N][N], unsigned k, unsigned p, unsigned q,
                                                     const sin_cos<T>& r) noexcept {
  rotate_pair(v[k][p], v[k][q], r);
}
// The 2x2 block (p, q) of J^T A J, each entry one exact sum (c^2 app - 2cs apq + s^2 aqq ...); a[p][q] zeroed.
template <typename T, unsigned N>
QORIENT_DETAIL_M0_NOINLINE constexpr void jacobi_block(T (&a)[N][N], unsigned p, unsigned q,
                                                       const sin_cos<T>& r) noexcept {
  const T app = a[p][p], aqq = a[q][q], apq = a[p][q];
  const T c = r.cos, s = r.sin;
  const T cc = c * c, ss = s * s, cs = c * s;
  a[p][p] = sp3(cc, app, -cs, apq + apq, ss, aqq);
  a[q][q] = sp3(ss, app, cs, apq + apq, cc, aqq);
  a[p][q] = a[q][p] = T(0);
}
// a J and v J for the rotation J = (c, s) in the plane (p, q), with a[p][q] zeroed.
template <typename T, unsigned N>
QORIENT_DETAIL_M0_NOINLINE constexpr void jacobi_apply(T (&a)[N][N], T (&v)[N][N], unsigned p, unsigned q,
                                                       const sin_cos<T>& r) noexcept {
  for (unsigned k = 0; k < N; ++k)  // A J (columns p, q)
    if (k != p && k != q) jacobi_off(a, k, p, q, r);
  jacobi_block(a, p, q, r);
  for (unsigned k = 0; k < N; ++k) jacobi_vec(v, k, p, q, r);
}
template <typename T, unsigned N>
QORIENT_DETAIL_M0_NOINLINE constexpr bool jacobi_rotate(T (&a)[N][N], T (&v)[N][N], unsigned p, unsigned q) noexcept {
  if (jacobi_negligible(a[p][p], a[q][q], a[p][q])) {
    a[p][q] = a[q][p] = T(0);
    return false;
  }
  const sin_cos<T> r = jacobi_angle(a[p][p], a[q][q], a[p][q]);
  if (r.sin == T(0)) {
    a[p][q] = a[q][p] = T(0);
    return false;
  }
  jacobi_apply(a, v, p, q, r);
  return true;
}

// Diagonalises the symmetric a in place (eigenvalues on the diagonal, unsorted) and writes the eigenvectors as the
// columns of v (orthonormal to rounding). At most max_sweeps cyclic sweeps; returns the sweeps used.
// Fixed: every update is an exact two-term sum rounded once; the caller keeps entries (and eigenvalues) in range.
template <typename T, unsigned N>
constexpr int jacobi_eigen(T (&a)[N][N], T (&v)[N][N], int max_sweeps = 16) noexcept {
  for (unsigned i = 0; i < N; ++i)
    for (unsigned j = 0; j < N; ++j) v[i][j] = i == j ? T(1) : T(0);
  int sweep = 0;
  for (; sweep < max_sweeps; ++sweep) {
    bool rotated = false;
    for (unsigned p = 0; p + 1 < N; ++p)
      for (unsigned q = p + 1; q < N; ++q)
        if (jacobi_rotate(a, v, p, q)) rotated = true;
    if (!rotated) break;
  }
  return sweep;
}

}  // namespace detail
}  // namespace qorient

#endif
