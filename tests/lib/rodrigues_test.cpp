// rodrigues.hpp: the vector and matrix forms of Rodrigues' formula agree with the quaternion rotation and with a
// long double reference, typed over the five scalars.
#include <qorient/quat.hpp>
#include <qorient/rodrigues.hpp>

#include "rotation_support.hpp"

namespace {

using namespace qorient;
using namespace qtest;

template <typename T>
class RodriguesTest : public ::testing::Test {};
TYPED_TEST_SUITE(RodriguesTest, Scalars, ScalarNames);

constexpr ld kPi = 3.14159265358979323846264338327950288L;

vld rodrigues_ld(vld v, vld n, ld t) {
  const ld l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  n = {n.x / l, n.y / l, n.z / l};
  const ld c = std::cos(t), s = std::sin(t), d = v.x * n.x + v.y * n.y + v.z * n.z;
  const vld nv{n.y * v.z - n.z * v.y, n.z * v.x - n.x * v.z, n.x * v.y - n.y * v.x};
  return {c * v.x + s * nv.x + (1 - c) * d * n.x, c * v.y + s * nv.y + (1 - c) * d * n.y,
          c * v.z + s * nv.z + (1 - c) * d * n.z};
}

// Angles: zero, near-identity, ordinary, near pi, exactly pi (as the angle type rounds it).
const ld kAngles[] = {0.0L, 1e-7L, -1e-7L, 0.3L, -2.0L, kPi - 1e-6L, kPi};

TYPED_TEST(RodriguesTest, SkewMatrixIsTheCrossProduct) {
  using T = TypeParam;
  rng r(41);
  for (int n = 0; n < 1000; ++n) {
    const vec3<T> a = random_vec<T>(r), b = random_vec<T>(r);
    EXPECT_EQ(skew(a) * b, cross(a, b));
  }
}

TYPED_TEST(RodriguesTest, VectorFormMatchesReference) {
  using T = TypeParam;
  using A = angle_t<T>;
  rng r(42);
  ld worst = 0;
  auto check = [&](vec3<T> v, vec3<T> n, A t) {
    const result<vec3<T>> out = rodrigues(v, n, t);
    ASSERT_TRUE(out.ok());
    worst = std::fmax(worst, vdiff(to_ld(out.value), rodrigues_ld(to_ld(v), to_ld(n), to_ld(t))));
  };
  for (ld t : kAngles) check(random_vec<T>(r), random_vec<T>(r), from_ld<A>(t));
  for (int k = 0; k < kRandom / 10; ++k)
    check(random_vec<T>(r), random_vec<T>(r), from_ld<A>(r.uniform(-kPi, kPi)));
  // sin/cos (1 unit each, doubled through the half angle), normalised axis (1 unit), one rounding per sum.
  EXPECT_LE(worst, 6 * unit<T>() + 2 * angle_unit<T>()) << double(worst / unit<T>());
}

TYPED_TEST(RodriguesTest, RotateEqualsMatrixEqualsRodrigues) {
  using T = TypeParam;
  using A = angle_t<T>;
  rng r(43);
  ld w_rot = 0, w_mat = 0;
  auto check = [&](vec3<T> v, vec3<T> n, A t) {
    const result<quat<T>> q = from_axis_angle(n, t);
    ASSERT_TRUE(q.ok());
    const vld a = to_ld(rotate(q.value, v));
    const vld b = to_ld(to_mat3(q.value) * v);
    const vld c = to_ld(rodrigues(v, n, t).value);
    const vld d = to_ld(rodrigues_matrix(n, t).value * v);
    w_rot = std::fmax(w_rot, std::fmax(vdiff(a, c), vdiff(b, c)));
    w_mat = std::fmax(w_mat, vdiff(c, d));
  };
  for (ld t : kAngles) check(random_vec<T>(r), random_vec<T>(r), from_ld<A>(t));
  for (int k = 0; k < kRandom / 10; ++k)
    check(random_vec<T>(r), random_vec<T>(r), from_ld<A>(r.uniform(-kPi, kPi)));
  EXPECT_LE(w_rot, 12 * unit<T>() + 2 * angle_unit<T>()) << double(w_rot / unit<T>());
  EXPECT_LE(w_mat, 8 * unit<T>()) << double(w_mat / unit<T>());
}

TYPED_TEST(RodriguesTest, MatrixIsTheQuaternionMatrix) {
  using T = TypeParam;
  using A = angle_t<T>;
  rng r(44);
  ld worst = 0;
  for (int k = 0; k < kRandom / 10; ++k) {
    const vec3<T> n = random_vec<T>(r);
    const A t = from_ld<A>(r.uniform(-kPi, kPi));
    const result<mat3<T>> m = rodrigues_matrix(n, t);
    ASSERT_TRUE(m.ok());
    worst = std::fmax(worst, mdiff(m.value, to_mat3(from_axis_angle(n, t).value)));
    ASSERT_TRUE(is_rotation(m.value, from_ld<T>(12 * unit<T>())));
  }
  EXPECT_LE(worst, 8 * unit<T>()) << double(worst / unit<T>());
}

TYPED_TEST(RodriguesTest, BadAxisOrAngleReportsStatus) {
  using T = TypeParam;
  const vec3<T> v{T(0.5), T(0.25), T(0)};
  const result<vec3<T>> a = rodrigues(v, vec3<T>::zero(), angle_t<T>(1));
  EXPECT_EQ(a.code, status::zero_length);
  EXPECT_EQ(a.value, v);
  const result<mat3<T>> m = rodrigues_matrix(vec3<T>::zero(), angle_t<T>(1));
  EXPECT_EQ(m.code, status::zero_length);
  EXPECT_EQ(m.value, mat3<T>::identity());
  if constexpr (!fixed_type<T>()) {
    const result<vec3<T>> n = rodrigues(v, vec3<T>::unit_x(), std::numeric_limits<T>::quiet_NaN());
    EXPECT_EQ(n.code, status::not_finite);
    EXPECT_EQ(n.value, v);
    EXPECT_EQ(rodrigues_matrix(vec3<T>::unit_x(), std::numeric_limits<T>::infinity()).code, status::not_finite);
  }
}

TYPED_TEST(RodriguesTest, HalfTurnAboutZNegatesXAndY) {
  using T = TypeParam;
  const result<vec3<T>> a = rodrigues(vec3<T>{T(0.5), T(-0.25), T(0.75)}, vec3<T>::unit_z(), scalar_traits<T>::pi());
  ASSERT_TRUE(a.ok());
  EXPECT_LE(vdiff(to_ld(a.value), vld{-0.5L, 0.25L, 0.75L}), 2 * unit<T>());
}

}  // namespace
