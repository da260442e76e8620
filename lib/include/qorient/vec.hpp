// vec3<T>: a 3-vector of any qorient scalar (float, double, qorient::fixed), the vectors that rotations act on.
// Fields x, y, z, stored in that order. Fixed point: + - saturate per component; dot, cross and squared_norm
// accumulate exactly in 64 bits and round once (<= 0.5 LSB, saturating when the result leaves the format).
#ifndef QORIENT_VEC_HPP
#define QORIENT_VEC_HPP

#include <cstddef>
#include <cstdint>
#include <limits>

#include <qorient/detail/exact.hpp>
#include <qorient/fixed.hpp>
#include <qorient/math.hpp>
#include <qorient/scalar.hpp>
#include <qorient/status.hpp>

namespace qorient {

template <typename T>
struct vec3 {
  T x, y, z;

  static constexpr vec3 zero() noexcept { return {T(0), T(0), T(0)}; }
  static constexpr vec3 unit_x() noexcept { return {T(1), T(0), T(0)}; }
  static constexpr vec3 unit_y() noexcept { return {T(0), T(1), T(0)}; }
  static constexpr vec3 unit_z() noexcept { return {T(0), T(0), T(1)}; }

  // Component i (0 = x, 1 = y, 2 = z; larger i gives z).
  constexpr T operator[](std::size_t i) const noexcept { return i == 0 ? x : i == 1 ? y : z; }

  constexpr vec3& operator+=(vec3 o) noexcept { return *this = *this + o; }
  constexpr vec3& operator-=(vec3 o) noexcept { return *this = *this - o; }
  constexpr vec3& operator*=(T s) noexcept { return *this = *this * s; }

  friend constexpr vec3 operator+(vec3 a, vec3 b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr vec3 operator-(vec3 a, vec3 b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend constexpr vec3 operator-(vec3 a) noexcept { return {-a.x, -a.y, -a.z}; }
  friend constexpr vec3 operator*(vec3 a, T s) noexcept { return {a.x * s, a.y * s, a.z * s}; }
  friend constexpr vec3 operator*(T s, vec3 a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
  friend constexpr bool operator==(vec3 a, vec3 b) noexcept { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend constexpr bool operator!=(vec3 a, vec3 b) noexcept { return !(a == b); }
};

using vec3f = vec3<float>;
using vec3d = vec3<double>;
using vec3_q30 = vec3<q2_30>;
using vec3_q14 = vec3<q2_14>;
using vec3_q16 = vec3<q16_16>;

// a . b. Fixed: one exact 64-bit sum rounded once (0.5 LSB), saturating; float: three products, two sums
// (asserted <= 2 ULP for unit vectors, tests/lib/vec_test.cpp).
template <typename T>
constexpr T dot(vec3<T> a, vec3<T> b) noexcept {
  return detail::sp3(a.x, b.x, a.y, b.y, a.z, b.z);
}

// Right-handed: cross(unit_x, unit_y) == unit_z. Fixed: each component a*b - c*d rounded once (0.5 LSB),
// saturating; float asserted <= 2 ULP for unit vectors.
template <typename T>
constexpr vec3<T> cross(vec3<T> a, vec3<T> b) noexcept {
  return {detail::dp2(a.y, b.z, a.z, b.y), detail::dp2(a.z, b.x, a.x, b.z), detail::dp2(a.x, b.y, a.y, b.x)};
}

// |v|^2 = dot(v, v) (fixed: saturates when |v|^2 leaves the format, q2_30: |v|^2 >= 2).
template <typename T>
constexpr T squared_norm(vec3<T> v) noexcept {
  return dot(v, v);
}

// |v|. Fixed: correctly rounded (exact 64-bit sum of squares, integer square root); saturates at max().
// Float: sqrt(dot(v, v)), within 2 ULP for |v| in [1e-18, 1e18] (float) and wider for double.
template <typename T>
constexpr T norm(vec3<T> v) noexcept {
  return detail::hypot_n(v.x, v.y, v.z);
}

// v / |v|. Status zero_length (value: the zero vector) when v == 0 (fixed) or |v| underflows to 0 (float);
// not_finite (value: zero) for NaN or infinite float components.
// Fixed: any magnitude, as quaternion normalize (detail::normalize_raw), <= 0.78 LSB by construction, asserted <= 1 LSB
// (tests/lib/vec_test.cpp). Float: v / sqrt(|v|^2), asserted <= 2 ULP; rescaled by the largest component when
// |v|^2 is not a normal number.
template <typename T>
constexpr result<vec3<T>> normalize(vec3<T> v) noexcept {
  if constexpr (detail::fixed_v<T>) {
    using S = decltype(v.x.raw());
    const S r[3] = {v.x.raw(), v.y.raw(), v.z.raw()};
    vec3<T> out = vec3<T>::zero();
    const bool ok = detail::normalize_raw<T::frac_bits>(r, [&out](unsigned i, std::int64_t raw) constexpr noexcept {
      const T t = T::from_raw(detail::saturate<S>(raw));
      if (i == 0) out.x = t;
      else if (i == 1) out.y = t;
      else out.z = t;
    });
    return {out, ok ? status::ok : status::zero_length};
  } else {
    if (!(isfinite(v.x) && isfinite(v.y) && isfinite(v.z))) return {vec3<T>::zero(), status::not_finite};
    T n2 = dot(v, v);
    if (!(n2 >= std::numeric_limits<T>::min() && n2 <= std::numeric_limits<T>::max())) {
      const T m = max(abs(v.x), max(abs(v.y), abs(v.z)));
      if (m == T(0)) return {vec3<T>::zero(), status::zero_length};
      v = v * (T(1) / m);
      n2 = dot(v, v);
    }
    return {v * (T(1) / sqrt(n2)), status::ok};
  }
}

}  // namespace qorient

#endif
