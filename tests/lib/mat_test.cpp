// mat.hpp: storage and element access, products (column vectors, right to left), transpose, determinant,
// is_rotation and orthonormalize, typed over the five scalars.
#include <qorient/mat.hpp>
#include <qorient/quat.hpp>

#include "rotation_support.hpp"

namespace {

using namespace qorient;
using namespace qtest;

template <typename T>
class MatTest : public ::testing::Test {};
TYPED_TEST_SUITE(MatTest, Scalars, ScalarNames);

template <typename T>
mat3<T> rot(qld q) {
  return to_mat3(from_ld<T>(q));
}

TYPED_TEST(MatTest, StorageIsColumnMajor) {
  using T = TypeParam;
  const mat3<T> m = mat3<T>::from_rows(T(0.125), T(0.25), T(0.375), T(0.5), T(0.625), T(0.75), T(0.875), T(1),
                                       T(-1));
  EXPECT_EQ(m.m[0], T(0.125));  // (0, 0)
  EXPECT_EQ(m.m[1], T(0.5));    // (1, 0): the first column is stored first
  EXPECT_EQ(m.m[3], T(0.25));   // (0, 1)
  EXPECT_EQ(m(2, 1), T(1));
  EXPECT_EQ(m.col(1), (vec3<T>{T(0.25), T(0.625), T(1)}));
  EXPECT_EQ(m.row(1), (vec3<T>{T(0.5), T(0.625), T(0.75)}));
  EXPECT_EQ(mat3<T>::from_cols(m.col(0), m.col(1), m.col(2)), m);
  EXPECT_EQ(transpose(transpose(m)), m);
  EXPECT_EQ(transpose(m)(1, 2), m(2, 1));
  EXPECT_EQ(trace(m), T(-0.25));
}

TYPED_TEST(MatTest, ProductAppliesRightFactorFirst) {
  using T = TypeParam;
  const ld h = 0.70710678118654752440L;
  const mat3<T> rz = rot<T>({h, 0, 0, h});  // +90 deg about z
  const mat3<T> rx = rot<T>({h, h, 0, 0});  // +90 deg about x
  // (Rz Rx) x: Rx leaves x alone, Rz takes it to y.
  EXPECT_LE(vdiff(to_ld((rz * rx) * vec3<T>::unit_x()), vld{0, 1, 0}), 2 * unit<T>());
  // (Rx Rz) x: Rz takes x to y, Rx takes y to z.
  EXPECT_LE(vdiff(to_ld((rx * rz) * vec3<T>::unit_x()), vld{0, 0, 1}), 2 * unit<T>());
  EXPECT_EQ(mat3<T>::identity() * rz, rz);
  EXPECT_EQ(rz * mat3<T>::identity(), rz);
}

TYPED_TEST(MatTest, ProductsMatchLongDoubleReference) {
  using T = TypeParam;
  rng r(31);
  ld wm = 0, wv = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const mat3<T> a = rot<T>(r.unit_quat()), b = rot<T>(r.unit_quat());
    const vec3<T> v = random_vec<T>(r);
    const mat3<T> p = a * b;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        ld ref = 0;
        for (int k = 0; k < 3; ++k) ref += to_ld(a(std::size_t(i), std::size_t(k))) * to_ld(b(std::size_t(k), std::size_t(j)));
        wm = std::fmax(wm, std::fabs(to_ld(p(std::size_t(i), std::size_t(j))) - ref));
      }
    }
    const vec3<T> av = a * v;
    for (int i = 0; i < 3; ++i) {
      const ld ref = to_ld(a(std::size_t(i), 0)) * to_ld(v.x) + to_ld(a(std::size_t(i), 1)) * to_ld(v.y) +
                     to_ld(a(std::size_t(i), 2)) * to_ld(v.z);
      wv = std::fmax(wv, std::fabs(to_ld(av[std::size_t(i)]) - ref));
    }
  }
  const ld bound = fixed_type<T>() ? unit<T>() / 2 : 2 * unit<T>();
  EXPECT_LE(wm, bound) << double(wm / unit<T>());
  EXPECT_LE(wv, bound) << double(wv / unit<T>());
}

TYPED_TEST(MatTest, DeterminantOfRotationIsOne) {
  using T = TypeParam;
  rng r(32);
  ld worst = 0;
  for (int n = 0; n < 10000; ++n) worst = std::fmax(worst, std::fabs(to_ld(determinant(rot<T>(r.unit_quat()))) - 1));
  EXPECT_LE(worst, 8 * unit<T>()) << double(worst / unit<T>());
  const mat3<T> s = mat3<T>::from_rows(T(0.5), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(-1));
  EXPECT_EQ(determinant(s), T(-0.5));
}

TYPED_TEST(MatTest, IsRotationAcceptsRotationsAndRejectsOthers) {
  using T = TypeParam;
  const T tol = from_ld<T>(8 * unit<T>());  // T(8) would saturate in q2_30
  rng r(33);
  for (int n = 0; n < 10000; ++n) ASSERT_TRUE(is_rotation(rot<T>(r.unit_quat()), tol));
  EXPECT_TRUE(is_rotation(mat3<T>::identity(), T(0)));
  const mat3<T> reflection = mat3<T>::from_rows(T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(-1));
  EXPECT_FALSE(is_rotation(reflection, tol));
  const mat3<T> scaled = mat3<T>::identity() * T(0.5);
  EXPECT_FALSE(is_rotation(scaled, tol));
  const mat3<T> shear = mat3<T>::from_rows(T(1), T(0.25), T(0), T(0), T(1), T(0), T(0), T(0), T(1));
  EXPECT_FALSE(is_rotation(shear, tol));
  EXPECT_FALSE(is_rotation(mat3<T>{}, tol));
  if constexpr (!fixed_type<T>()) {
    mat3<T> nan_m = mat3<T>::identity();
    nan_m(1, 1) = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(is_rotation(nan_m, tol));
  }
}

TYPED_TEST(MatTest, OrthonormalizeRepairsDriftedRotation) {
  using T = TypeParam;
  rng r(34);
  // Drift of 1e-3 per entry (q2_14 only resolves 6e-5, so the drift is representable in every type).
  ld worst_dist = 0;
  for (int n = 0; n < 1000; ++n) {
    const qld q = r.unit_quat();
    const mat3<T> exact = rot<T>(q);
    mat3<T> drifted = exact;
    for (int i = 0; i < 9; ++i) drifted.m[i] = from_ld<T>(to_ld(drifted.m[i]) + r.uniform(-1e-3L, 1e-3L));
    const result<mat3<T>> o = orthonormalize(drifted);
    ASSERT_TRUE(o.ok());
    EXPECT_TRUE(is_rotation(o.value, from_ld<T>(16 * unit<T>())));
    worst_dist = std::fmax(worst_dist, mdiff(o.value, exact));
  }
  // The repaired matrix stays within the drift's size of the original rotation.
  EXPECT_LE(worst_dist, 4e-3L);
}

TYPED_TEST(MatTest, OrthonormalizeRejectsDegenerateMatrices) {
  using T = TypeParam;
  const result<mat3<T>> z = orthonormalize(mat3<T>{});
  EXPECT_EQ(z.code, status::not_rotation);
  EXPECT_EQ(z.value, mat3<T>::identity());
  const mat3<T> parallel = mat3<T>::from_rows(T(1), T(1), T(0), T(0), T(0), T(0), T(0), T(0), T(1));
  EXPECT_EQ(orthonormalize(parallel).code, status::not_rotation);
  const mat3<T> reflection = mat3<T>::from_rows(T(-1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1));
  EXPECT_EQ(orthonormalize(reflection).code, status::not_rotation);
  const result<mat3<T>> id = orthonormalize(mat3<T>::identity());
  ASSERT_TRUE(id.ok());
  EXPECT_EQ(id.value, mat3<T>::identity());
}

}  // namespace
