// Shared by the rotation suites (vec, mat, quat, rodrigues, euler, sensor): the typed-test scalar list, long double
// references, per-type tolerances derived from each format's resolution, and seeded random inputs.
#ifndef QORIENT_TESTS_ROTATION_SUPPORT_HPP
#define QORIENT_TESTS_ROTATION_SUPPORT_HPP

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <qorient/fixed.hpp>
#include <qorient/mat.hpp>
#include <qorient/quat.hpp>
#include <qorient/vec.hpp>

#include "rotation_reference.hpp"

namespace qtest {

using Scalars = ::testing::Types<float, double, qorient::q2_30, qorient::q2_14, qorient::q16_16>;

struct ScalarNames {
  template <typename T>
  static std::string GetName(int) {
    if (std::is_same<T, float>::value) return "float";
    if (std::is_same<T, double>::value) return "double";
    if (std::is_same<T, qorient::q2_30>::value) return "q2_30";
    if (std::is_same<T, qorient::q2_14>::value) return "q2_14";
    return "q16_16";
  }
};


// One unit of the format at 1.0: ULP(1) for float/double, one LSB for fixed.
template <typename T>
ld unit() {
  return to_ld(qorient::scalar_traits<T>::epsilon());
}
template <typename T>
ld angle_unit() {
  return to_ld(qorient::scalar_traits<qorient::angle_t<T>>::epsilon());
}
template <typename T>
constexpr bool fixed_type() {
  return qorient::scalar_traits<T>::is_fixed;
}

// The bounds: float product and rotate 4e-7 per component; fixed product 1 LSB, rotate 4 LSB; double the
// float bound scaled to its ULP (4e-7 = 3.36 ULP(1) of float).
template <typename T>
ld product_tol() {
  if (std::is_same<T, float>::value) return 4e-7L;
  if (std::is_same<T, double>::value) return 3.36L * unit<double>();
  return unit<T>();
}
template <typename T>
ld rotate_tol() {
  if (std::is_same<T, float>::value) return 4e-7L;
  if (std::is_same<T, double>::value) return 3.36L * unit<double>();
  return 4 * unit<T>();
}

// A unit quaternion as T, and its exact long double value after rounding (references use the rounded inputs).
template <typename T>
qorient::quat<T> random_quat(rng& r) {
  return from_ld<T>(r.unit_quat());
}
template <typename T>
qorient::vec3<T> random_vec(rng& r) {
  return from_ld<T>(r.unit_vec());
}

// Random cases per property (fixed seed; plain loops inside one test).
constexpr int kRandom = 100000;

}  // namespace qtest

#endif
