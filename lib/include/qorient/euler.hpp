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

// The unit quaternion of Euler angles (see the header comment for the sequence and frame conventions).
// Fixed: three half-angle sincos (<= 1 LSB each) and two products (<= 0.5 LSB each); asserted within 4 LSB
// (float 4 x 4e-7) of the long double product of the axis rotations (tests/lib/euler_test.cpp).
template <typename T>
constexpr quat<T> from_euler(euler_angles<T> a, euler_sequence seq, euler_frame frame) noexcept {
  const detail::euler_axes ax = detail::axes_of(seq);
  const quat<T> q1 = detail::axis_quat<T>(ax.i, a.first);
  const quat<T> q2 = detail::axis_quat<T>(ax.j, a.second);
  const quat<T> q3 = detail::axis_quat<T>(ax.k, a.third);
  return frame == euler_frame::intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
}

// The rotation matrix of Euler angles: to_mat3(from_euler(a, seq, frame)).
template <typename T>
constexpr mat3<T> euler_to_mat3(euler_angles<T> a, euler_sequence seq, euler_frame frame) noexcept {
  return to_mat3(from_euler(a, seq, frame));
}

// Euler angles of a unit quaternion (any sign; a non-unit q gives the angles of q / |q|). Measured worst away
// from gimbal lock (second >= 0.5 rad from it), against the exact angles of the same q: float 3.1e-7 rad,
// double 5.3e-16, q2_30 3.3e-9 (3.5 LSB of q2_30), q2_14 2.0e-4, q16_16 3.6e-5; from_euler(to_euler(q)) == +-q to
// float 2.4e-7, q2_30 3 LSB everywhere, including at and around gimbal lock.
template <typename T>
constexpr euler_decomposition<T> to_euler(quat<T> q, euler_sequence seq, euler_frame frame) noexcept {
  using A = angle_t<T>;
  detail::euler_axes ax = detail::axes_of(seq);
  const bool intrinsic = frame == euler_frame::intrinsic;
  if (intrinsic) {  // intrinsic (i, j, k) == extrinsic (k, j, i) with first and third swapped
    const unsigned t = ax.i;
    ax.i = ax.k;
    ax.k = t;
  }
  const bool proper = ax.i == ax.k;
  if (proper) ax.k = 3 - ax.i - ax.j;
  // Parity of (i, j, k): +1 for a cyclic order of x, y, z.
  const bool even = (ax.j == (ax.i + 1) % 3);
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
  // -pi is outside (-pi, pi]: only negation of pi can produce it.
  if (!(first > -scalar_traits<A>::pi())) first = scalar_traits<A>::pi();
  if (!(third > -scalar_traits<A>::pi())) third = scalar_traits<A>::pi();
  euler_decomposition<T> r{};
  r.angles = intrinsic ? euler_angles<T>{third, second, first} : euler_angles<T>{first, second, third};
  r.gimbal_lock = lock;
  return r;
}

// Euler angles of a rotation matrix: to_euler(from_mat3(m), seq, frame).
template <typename T>
constexpr euler_decomposition<T> to_euler(const mat3<T>& m, euler_sequence seq, euler_frame frame) noexcept {
  return to_euler(from_mat3(m), seq, frame);
}

}  // namespace qorient

#endif
