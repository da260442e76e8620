// vec.hpp: arithmetic, dot, cross, norm, normalize (status on zero length), typed over the five scalars.
#include <qorient/vec.hpp>

#include "rotation_support.hpp"

namespace {

using namespace qorient;
using namespace qtest;

template <typename T>
class VecTest : public ::testing::Test {};
TYPED_TEST_SUITE(VecTest, Scalars, ScalarNames);

TYPED_TEST(VecTest, ArithmeticIsComponentwise) {
  using T = TypeParam;
  const vec3<T> a{T(0.5), T(-0.25), T(1)}, b{T(0.25), T(0.75), T(-0.5)};
  EXPECT_EQ(a + b, (vec3<T>{T(0.75), T(0.5), T(0.5)}));
  EXPECT_EQ(a - b, (vec3<T>{T(0.25), T(-1), T(1.5)}));
  EXPECT_EQ(-a, (vec3<T>{T(-0.5), T(0.25), T(-1)}));
  EXPECT_EQ(a * T(0.5), (vec3<T>{T(0.25), T(-0.125), T(0.5)}));
  EXPECT_EQ(T(0.5) * a, a * T(0.5));
  vec3<T> c = a;
  c += b;
  c -= b;
  EXPECT_EQ(c, a);
  EXPECT_EQ(a[0], a.x);
  EXPECT_EQ(a[1], a.y);
  EXPECT_EQ(a[2], a.z);
}

TYPED_TEST(VecTest, CrossIsRightHandedAndAnticommutative) {
  using T = TypeParam;
  const vec3<T> x = vec3<T>::unit_x(), y = vec3<T>::unit_y(), z = vec3<T>::unit_z();
  EXPECT_EQ(cross(x, y), z);
  EXPECT_EQ(cross(y, z), x);
  EXPECT_EQ(cross(z, x), y);
  EXPECT_EQ(cross(y, x), -z);
  rng r(21);
  for (int n = 0; n < 1000; ++n) {
    const vec3<T> a = random_vec<T>(r), b = random_vec<T>(r);
    EXPECT_EQ(cross(a, b), -cross(b, a));
  }
}

TYPED_TEST(VecTest, DotAndCrossMatchLongDoubleReference) {
  using T = TypeParam;
  rng r(22);
  ld wd = 0, wc = 0;
  for (int n = 0; n < kRandom; ++n) {
    const vec3<T> a = random_vec<T>(r), b = random_vec<T>(r);
    const vld la = to_ld(a), lb = to_ld(b);
    wd = std::fmax(wd, std::fabs(to_ld(dot(a, b)) - (la.x * lb.x + la.y * lb.y + la.z * lb.z)));
    const vld c{la.y * lb.z - la.z * lb.y, la.z * lb.x - la.x * lb.z, la.x * lb.y - la.y * lb.x};
    wc = std::fmax(wc, vdiff(to_ld(cross(a, b)), c));
  }
  // Fixed: one rounding of the exact sum (0.5 LSB). Float: three products and two sums.
  const ld bound = fixed_type<T>() ? unit<T>() / 2 : 2 * unit<T>();
  EXPECT_LE(wd, bound) << double(wd / unit<T>());
  EXPECT_LE(wc, bound) << double(wc / unit<T>());
}

TYPED_TEST(VecTest, NormIsCorrectlyRoundedInFixedPoint) {
  using T = TypeParam;
  rng r(23);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const vld u = r.unit_vec();
    const ld s = r.uniform(0.01L, 1.1L);
    const vec3<T> v = from_ld<T>(vld{u.x * s, u.y * s, u.z * s});
    const vld l = to_ld(v);
    worst = std::fmax(worst, std::fabs(to_ld(norm(v)) - std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z)));
    EXPECT_EQ(squared_norm(v), dot(v, v));
  }
  EXPECT_LE(worst, fixed_type<T>() ? unit<T>() / 2 : 2 * unit<T>()) << double(worst / unit<T>());
}

TYPED_TEST(VecTest, NormalizeGivesUnitLength) {
  using T = TypeParam;
  rng r(24);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const vld u = r.unit_vec();
    const ld s = r.uniform(0.05L, 1.5L);
    const vec3<T> v = from_ld<T>(vld{u.x * s, u.y * s, u.z * s});
    const result<vec3<T>> nv = normalize(v);
    ASSERT_TRUE(nv.ok());
    const vld l = to_ld(v);
    const ld len = std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
    worst = std::fmax(worst, vdiff(to_ld(nv.value), vld{l.x / len, l.y / len, l.z / len}));
  }
  EXPECT_LE(worst, fixed_type<T>() ? unit<T>() : 2 * unit<T>()) << double(worst / unit<T>());
}

TYPED_TEST(VecTest, NormalizeOfTinyAndLargeVectors) {
  using T = TypeParam;
  const T tiny = fixed_type<T>() ? scalar_traits<T>::epsilon() : from_ld<T>(1e-30L);
  const result<vec3<T>> a = normalize(vec3<T>{tiny, T(0), tiny});
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(double(to_ld(a.value.x)), std::sqrt(0.5), double(unit<T>()));
  EXPECT_NEAR(double(to_ld(a.value.z)), std::sqrt(0.5), double(unit<T>()));
  const T big = std::numeric_limits<T>::max();
  const result<vec3<T>> b = normalize(vec3<T>{big, big, -big});
  ASSERT_TRUE(b.ok());
  EXPECT_NEAR(double(to_ld(b.value.y)), 1 / std::sqrt(3.0), double(unit<T>()));
  EXPECT_NEAR(double(to_ld(b.value.z)), -1 / std::sqrt(3.0), double(unit<T>()));
  const result<vec3<T>> c = normalize(vec3<T>{std::numeric_limits<T>::lowest(), T(0), T(0)});
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.value, -vec3<T>::unit_x());
}

TYPED_TEST(VecTest, NormalizeZeroReportsZeroLength) {
  using T = TypeParam;
  const result<vec3<T>> z = normalize(vec3<T>::zero());
  EXPECT_FALSE(z.ok());
  EXPECT_EQ(z.code, status::zero_length);
  EXPECT_EQ(z.value, vec3<T>::zero());
  if constexpr (!fixed_type<T>()) {
    const result<vec3<T>> n = normalize(vec3<T>{std::numeric_limits<T>::quiet_NaN(), T(1), T(0)});
    EXPECT_EQ(n.code, status::not_finite);
    EXPECT_EQ(n.value, vec3<T>::zero());
  }
}

TYPED_TEST(VecTest, FixedArithmeticSaturatesInsteadOfWrapping) {
  using T = TypeParam;
  if constexpr (fixed_type<T>()) {
    const T big = std::numeric_limits<T>::max();
    const vec3<T> a{big, big, big};
    EXPECT_EQ((a + a).x, big);
    EXPECT_EQ(squared_norm(a), big);
  }
}

}  // namespace
