// Polar decomposition A = R S (R a proper rotation, S symmetric) of a 3x3 matrix, two ways, and the interpolation of
// affine matrices built on it (Shoemake & Duff, "Matrix Animation and Polar Decomposition", Graphics Interface 1992).
//
//   polar(A)      Higham's scaled Newton iteration R_{k+1} = (g R_k + R_k^-T / g) / 2, g = (|R_k^-1|_F / |R_k|_F)^1/2
//                 (N. J. Higham, "Computing the polar decomposition", SIAM J. Sci. Stat. Comput. 7(4), 1986), stopped
//                 when the update is at rounding level or after 32 steps;
//   polar_svd(A)  from a heap-free SVD A = U D V^T by one-sided Jacobi sweeps (Hestenes 1958): R = U V^T, S = V D V^T.
// Defined results (both methods), always with A == R S up to rounding and never NaN:
//   det(A) > 0                  status ok, S positive definite;
//   det(A) < 0 (a reflection)   status not_rotation: R is the proper rotation nearest A (U diag(1, 1, -1) V^T, the
//                               smallest singular direction flipped) and S has that one eigenvalue negative;
//   rank-deficient A            status zero_length: R completes the image's frame to a proper rotation (any
//                               completion when rank <= 1), S positive semi-definite;
//   non-finite A (float)        status not_finite, R = S = identity.
// Float computes in double and rounds once; fixed (q16_16) in T with exact sums of products: columns of A must
// satisfy |column|^2 < 32768. Measured worst error (qorient_accuracy_interp; A = R K, K SPD with eigenvalues in
// [0.5, 2]): |R S - A| float 2 ULP(1), double 4 ULP(1), q16_16 6 LSB; |R - R_exact| Newton float 0.48 ULP, double
// 1.35 ULP, q16_16 2.4 LSB; SVD 0.48 ULP, 2.4 ULP, 4.9 LSB. Newton converges in <= 6 steps on these inputs.
#ifndef QORIENT_POLAR_HPP
#define QORIENT_POLAR_HPP

#include <cstddef>

#include <qorient/affine.hpp>
#include <qorient/detail/exact.hpp>
#include <qorient/detail/jacobi.hpp>
#include <qorient/mat.hpp>
#include <qorient/math.hpp>
#include <qorient/quat.hpp>
#include <qorient/scalar.hpp>
#include <qorient/slerp.hpp>
#include <qorient/status.hpp>
#include <qorient/vec.hpp>

namespace qorient {

template <typename T>
struct polar_decomposition {
  mat3<T> rotation;  // R, det +1
  mat3<T> stretch;   // S, symmetric
  status code;       // ok, not_rotation (det A < 0), zero_length (rank-deficient), not_finite
  int iterations;    // Newton steps or Jacobi sweeps used
  constexpr bool ok() const noexcept { return code == status::ok; }
};

namespace detail {

template <typename W, typename T>
constexpr mat3<W> mat3_cast(const mat3<T>& a) noexcept {
  mat3<W> r{};
  for (std::size_t i = 0; i < 9; ++i) r.m[i] = static_cast<W>(a.m[i]);
  return r;
}

template <typename T>
constexpr bool finite_mat(const mat3<T>& a) noexcept {
  for (std::size_t i = 0; i < 9; ++i)
    if (!isfinite(a.m[i])) return false;
  return true;
}

template <typename T>
constexpr T frobenius2(const mat3<T>& a) noexcept {
  return squared_norm(a.col(0)) + squared_norm(a.col(1)) + squared_norm(a.col(2));
}

// (S + S^T) / 2.
template <typename T>
constexpr mat3<T> symmetric_part(const mat3<T>& s) noexcept {
  const T half = scalar_traits<T>::from(0.5);
  mat3<T> r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r(i, j) = sp2(s(i, j), half, s(j, i), half);
  return r;
}

// A unit vector orthogonal to unit u: u x e_k for the basis axis of u's smallest |component|.
template <typename T>
constexpr vec3<T> any_orthogonal(vec3<T> u) noexcept {
  const T ax = abs(u.x), ay = abs(u.y), az = abs(u.z);
  const vec3<T> e = (ax <= ay && ax <= az) ? vec3<T>::unit_x() : (ay <= az) ? vec3<T>::unit_y() : vec3<T>::unit_z();
  return normalize(cross(u, e)).value;
}

// SVD of a 3x3 matrix by one-sided Jacobi: columns of B = A V made orthogonal; singular values sorted decreasing;
// U completed to a right-handed... orthonormal frame where rank < 3. Returns the sweeps used.
template <typename T>
struct svd3 {
  mat3<T> u, v;
  T d[3];
  int rank;
  int sweeps;
};
template <typename T>
constexpr svd3<T> svd(const mat3<T>& a) noexcept {
  vec3<T> b[3] = {a.col(0), a.col(1), a.col(2)};
  vec3<T> v[3] = {vec3<T>::unit_x(), vec3<T>::unit_y(), vec3<T>::unit_z()};
  int sweep = 0;
  for (; sweep < 20; ++sweep) {
    bool rotated = false;
    for (unsigned p = 0; p < 2; ++p) {
      for (unsigned q = p + 1; q < 3; ++q) {
        const T al = squared_norm(b[p]), be = squared_norm(b[q]), ga = dot(b[p], b[q]);
        if (jacobi_negligible(al, be, ga)) continue;
        const sin_cos<T> r = jacobi_angle(al, be, ga);
        if (r.sin == T(0)) continue;
        rotated = true;
        const vec3<T> bp = b[p], bq = b[q], vp = v[p], vq = v[q];
        b[p] = {sp2(r.cos, bp.x, -r.sin, bq.x), sp2(r.cos, bp.y, -r.sin, bq.y), sp2(r.cos, bp.z, -r.sin, bq.z)};
        b[q] = {sp2(r.sin, bp.x, r.cos, bq.x), sp2(r.sin, bp.y, r.cos, bq.y), sp2(r.sin, bp.z, r.cos, bq.z)};
        v[p] = {sp2(r.cos, vp.x, -r.sin, vq.x), sp2(r.cos, vp.y, -r.sin, vq.y), sp2(r.cos, vp.z, -r.sin, vq.z)};
        v[q] = {sp2(r.sin, vp.x, r.cos, vq.x), sp2(r.sin, vp.y, r.cos, vq.y), sp2(r.sin, vp.z, r.cos, vq.z)};
      }
    }
    if (!rotated) break;
  }
  T s[3] = {norm(b[0]), norm(b[1]), norm(b[2])};
  // Sort decreasing (three compare-swaps), columns of b and v along.
  auto swap_cols = [&](unsigned i, unsigned j) {
    const T ts = s[i];
    s[i] = s[j];
    s[j] = ts;
    const vec3<T> tb = b[i], tv = v[i];
    b[i] = b[j];
    b[j] = tb;
    v[i] = v[j];
    v[j] = tv;
  };
  if (s[0] < s[1]) swap_cols(0, 1);
  if (s[1] < s[2]) swap_cols(1, 2);
  if (s[0] < s[1]) swap_cols(0, 1);
  // Rank: singular values above the rounding floor, 8 ULP of the largest (float) or 16 LSB times max(1, largest)
  // (fixed: the sweeps round every entry, so an exactly singular input keeps a few LSB).
  T floor_v = s[0] * scalar_traits<T>::epsilon() * T(8);
  if constexpr (fixed_v<T>) floor_v = max(s[0], T(1)) * (scalar_traits<T>::epsilon() * T(16));
  int rank = 0;
  for (int i = 0; i < 3; ++i)
    if (s[i] > floor_v) ++rank;
  vec3<T> u[3] = {vec3<T>::unit_x(), vec3<T>::unit_y(), vec3<T>::unit_z()};
  for (int i = 0; i < rank; ++i) {
    const result<vec3<T>> n = normalize(b[i]);
    u[i] = n.value;
  }
  if (rank == 0) rank = 0;  // u stays the identity
  if (rank == 1) u[1] = any_orthogonal(u[0]);
  if (rank <= 2 && rank >= 1) u[2] = cross(u[0], u[1]);
  if (rank < 3)
    for (int i = rank; i < 3; ++i) s[i] = T(0);
  return {mat3<T>::from_cols(u[0], u[1], u[2]), mat3<T>::from_cols(v[0], v[1], v[2]), {s[0], s[1], s[2]}, rank,
          sweep};
}

// V diag(d) V^T.
template <typename T>
constexpr mat3<T> vdvt(const mat3<T>& v, const T (&d)[3]) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i; j < 3; ++j)
      r(i, j) = r(j, i) = sum_products(v(i, 0) * d[0], v(j, 0), v(i, 1) * d[1], v(j, 1), v(i, 2) * d[2], v(j, 2));
  return r;
}

template <typename W>
constexpr polar_decomposition<W> polar_from_svd(const mat3<W>& a) noexcept {
  svd3<W> s = svd(a);
  status code = s.rank < 3 ? status::zero_length : status::ok;
  mat3<W> u = s.u;
  if (determinant(u) * determinant(s.v) < W(0)) {
    // Make U V^T proper: flip the direction of the smallest singular value (in U; with D's sign when rank == 3).
    u(0, 2) = -u(0, 2);
    u(1, 2) = -u(1, 2);
    u(2, 2) = -u(2, 2);
    if (s.rank == 3) {
      s.d[2] = -s.d[2];
      code = status::not_rotation;
    }
  }
  return {u * transpose(s.v), vdvt(s.v, s.d), code, s.sweeps};
}

template <typename W>
constexpr polar_decomposition<W> polar_newton(const mat3<W>& a) noexcept {
  mat3<W> r = a;
  const W det0 = determinant(a);
  const W half = scalar_traits<W>::from(0.5);
  const W eps = scalar_traits<W>::epsilon();
  // Numerically singular (|det| at the rounding level of the column-norm product, Hadamard's bound): SVD method.
  const W scale = norm(a.col(0)) * norm(a.col(1)) * norm(a.col(2));
  if (!(abs(det0) > scale * (eps * W(16)))) return polar_from_svd(a);
  int k = 0;
  bool scaled = true;
  for (; k < 32; ++k) {
    const W det = determinant(r);
    if (!(det != W(0))) return polar_from_svd(a);
    const mat3<W> cof = transpose(adjugate(r));  // R^-T = cof / det
    mat3<W> inv_t{};
    if constexpr (fixed_v<W>) {
      for (std::size_t i = 0; i < 9; ++i) inv_t.m[i] = cof.m[i] / det;
    } else {
      inv_t = cof * (W(1) / det);
    }
    W g = W(1);
    if (scaled) g = sqrt(sqrt(frobenius2(inv_t) / frobenius2(r)));
    mat3<W> next{};
    W change = W(0);
    const W hg = g * half, hig = half / g;
    for (std::size_t i = 0; i < 9; ++i) {
      next.m[i] = sp2(r.m[i], hg, inv_t.m[i], hig);
      change = max(change, abs(next.m[i] - r.m[i]));
    }
    r = next;
    if (change < W(0.01)) scaled = false;  // near convergence plain Newton is quadratic (Higham 1986, sec. 3)
    if constexpr (fixed_v<W>) {
      if (change <= eps + eps) break;
    } else {
      if (change <= eps * W(4)) break;
    }
  }
  const mat3<W> s = symmetric_part(transpose(r) * a);
  if (det0 > W(0)) return {r, s, status::ok, k + 1};
  // det A < 0: r is orthogonal with det -1. R = r H, S' = H S with H = I - 2 v v^T, v the eigenvector of S's
  // smallest eigenvalue: the nearest proper rotation, A = R S' still.
  W m[3][3] = {};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) m[i][j] = s(i, j);
  W vv[3][3] = {};
  jacobi_eigen<W, 3>(m, vv);
  unsigned lo = 0;
  for (unsigned i = 1; i < 3; ++i)
    if (m[i][i] < m[lo][lo]) lo = i;
  const vec3<W> v{vv[0][lo], vv[1][lo], vv[2][lo]};
  mat3<W> h = mat3<W>::identity();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) h(i, j) = h(i, j) - W(2) * v[i] * v[j];
  return {r * h, symmetric_part(h * s), status::not_rotation, k + 1};
}

template <typename T, typename W>
constexpr polar_decomposition<T> polar_cast(const polar_decomposition<W>& p) noexcept {
  return {mat3_cast<T>(p.rotation), mat3_cast<T>(p.stretch), p.code, p.iterations};
}

}  // namespace detail

// Polar decomposition by Higham's scaled Newton iteration (see the header comment for the defined results).
// Rank-deficient input goes to the SVD method (the Newton step needs R^-1).
template <typename T>
constexpr polar_decomposition<T> polar(const mat3<T>& a) noexcept {
  using W = detail::interp_work_t<T>;
  if (!detail::finite_mat(a)) return {mat3<T>::identity(), mat3<T>::identity(), status::not_finite, 0};
  return detail::polar_cast<T>(detail::polar_newton(detail::mat3_cast<W>(a)));
}

// Polar decomposition from the 3x3 SVD (one-sided Jacobi sweeps). Same defined results as polar().
template <typename T>
constexpr polar_decomposition<T> polar_svd(const mat3<T>& a) noexcept {
  using W = detail::interp_work_t<T>;
  if (!detail::finite_mat(a)) return {mat3<T>::identity(), mat3<T>::identity(), status::not_finite, 0};
  return detail::polar_cast<T>(detail::polar_from_svd(detail::mat3_cast<W>(a)));
}

// Interpolates two affine matrices (SEED-NOTES, seven steps): translations t1, t2 and stretches S1, S2 (from
// polar()) lerped, rotations slerped as quaternions (shortest arc), M(t) = [R(t) S(t), t(t)]. End points reproduce
// M1 and M2 up to rounding; pure rotations reduce to slerp; S lerps linearly (so scale-only pairs scale linearly).
// Status: the first non-ok status of the two polar decompositions (the value is still the defined combination).
template <typename T>
constexpr result<mat4<T>> interpolate_affine(const mat4<T>& m1, const mat4<T>& m2,
                                             typename scalar_traits<T>::type t) noexcept {
  const polar_decomposition<T> p1 = polar(linear(m1)), p2 = polar(linear(m2));
  const quat<T> q = slerp(from_mat3(p1.rotation), from_mat3(p2.rotation), t);
  const T one = T(1);
  mat3<T> s{};
  for (std::size_t i = 0; i < 9; ++i) s.m[i] = detail::sp2(p1.stretch.m[i], one, t, p2.stretch.m[i] - p1.stretch.m[i]);
  const vec3<T> a = translation_of(m1), d = translation_of(m2) - a;
  const vec3<T> tr{detail::sp2(a.x, one, t, d.x), detail::sp2(a.y, one, t, d.y), detail::sp2(a.z, one, t, d.z)};
  const status code = p1.code != status::ok ? p1.code : p2.code;
  return {mat4<T>::affine(to_mat3(q) * s, tr), code};
}

}  // namespace qorient

#endif
