// Scalar genericity: one traits struct per scalar type (float, double, and every qorient::fixed, specialised in
// fixed.hpp), in the manner of Sophus' Constants. Template code in qorient asks the traits for constants and
// tolerances and calls the free math functions (qorient::sqrt, sin, ...) unqualified.
#ifndef QORIENT_SCALAR_HPP
#define QORIENT_SCALAR_HPP

#include <cstdint>
#include <limits>
#include <type_traits>

namespace qorient {

// The pair returned by sincos(x).
template <typename T>
struct sin_cos {
  T sin;
  T cos;
};

// scalar_traits<T>: what generic code may ask of a scalar.
//   is_fixed           true for qorient::fixed
//   angle              the type that holds angles in [-pi, pi] for this scalar (T itself for float, double and
//                      formats with at least 3 integer bits; see fixed.hpp for the others)
//   from(double)       explicit construction from a constant (constexpr; rounds to nearest, saturates for fixed)
//   pi(), half_pi(), two_pi()  in the angle type
//   epsilon()          one ULP at 1.0 (float/double) or one LSB (fixed)
template <typename T, typename Enable = void>
struct scalar_traits;

template <typename T>
struct scalar_traits<T, std::enable_if_t<std::is_floating_point<T>::value>> {
  using type = T;
  using angle = T;
  static constexpr bool is_fixed = false;
  static constexpr T from(double v) noexcept { return static_cast<T>(v); }
  static constexpr T pi() noexcept { return static_cast<T>(3.14159265358979323846264338327950288L); }
  static constexpr T half_pi() noexcept { return static_cast<T>(1.57079632679489661923132169163975144L); }
  static constexpr T two_pi() noexcept { return static_cast<T>(6.28318530717958647692528676655900577L); }
  static constexpr T epsilon() noexcept { return std::numeric_limits<T>::epsilon(); }
  static constexpr T zero() noexcept { return T(0); }
  static constexpr T one() noexcept { return T(1); }
};

template <typename T>
using angle_t = typename scalar_traits<T>::angle;

}  // namespace qorient

#endif
