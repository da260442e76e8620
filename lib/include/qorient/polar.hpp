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

// The stages of the decompositions: out of line on ARMv6-M (Cortex-M0/M0+), so that the 64-bit temporaries of each
// step do not pile up in one stack frame there, and results are written in place rather than returned through
// copies (the stack promise of docs/firmware.md); the compiler's choice elsewhere. The same operations either way.

// One Jacobi rotation of the column pair (bp, bq) making them orthogonal, applied to (vp, vq) too; false when the
// pair is already orthogonal to rounding.
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr void svd_gram(const vec3<T>& bp, const vec3<T>& bq, T (&g)[3]) noexcept {
  g[0] = squared_norm(bp);
  g[1] = squared_norm(bq);
  g[2] = dot(bp, bq);
}
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr void svd_apply(vec3<T>& bp, vec3<T>& bq, vec3<T>& vp, vec3<T>& vq,
                                                    const sin_cos<T>& r) noexcept {
  const vec3<T> p = bp, q = bq, u = vp, w = vq;
  bp = {sp2(r.cos, p.x, -r.sin, q.x), sp2(r.cos, p.y, -r.sin, q.y), sp2(r.cos, p.z, -r.sin, q.z)};
  bq = {sp2(r.sin, p.x, r.cos, q.x), sp2(r.sin, p.y, r.cos, q.y), sp2(r.sin, p.z, r.cos, q.z)};
  vp = {sp2(r.cos, u.x, -r.sin, w.x), sp2(r.cos, u.y, -r.sin, w.y), sp2(r.cos, u.z, -r.sin, w.z)};
  vq = {sp2(r.sin, u.x, r.cos, w.x), sp2(r.sin, u.y, r.cos, w.y), sp2(r.sin, u.z, r.cos, w.z)};
}
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr bool svd_rotate(vec3<T>& bp, vec3<T>& bq, vec3<T>& vp, vec3<T>& vq) noexcept {
  T g[3] = {};
  svd_gram(bp, bq, g);
  if (jacobi_negligible(g[0], g[1], g[2])) return false;
  const sin_cos<T> r = jacobi_angle(g[0], g[1], g[2]);
  if (r.sin == T(0)) return false;
  svd_apply(bp, bq, vp, vq, r);
  return true;
}

// SVD of a 3x3 matrix by one-sided Jacobi: columns of B = A V made orthogonal; singular values sorted decreasing;
// U completed to a right-handed... orthonormal frame where rank < 3. In place: A in u on entry; U in u and V in v on
// return, the singular values in d.
struct svd_info {
  int rank;
  int sweeps;
};
template <typename T>
constexpr svd_info svd_finish(vec3<T> (&b)[3], vec3<T> (&w)[3], int sweep, mat3<T>& u, mat3<T>& v,
                              T (&d)[3]) noexcept;
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr svd_info svd(mat3<T>& u, mat3<T>& v, T (&d)[3]) noexcept {
  vec3<T> b[3] = {u.col(0), u.col(1), u.col(2)};
  vec3<T> w[3] = {vec3<T>::unit_x(), vec3<T>::unit_y(), vec3<T>::unit_z()};
  int sweep = 0;
  for (; sweep < 20; ++sweep) {
    bool rotated = false;
    for (unsigned p = 0; p < 2; ++p) {
      for (unsigned q = p + 1; q < 3; ++q) {
        if (svd_rotate(b[p], b[q], w[p], w[q])) rotated = true;
      }
    }
    if (!rotated) break;
  }
  return svd_finish(b, w, sweep, u, v, d);
}
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr T column_norm(const vec3<T>& x) noexcept {
  return norm(x);
}
// The first `rank` columns normalised, the others completing a right-handed orthonormal frame (identity: rank 0).
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr void complete_frame(vec3<T> (&b)[3], int rank) noexcept {
  for (int i = 0; i < 3; ++i) b[i] = i < rank ? normalize(b[i]).value : vec3<T>{};
  if (rank == 0) b[0] = vec3<T>::unit_x(), b[1] = vec3<T>::unit_y(), b[2] = vec3<T>::unit_z();
  if (rank == 1) b[1] = any_orthogonal(b[0]);
  if (rank <= 2 && rank >= 1) b[2] = cross(b[0], b[1]);
}
// The end of svd: singular values sorted, rank, U = the normalised columns of B completed to a proper frame.
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr svd_info svd_finish(vec3<T> (&b)[3], vec3<T> (&w)[3], int sweep, mat3<T>& u,
                                                         mat3<T>& v, T (&d)[3]) noexcept {
  T* s = d;
  for (int i = 0; i < 3; ++i) s[i] = column_norm(b[i]);
  // Sort decreasing (three compare-swaps), columns of b and w along.
  auto swap_cols = [&](unsigned i, unsigned j) {
    const T ts = s[i];
    s[i] = s[j];
    s[j] = ts;
    const vec3<T> tb = b[i], tv = w[i];
    b[i] = b[j];
    b[j] = tb;
    w[i] = w[j];
    w[j] = tv;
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
  complete_frame(b, rank);
  if (rank < 3)
    for (int i = rank; i < 3; ++i) s[i] = T(0);
  u = mat3<T>::from_cols(b[0], b[1], b[2]);
  v = mat3<T>::from_cols(w[0], w[1], w[2]);
  return {rank, sweep};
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

struct polar_info {
  status code;
  int iterations;
};

// R = U V^T, S = V D V^T from U (in r) and V (in s).
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr void polar_from_uv(mat3<W>& r, mat3<W>& s, const W (&d)[3]) noexcept {
  const mat3<W> rot = r * transpose(s);
  s = vdvt(s, d);
  r = rot;
}

// The SVD method in place: A in s on entry; R in r, S in s on return.
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr polar_info polar_from_svd(mat3<W>& r, mat3<W>& s) noexcept {
  r = s;
  W d[3] = {};
  const svd_info si = svd(r, s, d);
  status code = si.rank < 3 ? status::zero_length : status::ok;
  if (determinant(r) * determinant(s) < W(0)) {
    // Make U V^T proper: flip the direction of the smallest singular value (in U; with D's sign when rank == 3).
    r(0, 2) = -r(0, 2);
    r(1, 2) = -r(1, 2);
    r(2, 2) = -r(2, 2);
    if (si.rank == 3) {
      d[2] = -d[2];
      code = status::not_rotation;
    }
  }
  polar_from_uv(r, s, d);
  return {code, si.sweeps};
}

// One scaled Newton step R <- (g R + R^-T / g) / 2 in place; false (R unchanged) when R is singular. *change: the
// largest |update| of an entry.
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr bool newton_step(mat3<W>& r, bool scaled, W* change) noexcept {
  const W det = determinant(r);
  if (!(det != W(0))) return false;
  mat3<W> inv_t = transpose(adjugate(r));  // R^-T = cof / det
  if constexpr (fixed_v<W>) {
    for (std::size_t i = 0; i < 9; ++i) inv_t.m[i] = inv_t.m[i] / det;
  } else {
    inv_t = inv_t * (W(1) / det);
  }
  W g = W(1);
  if (scaled) g = sqrt(sqrt(frobenius2(inv_t) / frobenius2(r)));
  const W half = scalar_traits<W>::from(0.5);
  const W hg = g * half, hig = half / g;
  W c = W(0);
  for (std::size_t i = 0; i < 9; ++i) {
    const W next = sp2(r.m[i], hg, inv_t.m[i], hig);
    c = max(c, abs(next - r.m[i]));
    r.m[i] = next;
  }
  *change = c;
  return true;
}

// S = sym(R^T A) in place (A in s).
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr void polar_stretch(const mat3<W>& r, mat3<W>& s) noexcept {
  s = symmetric_part(transpose(r) * s);
}

// det A < 0: R is orthogonal with det -1. R = R H, S' = H S with H = I - 2 v v^T, v the eigenvector of S's smallest
// eigenvalue: the nearest proper rotation, A = R S' still.
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr vec3<W> smallest_eigenvector(const mat3<W>& s) noexcept {
  W m[3][3] = {};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) m[i][j] = s(i, j);
  W vv[3][3] = {};
  jacobi_eigen<W, 3>(m, vv);
  unsigned lo = 0;
  for (unsigned i = 1; i < 3; ++i)
    if (m[i][i] < m[lo][lo]) lo = i;
  return {vv[0][lo], vv[1][lo], vv[2][lo]};
}
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr void householder_apply(mat3<W>& r, mat3<W>& s, const vec3<W>& v) noexcept {
  mat3<W> h = mat3<W>::identity();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) h(i, j) = h(i, j) - W(2) * v[i] * v[j];
  r = r * h;
  s = symmetric_part(h * s);
}
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr void polar_reflect(mat3<W>& r, mat3<W>& s) noexcept {
  householder_apply(r, s, smallest_eigenvector(s));
}

// Higham's scaled Newton iteration in place (A in s on entry; R in r, S in s on return); iterations 0 (r
// unspecified, s still A) when A is numerically singular or an iterate turns singular: the caller then takes the
// SVD method.
// det A, or 0 when A is numerically singular (|det| at the rounding level of the column-norm product, Hadamard's
// bound).
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr W regular_determinant(const mat3<W>& a) noexcept {
  const W det = determinant(a);
  const W scale = norm(a.col(0)) * norm(a.col(1)) * norm(a.col(2));
  return abs(det) > scale * (scalar_traits<W>::epsilon() * W(16)) ? det : W(0);
}
template <typename W>
QORIENT_DETAIL_M0_NOINLINE constexpr polar_info polar_newton(mat3<W>& r, mat3<W>& s) noexcept {
  const W det0 = regular_determinant(s);
  const W eps = scalar_traits<W>::epsilon();
  if (!(det0 != W(0))) return {status::ok, 0};  // numerically singular: the SVD method
  r = s;
  int k = 0;
  bool scaled = true;
  for (; k < 32; ++k) {
    W change = W(0);
    if (!newton_step(r, scaled, &change)) return {status::ok, 0};
    if (change < W(0.01)) scaled = false;  // near convergence plain Newton is quadratic (Higham 1986, sec. 3)
    if constexpr (fixed_v<W>) {
      if (change <= eps + eps) break;
    } else {
      if (change <= eps * W(4)) break;
    }
  }
  polar_stretch(r, s);
  if (det0 > W(0)) return {status::ok, k + 1};
  polar_reflect(r, s);
  return {status::not_rotation, k + 1};
}

// Either method in place, in T (A in s on entry; R in r, S in s on return); float computes in double.
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr polar_info polar_run(mat3<T>& r, mat3<T>& s, bool newton) noexcept {
  using W = interp_work_t<T>;
  if (!finite_mat(s)) {
    r = mat3<T>::identity();
    s = mat3<T>::identity();
    return {status::not_finite, 0};
  }
  if constexpr (std::is_same<W, T>::value) {
    polar_info i{status::ok, 0};
    if (newton) i = polar_newton(r, s);
    if (i.iterations == 0) i = polar_from_svd(r, s);
    return i;
  } else {
    mat3<W> rw{}, sw = mat3_cast<W>(s);
    polar_info i{status::ok, 0};
    if (newton) i = polar_newton(rw, sw);
    if (i.iterations == 0) i = polar_from_svd(rw, sw);
    r = mat3_cast<T>(rw);
    s = mat3_cast<T>(sw);
    return i;
  }
}

// The rotation of the polar decomposition of m's linear part as a quaternion (into q) and its stretch (into s).
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr status polar_parts(const mat4<T>& m, quat<T>& q, mat3<T>& s) noexcept {
  mat3<T> r{};
  s = linear(m);
  const status c = polar_run(r, s, true).code;
  q = from_mat3(r);
  return c;
}

template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr void slerp_into(quat<T>& q1, const quat<T>& q2, T t) noexcept {
  q1 = slerp(q1, q2, t);
}

// M(t) = [R(t) S(t), t(t)] from the slerped rotation q and the lerped stretches and translations, into out.
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr void affine_blend(const quat<T>& q, mat3<T>& s1, const mat3<T>& s2,
                                                       const mat4<T>& m1, const mat4<T>& m2, T t,
                                                       mat4<T>& out) noexcept {
  const T one = T(1);
  for (std::size_t i = 0; i < 9; ++i) s1.m[i] = sp2(s1.m[i], one, t, s2.m[i] - s1.m[i]);
  const vec3<T> a = translation_of(m1), d = translation_of(m2) - a;
  const vec3<T> tr{sp2(a.x, one, t, d.x), sp2(a.y, one, t, d.y), sp2(a.z, one, t, d.z)};
  out = mat4<T>::affine(to_mat3(q) * s1, tr);
}

}  // namespace detail

// Polar decomposition by Higham's scaled Newton iteration (see the header comment for the defined results).
// Rank-deficient input goes to the SVD method (the Newton step needs R^-1).
template <typename T>
constexpr polar_decomposition<T> polar(const mat3<T>& a) noexcept {
  polar_decomposition<T> p{{}, a, status::ok, 0};
  const detail::polar_info i = detail::polar_run(p.rotation, p.stretch, true);
  p.code = i.code;
  p.iterations = i.iterations;
  return p;
}

// Polar decomposition from the 3x3 SVD (one-sided Jacobi sweeps). Same defined results as polar().
template <typename T>
constexpr polar_decomposition<T> polar_svd(const mat3<T>& a) noexcept {
  polar_decomposition<T> p{{}, a, status::ok, 0};
  const detail::polar_info i = detail::polar_run(p.rotation, p.stretch, false);
  p.code = i.code;
  p.iterations = i.iterations;
  return p;
}

// Interpolates two affine matrices (SEED-NOTES, seven steps): translations t1, t2 and stretches S1, S2 (from
// polar()) lerped, rotations slerped as quaternions (shortest arc), M(t) = [R(t) S(t), t(t)]. End points reproduce
// M1 and M2 up to rounding; pure rotations reduce to slerp; S lerps linearly (so scale-only pairs scale linearly).
// Status: the first non-ok status of the two polar decompositions (the value is still the defined combination).
template <typename T>
constexpr result<mat4<T>> interpolate_affine(const mat4<T>& m1, const mat4<T>& m2,
                                             typename scalar_traits<T>::type t) noexcept {
  result<mat4<T>> out{};
  quat<T> q1{}, q2{};
  mat3<T> s1{}, s2{};
  const status c1 = detail::polar_parts(m1, q1, s1);
  const status c2 = detail::polar_parts(m2, q2, s2);
  detail::slerp_into(q1, q2, t);
  detail::affine_blend(q1, s1, s2, m1, m2, t, out.value);
  out.code = c1 != status::ok ? c1 : c2;
  return out;
}

}  // namespace qorient

#endif
