// Tests of qorient::fixed (fixed.hpp): conversions, arithmetic rounding and saturation, limits.
#include <qorient/fixed.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace {

using namespace qorient;

template <typename T>
class FixedTest : public ::testing::Test {};
using FixedTypes = ::testing::Types<q1_15, q2_14, q3_13, q1_31, q2_30, q3_29, q16_16>;
TYPED_TEST_SUITE(FixedTest, FixedTypes);

template <typename T>
long double scale() {
  return std::ldexp(1.0L, int(T::frac_bits));
}
template <typename T>
long double value(T v) {
  return static_cast<long double>(v.raw()) / scale<T>();
}
template <typename T>
using S = typename T::storage_type;
template <typename T>
constexpr std::int64_t raw_max() {
  return std::numeric_limits<S<T>>::max();
}
template <typename T>
constexpr std::int64_t raw_min() {
  return std::numeric_limits<S<T>>::lowest();
}

// Round to nearest, ties away from zero, then clamp: the documented rule, computed independently in long double.
template <typename T>
std::int64_t expected_raw(long double exact_scaled) {
  const long double r = std::round(exact_scaled);  // std::round: ties away from zero
  if (r > static_cast<long double>(raw_max<T>())) return raw_max<T>();
  if (r < static_cast<long double>(raw_min<T>())) return raw_min<T>();
  return static_cast<std::int64_t>(r);
}

template <typename T>
std::vector<std::int64_t> sample_raws() {
  std::vector<std::int64_t> v = {0, 1, -1, 2, -2, raw_max<T>(), raw_min<T>(), raw_max<T>() - 1, raw_min<T>() + 1};
  const std::int64_t one = std::int64_t(1) << T::frac_bits;
  for (std::int64_t d : {one, -one, one / 2, -one / 2, one - 1, -one + 1}) {
    if (d <= raw_max<T>() && d >= raw_min<T>()) v.push_back(d);
  }
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<std::int64_t> dist(raw_min<T>(), raw_max<T>());
  for (int i = 0; i < 4000; ++i) v.push_back(dist(rng));
  std::uniform_int_distribution<std::int64_t> small(-4096, 4096);
  for (int i = 0; i < 1000; ++i) v.push_back(small(rng));
  return v;
}

TYPED_TEST(FixedTest, DefaultIsZeroAndRawRoundTrips) {
  using T = TypeParam;
  EXPECT_EQ(T().raw(), 0);
  for (std::int64_t r : sample_raws<T>()) EXPECT_EQ(T::from_raw(static_cast<S<T>>(r)).raw(), r);
}

TYPED_TEST(FixedTest, FromDoubleRoundsToNearestTiesAwayAndSaturates) {
  using T = TypeParam;
  std::mt19937_64 rng(7);
  const long double range = std::ldexp(1.0L, int(T::int_bits) - 1);
  std::uniform_real_distribution<double> dist(-1.5 * double(range), 1.5 * double(range));
  for (int i = 0; i < 20000; ++i) {
    const double d = dist(rng);
    EXPECT_EQ(T(d).raw(), expected_raw<T>(static_cast<long double>(d) * scale<T>())) << d;
  }
  // Exact ties: half an LSB rounds away from zero.
  const double half_lsb = std::ldexp(1.0, -int(T::frac_bits) - 1);
  EXPECT_EQ(T(half_lsb).raw(), 1);
  EXPECT_EQ(T(-half_lsb).raw(), -1);
  EXPECT_EQ(T(3 * half_lsb).raw(), 2);
  EXPECT_EQ(T(half_lsb * 0.99).raw(), 0);
  EXPECT_EQ(T(1e30).raw(), raw_max<T>());
  EXPECT_EQ(T(-1e30).raw(), raw_min<T>());
  EXPECT_EQ(T(std::numeric_limits<double>::infinity()).raw(), raw_max<T>());
  EXPECT_EQ(T(-std::numeric_limits<double>::infinity()).raw(), raw_min<T>());
  EXPECT_EQ(T(std::numeric_limits<double>::quiet_NaN()).raw(), 0);
  EXPECT_EQ(T(0.0f).raw(), 0);
}

TYPED_TEST(FixedTest, ToFloatIsExactOrCorrectlyRounded) {
  using T = TypeParam;
  for (std::int64_t r : sample_raws<T>()) {
    const T v = T::from_raw(static_cast<S<T>>(r));
    EXPECT_EQ(static_cast<double>(v), static_cast<double>(value(v)));
    EXPECT_EQ(static_cast<float>(v), static_cast<float>(value(v)));
  }
}

TYPED_TEST(FixedTest, IntegersConvertExactlyOrSaturate) {
  using T = TypeParam;
  const std::int64_t hi = raw_max<T>() >> T::frac_bits;
  EXPECT_EQ(T(0).raw(), 0);
  if (hi >= 1) EXPECT_EQ(T(1).raw(), std::int64_t(1) << T::frac_bits);
  else EXPECT_EQ(T(1).raw(), raw_max<T>());
  EXPECT_EQ(T(hi + 1).raw(), raw_max<T>());
  EXPECT_EQ(T(1000000).raw(), raw_max<T>());
  EXPECT_EQ(T(-1000000).raw(), raw_min<T>());
  EXPECT_EQ(T(static_cast<unsigned long long>(-1)).raw(), raw_max<T>());
  EXPECT_EQ(T(-1).raw(), -(std::int64_t(1) << T::frac_bits));
}

TYPED_TEST(FixedTest, ToIntegerTruncatesTowardZero) {
  using T = TypeParam;
  for (std::int64_t r : sample_raws<T>()) {
    const T v = T::from_raw(static_cast<S<T>>(r));
    EXPECT_EQ(static_cast<long long>(v), static_cast<long long>(std::trunc(value(v)))) << r;
    EXPECT_EQ(static_cast<int>(v), static_cast<int>(std::trunc(value(v))));
  }
  EXPECT_EQ(static_cast<unsigned>(T(-1.5)), 0u);
  EXPECT_EQ(static_cast<std::int8_t>(T::max_value()), static_cast<std::int8_t>(std::min<long double>(127, std::trunc(value(T::max_value())))));
}

TYPED_TEST(FixedTest, AddSubtractSaturate) {
  using T = TypeParam;
  const auto raws = sample_raws<T>();
  for (std::size_t i = 0; i + 1 < raws.size(); ++i) {
    const T a = T::from_raw(static_cast<S<T>>(raws[i]));
    const T b = T::from_raw(static_cast<S<T>>(raws[i + 1]));
    EXPECT_EQ((a + b).raw(), expected_raw<T>(static_cast<long double>(raws[i] + raws[i + 1])));
    EXPECT_EQ((a - b).raw(), expected_raw<T>(static_cast<long double>(raws[i] - raws[i + 1])));
  }
  EXPECT_EQ((T::max_value() + T::from_raw(S<T>(1))).raw(), raw_max<T>());
  EXPECT_EQ((T::lowest_value() - T::from_raw(S<T>(1))).raw(), raw_min<T>());
  EXPECT_EQ((-T::lowest_value()).raw(), raw_max<T>());
  EXPECT_EQ((-T::max_value()).raw(), -raw_max<T>());
}

TYPED_TEST(FixedTest, MultiplyRoundsOnceToNearestAndSaturates) {
  using T = TypeParam;
  const auto raws = sample_raws<T>();
  for (std::size_t i = 0; i + 1 < raws.size(); ++i) {
    const T a = T::from_raw(static_cast<S<T>>(raws[i]));
    const T b = T::from_raw(static_cast<S<T>>(raws[i + 1]));
    // The exact product of two raws fits in long double's 64-bit mantissa.
    const long double exact = static_cast<long double>(raws[i]) * static_cast<long double>(raws[i + 1]) / scale<T>();
    EXPECT_EQ((a * b).raw(), expected_raw<T>(exact)) << raws[i] << " * " << raws[i + 1];
  }
  EXPECT_EQ((T::lowest_value() * T::lowest_value()).raw(), raw_max<T>());
}

TYPED_TEST(FixedTest, DivideRoundsToNearestAndDefinesDivisionByZero) {
  using T = TypeParam;
  const auto raws = sample_raws<T>();
  for (std::size_t i = 0; i + 1 < raws.size(); ++i) {
    if (raws[i + 1] == 0) continue;
    const T a = T::from_raw(static_cast<S<T>>(raws[i]));
    const T b = T::from_raw(static_cast<S<T>>(raws[i + 1]));
    const long double exact = static_cast<long double>(raws[i]) * scale<T>() / static_cast<long double>(raws[i + 1]);
    const std::int64_t want = expected_raw<T>(exact);
    // long double division is correctly rounded to 64 bits, so an exact half is representable: compare directly.
    EXPECT_EQ((a / b).raw(), want) << raws[i] << " / " << raws[i + 1];
  }
  EXPECT_EQ((T::from_raw(S<T>(1)) / T()).raw(), raw_max<T>());
  EXPECT_EQ((-T::from_raw(S<T>(1)) / T()).raw(), raw_min<T>());
  EXPECT_EQ((T() / T()).raw(), 0);
}

TYPED_TEST(FixedTest, ComparisonsFollowValues) {
  using T = TypeParam;
  const auto raws = sample_raws<T>();
  for (std::size_t i = 0; i + 1 < raws.size(); ++i) {
    const T a = T::from_raw(static_cast<S<T>>(raws[i]));
    const T b = T::from_raw(static_cast<S<T>>(raws[i + 1]));
    EXPECT_EQ(a < b, raws[i] < raws[i + 1]);
    EXPECT_EQ(a <= b, raws[i] <= raws[i + 1]);
    EXPECT_EQ(a > b, raws[i] > raws[i + 1]);
    EXPECT_EQ(a >= b, raws[i] >= raws[i + 1]);
    EXPECT_EQ(a == b, raws[i] == raws[i + 1]);
    EXPECT_EQ(a != b, raws[i] != raws[i + 1]);
  }
}

TYPED_TEST(FixedTest, ConversionBetweenFormatsRoundsAndSaturates) {
  using T = TypeParam;
  for (std::int64_t r : sample_raws<T>()) {
    const T v = T::from_raw(static_cast<S<T>>(r));
    const long double x = value(v);
    EXPECT_EQ(q2_30(v).raw(), expected_raw<q2_30>(x * scale<q2_30>()));
    EXPECT_EQ(q16_16(v).raw(), expected_raw<q16_16>(x * scale<q16_16>()));
    EXPECT_EQ(q2_14(v).raw(), expected_raw<q2_14>(x * scale<q2_14>()));
    EXPECT_EQ(q1_31(v).raw(), expected_raw<q1_31>(x * scale<q1_31>()));
  }
}

TYPED_TEST(FixedTest, NumericLimitsDescribeTheFormat) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  static_assert(L::is_specialized && L::is_signed && !L::is_integer && L::is_exact && L::is_bounded, "");
  EXPECT_EQ(L::max().raw(), raw_max<T>());
  EXPECT_EQ(L::lowest().raw(), raw_min<T>());
  EXPECT_EQ(L::min().raw(), 1);
  EXPECT_EQ(L::epsilon().raw(), 1);
  EXPECT_EQ(int(T::int_bits + T::frac_bits), L::digits + 1);
}

TEST(FixedTraits, AngleTypeHoldsPi) {
  static_assert(std::is_same<angle_t<q2_30>, q3_29>::value, "");
  static_assert(std::is_same<angle_t<q1_31>, q3_29>::value, "");
  static_assert(std::is_same<angle_t<q2_14>, q3_13>::value, "");
  static_assert(std::is_same<angle_t<q1_15>, q3_13>::value, "");
  static_assert(std::is_same<angle_t<q16_16>, q16_16>::value, "");
  static_assert(std::is_same<angle_t<float>, float>::value, "");
  EXPECT_NEAR(static_cast<double>(scalar_traits<q2_30>::pi()), 3.14159265358979, 2e-9);
  EXPECT_NEAR(static_cast<double>(scalar_traits<q2_14>::pi()), 3.14159265358979, 1.3e-4);
  EXPECT_NEAR(static_cast<double>(scalar_traits<q16_16>::pi()), 3.14159265358979, 1e-5);
}

TEST(FixedConstexpr, ArithmeticIsUsableInConstantExpressions) {
  constexpr q2_30 a(0.5);
  constexpr q2_30 b = a * a + a / q2_30(2.0) - q2_30(0.25);
  static_assert(b.raw() == (1 << 28), "0.25 + 0.25 - 0.25");
  static_assert(q16_16(3).raw() == 3 * 65536, "");
  EXPECT_EQ(b.raw(), 1 << 28);
}

}  // namespace
