// Euler angles: all 12 sequences (Tait-Bryan xyz xzy yxz yzx zxy zyx; proper xyx xzx yxy yzy zxz zyz), intrinsic
// and extrinsic, to and from quaternions and matrices.
//
// Conventions (docs/conventions.md):
//   - euler_angles{first, second, third} are the angles of the sequence's letters in order, radians, angle_t<T>,
//     each an active right-handed rotation about its axis.
//   - extrinsic: rotations about the FIXED axes, first applied first: xyz = R_z(third) R_y(second) R_x(first).
//     intrinsic: rotations about the turning body's axes: xyz = R_x(first) R_y(second) R_z(third) (column vectors,
//     right to left). Intrinsic xyz with (a, b, c) is extrinsic zyx with (c, b, a). Eigen's eulerAngles(2, 1, 0)
//     is intrinsic zyx (yaw, pitch, roll); aerospace yaw-pitch-roll is intrinsic zyx too.
//   - Ranges of to_euler: first and third in (-pi, pi]; second in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper).
//   - Gimbal lock (second at +-pi/2, Tait-Bryan, or 0 / pi, proper): the first and third axes coincide and only
//     their sum or difference is defined. to_euler sets gimbal_lock when the second angle is within about
//     2 sqrt(epsilon) of the singular value (float ~7e-4 rad, q2_30 ~6e-5, q2_14 ~1.6e-2, q16_16 ~7.8e-3):
//     there first and third are individually known only to ~sqrt(epsilon), while the rotation they compose stays
//     exact. At the singular value itself (to within epsilon) the lost degree of freedom is put in the first
//     angle and third == 0.
//
// Algorithm: Bernardes and Viollet, "Quaternion to Euler angles conversion: a direct, general and computationally
// efficient method", PLoS ONE 17(11), 2022: every sequence reduces to proper Euler angles read from the half-angle
// sums and differences of the quaternion components, second = 2 atan2(hypot(c, d), hypot(a, b)), first and third
// = atan2(b, a) -+ atan2(d, c). No acos/asin of a matrix entry, so it stays accurate near the singularities and
// in fixed point.
#ifndef QORIENT_EULER_HPP
#define QORIENT_EULER_HPP

#include <cstdint>
#include <limits>
#include <type_traits>

#include <qorient/detail/exact.hpp>
#include <qorient/mat.hpp>
#include <qorient/math.hpp>
#include <qorient/quat.hpp>
#include <qorient/scalar.hpp>

namespace qorient {

enum class euler_sequence : std::uint8_t { xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz };
enum class euler_frame : std::uint8_t { intrinsic, extrinsic };

template <typename T>
struct euler_angles {
  angle_t<T> first, second, third;
};

template <typename T>
struct euler_decomposition {
  euler_angles<T> angles;
  bool gimbal_lock;  // see the header comment
};

namespace detail {

struct euler_axes {
  unsigned i, j, k;  // 0 = x, 1 = y, 2 = z, in the sequence's order
};
constexpr euler_axes axes_of(euler_sequence s) noexcept {
  switch (s) {
    case euler_sequence::xyz: return {0, 1, 2};
    case euler_sequence::xzy: return {0, 2, 1};
    case euler_sequence::yxz: return {1, 0, 2};
    case euler_sequence::yzx: return {1, 2, 0};
    case euler_sequence::zxy: return {2, 0, 1};
    case euler_sequence::zyx: return {2, 1, 0};
    case euler_sequence::xyx: return {0, 1, 0};
    case euler_sequence::xzx: return {0, 2, 0};
    case euler_sequence::yxy: return {1, 0, 1};
    case euler_sequence::yzy: return {1, 2, 1};
    case euler_sequence::zxz: return {2, 0, 2};
    default: return {2, 1, 2};
  }
}

// The axes to_euler works on: extrinsic order (intrinsic (i, j, k) == extrinsic (k, j, i) with first and third
// swapped), k the third distinct axis for proper sequences, and the parity of (i, j, k) (even: a cyclic order of
// x, y, z).
struct extraction_axes {
  euler_axes ax;
  bool intrinsic, proper, even;
};
constexpr extraction_axes extraction_axes_of(euler_sequence seq, euler_frame frame) noexcept {
  extraction_axes r{axes_of(seq), frame == euler_frame::intrinsic, false, false};
  if (r.intrinsic) {
    const unsigned t = r.ax.i;
    r.ax.i = r.ax.k;
    r.ax.k = t;
  }
  r.proper = r.ax.i == r.ax.k;
  if (r.proper) r.ax.k = 3 - r.ax.i - r.ax.j;
  r.even = r.ax.j == (r.ax.i + 1) % 3;
  return r;
}

template <typename T>
constexpr T component(const quat<T>& q, unsigned axis) noexcept {
  return axis == 0 ? q.x : axis == 1 ? q.y : q.z;
}

// The rotation by theta about basis axis `axis`.
template <typename T>
constexpr quat<T> axis_quat(unsigned axis, angle_t<T> theta) noexcept {
  const sin_cos<T> h = half_sincos<T>(theta);
  const T o = T(0);
  return {h.cos, axis == 0 ? h.sin : o, axis == 1 ? h.sin : o, axis == 2 ? h.sin : o};
}

}  // namespace detail

namespace detail {
// a b c: out of line on ARMv6-M (the products' 64-bit sums would otherwise share a frame with the three axis
// rotations and their sincos).
template <typename T>
QORIENT_DETAIL_M0_NOINLINE constexpr quat<T> euler_compose(const quat<T>& a, const quat<T>& b,
                                                           const quat<T>& c) noexcept {
  return a * b * c;
}
}  // namespace detail

// The unit quaternion of Euler angles (see the header comment for the sequence and frame conventions).
// Fixed: three half-angle sincos (<= 1 LSB each) and two products (<= 0.5 LSB each); asserted within 4 LSB
// (float 4 x 4e-7) of the long double product of the axis rotations (tests/lib/euler_test.cpp).
template <typename T>
constexpr quat<T> from_euler(euler_angles<T> a, euler_sequence seq, euler_frame frame) noexcept {
  const detail::euler_axes ax = detail::axes_of(seq);
  const quat<T> q1 = detail::axis_quat<T>(ax.i, a.first);
  const quat<T> q2 = detail::axis_quat<T>(ax.j, a.second);
  const quat<T> q3 = detail::axis_quat<T>(ax.k, a.third);
  return frame == euler_frame::intrinsic ? detail::euler_compose(q1, q2, q3) : detail::euler_compose(q3, q2, q1);
}

// The rotation matrix of Euler angles: to_mat3(from_euler(a, seq, frame)).
template <typename T>
constexpr mat3<T> euler_to_mat3(euler_angles<T> a, euler_sequence seq, euler_frame frame) noexcept {
  return to_mat3(from_euler(a, seq, frame));
}

namespace detail {

// to_euler in T itself (double, fixed point, float on targets without double hardware).
template <typename T>
constexpr euler_decomposition<T> to_euler_in(quat<T> q, euler_sequence seq, euler_frame frame) noexcept {
  using A = angle_t<T>;
  const detail::extraction_axes e = detail::extraction_axes_of(seq, frame);
  const detail::euler_axes ax = e.ax;
  const bool intrinsic = e.intrinsic, proper = e.proper, even = e.even;
  if constexpr (!fixed_v<T>) {
    // Far from unit length the sums of squares in hypot_n would under- or overflow: rescale (angles do not depend
    // on the scale; the division rounds each component once, ~1 ULP of the angles).
    constexpr T big = T(1) / (std::numeric_limits<T>::epsilon() * std::numeric_limits<T>::epsilon());
    const T m = max(max(abs(q.w), abs(q.x)), max(abs(q.y), abs(q.z)));
    if (m > big || (m < T(1) / big && m > T(0))) q = q * (T(1) / m);
  }
  const T qi = detail::component(q, ax.i), qj = detail::component(q, ax.j);
  const T qk = even ? detail::component(q, ax.k) : -detail::component(q, ax.k);
  // Tait-Bryan sequences turned into proper ones by a 90-degree change of basis (a..d scaled by sqrt(2)).
  const T a = proper ? q.w : q.w - qj;
  const T b = proper ? qi : qi + qk;
  const T c = proper ? qj : qj + q.w;
  const T d = proper ? qk : qk - qi;
  const T hab = detail::hypot_n(a, b);
  const T hcd = detail::hypot_n(c, d);
  // Proper: 2 atan2(hcd, hab) in [0, pi]. Tait-Bryan: that minus pi/2, formed as 2 atan2(hcd - hab, hcd + hab) in
  // [-pi/2, pi/2] (no rounded pi/2 constant: the identity gives exactly 0).
  const A second = proper ? detail::angle_twice(atan2(hcd, hab)) : detail::angle_twice(atan2(hcd - hab, hcd + hab));
  const A half_sum = atan2(b, a);
  const A half_diff = atan2(d, c);

  constexpr T eps = scalar_traits<T>::epsilon();
  constexpr T root_eps = sqrt(eps);
  const T small = min(hab, hcd), large = max(hab, hcd);
  const bool lock = small <= large * root_eps;
  const bool snap = small <= large * eps;

  A first{}, third{};
  if (snap) {
    // Only the sum (hcd ~ 0) or the difference (hab ~ 0) of the first and third angles is defined; it goes in the
    // angle that ends up first after the intrinsic swap below, the other is 0.
    const A total = hcd <= hab ? detail::angle_add(half_sum, half_sum) : detail::angle_add(half_diff, half_diff);
    if (hcd <= hab) {  // first + third == 2 half_sum
      if (intrinsic) third = total; else first = total;
    } else {           // third - first == 2 half_diff
      if (intrinsic) third = total; else first = -total;
    }
  } else {
    first = detail::angle_sub(half_sum, half_diff);
    third = detail::angle_add(half_sum, half_diff);
  }
  if (!proper && !even) third = -third;
  // -pi is outside (-pi, pi]: only negation of pi can produce it. (NaN input: NaN angles, not a clamped pi.)
  if (first <= -scalar_traits<A>::pi()) first = scalar_traits<A>::pi();
  if (third <= -scalar_traits<A>::pi()) third = scalar_traits<A>::pi();
  euler_decomposition<T> r{};
  r.angles = intrinsic ? euler_angles<T>{third, second, first} : euler_angles<T>{first, second, third};
  r.gimbal_lock = lock;
  return r;
}

// Float Euler angles evaluated in double (targets with double hardware): the half-angle sums and differences of
// the float components are exact in double, the products and sums below round at 2^-53, and each angle is rounded
// to float once, so the result is within about 0.5 float ULP of the exact angles of the input.
// atan2(y, x) in double for a float result, any finite (y, x), 0 for (0, 0), (-pi, pi] (y == -0 gives +0 / +pi).
// Octant reduction to |t| <= tan(pi/8) with one division (t = y/x, (y - x)/(y + x) or -x/y, plus 0, pi/4 or
// pi/2), then atan t = t + t^3 P(t^2), P of degree 5 Chebyshev-fitted here (mpmath chebyfit): relative error
// 2^-33, far below the float rounding. No table and no integer conversion (NaN stays NaN, no UB).
constexpr double atan2_for_float(double y, double x) noexcept {
  constexpr double tan_pi8 = 0x1.a827999fcef32p-2;
  constexpr double pio4 = 0x1.921fb54442d18p-1, pio2 = 0x1.921fb54442d18p+0, pi = 0x1.921fb54442d18p+1;
  const double ax = x < 0.0 ? -x : x, ay = y < 0.0 ? -y : y;
  const bool low = ay <= ax * tan_pi8;  // angle of (ax, ay) in [0, pi/8]
  const bool high = ax < ay * tan_pi8;  // in (3pi/8, pi/2]
  const double num = low ? ay : high ? -ax : ay - ax;
  double den = low ? ax : high ? ay : ay + ax;
  if (den == 0.0) den = 1.0;  // (0, 0): num == 0
  const double t = num / den;
  const double z = t * t;
  const double p = -0x1.5555554c0aef3p-2 +
                   z * (0x1.99997b13bead1p-3 +
                        z * (-0x1.248a173238684p-3 +
                             z * (0x1.c57bad2e925f0p-4 + z * (-0x1.614448bd30a84p-4 + z * 0x1.9d8b2344d1c3cp-5))));
  double r = (low ? 0.0 : high ? pio2 : pio4) + (t + t * z * p);
  if (x < 0.0) r = pi - r;
  return y < 0.0 ? -r : r;
}

// Float to_euler from the components of any nonzero multiple of the quaternion, in double.
constexpr euler_decomposition<float> to_euler_wide(const quat<double>& q, euler_sequence seq,
                                                   euler_frame frame) noexcept {
  const extraction_axes e = extraction_axes_of(seq, frame);
  const euler_axes ax = e.ax;
  const bool intrinsic = e.intrinsic, proper = e.proper, even = e.even;
  const double qi = component(q, ax.i), qj = component(q, ax.j);
  const double qk = even ? component(q, ax.k) : -component(q, ax.k);
  double a = proper ? q.w : q.w - qj;
  double b = proper ? qi : qi + qk;
  double c = proper ? qj : qj + q.w;
  double d = proper ? qk : qk - qi;
  const double x2 = a * a + b * b, y2 = c * c + d * d;  // hab^2, hcd^2
  // second = 2 atan2(hcd, hab) (proper), minus pi/2 (Tait-Bryan), as one atan2 of the doubled angle.
  const double r2 = 2.0 * sqrt(x2 * y2);  // 2 hab hcd
  constexpr double root_eps = static_cast<double>(sqrt(scalar_traits<float>::epsilon()));
  constexpr double eps = scalar_traits<float>::epsilon();
  // min(x2, y2) <= max(x2, y2) k for k < 1, without a branch on which is smaller.
  const bool lock = (x2 <= y2 * (root_eps * root_eps)) | (y2 <= x2 * (root_eps * root_eps));
  const bool snap = (x2 <= y2 * (eps * eps)) | (y2 <= x2 * (eps * eps));
  // first = half_sum - half_diff = arg((a + ib)(c - id)), third = half_sum + half_diff = arg((a + ib)(c + id)).
  // At the singular value the carried angle, 2 half_sum or -+2 half_diff, is one of them with (a, b) or (c, d)
  // replaced, and the other is 0 (the same placement as to_euler_in).
  if (snap) {
    if (y2 <= x2) {
      c = a;
      d = intrinsic ? b : -b;
    } else {
      a = c;
      b = intrinsic ? d : -d;
    }
  }
  const double ac = a * c, bd = b * d, bc = b * c, ad = a * d;
  const double fy = bc - ad, fx = ac + bd, ty = (!proper && !even) ? -(bc + ad) : bc + ad, tx = ac - bd;
  const double sy = proper ? r2 : y2 - x2, sx = proper ? x2 - y2 : r2;
  // Three independent atan2: the compiler interleaves them (measured faster than a two-lane SIMD version).
  const double f = atan2_for_float(fy, fx), t = atan2_for_float(ty, tx), second = atan2_for_float(sy, sx);
  const float pi = scalar_traits<float>::pi();
  float first = snap && intrinsic ? 0.0f : static_cast<float>(f);
  float third = snap && !intrinsic ? 0.0f : static_cast<float>(t);
  if (first <= -pi) first = pi;  // rounding to float can give -pi (NaN input stays NaN)
  if (third <= -pi) third = pi;
  euler_decomposition<float> r{};
  r.angles = intrinsic ? euler_angles<float>{third, static_cast<float>(second), first}
                       : euler_angles<float>{first, static_cast<float>(second), third};
  r.gimbal_lock = lock;
  return r;
}

// A multiple of the quaternion of m, 4 q_n q, from the row of Shepperd's method (as from_mat3) with the largest
// 4 q_n^2, in double. Euler angles do not depend on the scale or sign, so no square root or division.
constexpr quat<double> scaled_quat_of(const mat3<float>& m) noexcept {
  const double m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
  const double d0 = 1.0 + (m00 + m11 + m22), d1 = 1.0 + (m00 - m11 - m22), d2 = 1.0 + (m11 - m00 - m22),
               d3 = 1.0 + (m22 - m00 - m11);
  const double s21 = double(m(2, 1)) - m(1, 2), s02 = double(m(0, 2)) - m(2, 0), s10 = double(m(1, 0)) - m(0, 1);
  const double p01 = double(m(0, 1)) + m(1, 0), p02 = double(m(0, 2)) + m(2, 0), p12 = double(m(1, 2)) + m(2, 1);
  const bool pw = (d0 >= d1) & (d0 >= d2) & (d0 >= d3);  // the order of from_mat3's tests
  const bool px = (d1 >= d2) & (d1 >= d3);
  const bool py = d2 >= d3;
  return {pw ? d0 : px ? s21 : py ? s02 : s10, pw ? s21 : px ? d1 : py ? p01 : p02,
          pw ? s02 : px ? p01 : py ? d2 : p12, pw ? s10 : px ? p02 : py ? p12 : d3};
}

}  // namespace detail

// Euler angles of a unit quaternion (any sign; a non-unit q gives the angles of q / |q|). Measured worst away
// from gimbal lock (second >= 0.5 rad from it), against the exact angles of the same q: float 1.2e-7 rad
// (0.50 ULP of the angle; evaluated in double, detail::to_euler_wide; float without double hardware, M0+/M4F,
// runs to_euler_in: 3.1e-7 with the host's atan2), double 5.3e-16, q2_30 3.3e-9 (3.5 LSB of q2_30), q2_14 2.0e-4,
// q16_16 3.6e-5; from_euler(to_euler(q)) == +-q to float 1.8e-7, q2_30 3 LSB everywhere, including at and around
// gimbal lock. Float in double also stays accurate for |q| from 2^-100 to 2^100 (float hypot under/overflows).
template <typename T>
constexpr euler_decomposition<T> to_euler(quat<T> q, euler_sequence seq, euler_frame frame) noexcept {
#if !defined(QORIENT_DETAIL_FLOAT_NATIVE)
  if constexpr (std::is_same_v<T, float>) return detail::to_euler_wide({q.w, q.x, q.y, q.z}, seq, frame);
  else
#endif
  return detail::to_euler_in(q, seq, frame);
}

// Euler angles of a rotation matrix: to_euler(from_mat3(m), seq, frame). Float with double hardware: the same
// angles without rounding the quaternion to float (detail::scaled_quat_of), one rounding per angle.
template <typename T>
constexpr euler_decomposition<T> to_euler(const mat3<T>& m, euler_sequence seq, euler_frame frame) noexcept {
#if !defined(QORIENT_DETAIL_FLOAT_NATIVE)
  if constexpr (std::is_same_v<T, float>) return detail::to_euler_wide(detail::scaled_quat_of(m), seq, frame);
  else
#endif
  return to_euler(from_mat3(m), seq, frame);
}

}  // namespace qorient

#endif
