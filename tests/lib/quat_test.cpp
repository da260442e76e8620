// quat.hpp: Hamilton product, conjugate/inverse, normalize, rotate, matrices, axis-angle, exp/log/pow,
// angle_between, rotation_between, typed over float, double, q2_30, q2_14, q16_16.
#include <qorient/quat.hpp>

#include <array>
#include <cstdint>
#include <utility>

#include "rotation_support.hpp"

namespace {

using namespace qorient;
using namespace qtest;

__extension__ typedef __int128 i128;  // exact references for the fixed products (GCC, Clang)

template <typename T>
class QuatTest : public ::testing::Test {};
TYPED_TEST_SUITE(QuatTest, Scalars, ScalarNames);

// The special inputs every property is checked on, besides the random ones.
template <typename T>
std::vector<qld> special_quats() {
  const ld tiny = 1e-7L, pi = 3.14159265358979323846264338327950288L;
  std::vector<qld> v = {
      {1, 0, 0, 0},
      {0, 1, 0, 0},
      {0, 0, 1, 0},
      {0, 0, 0, 1},                                   // exactly pi about each axis
      axis_angle_ld({1, 2, 3}, tiny),                 // near identity
      axis_angle_ld({-3, 1, 2}, pi - tiny),           // near pi
      axis_angle_ld({0.3L, -0.5L, 0.8L}, pi),         // exactly pi, oblique axis
      axis_angle_ld({1, 1, 1}, pi - 1e-4L),
      {std::sqrt(0.5L), 0, std::sqrt(0.5L), 0},       // 90 deg about y
      {0.5L, 0.5L, 0.5L, 0.5L},
      {0.5L, -0.5L, 0.5L, -0.5L},
  };
  return v;
}

TYPED_TEST(QuatTest, UnitProductsFollowHamilton) {
  using T = TypeParam;
  const quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  const quat<T> minus_one{T(-1), T(0), T(0), T(0)};
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(i * i, minus_one);
  EXPECT_EQ(j * j, minus_one);
  EXPECT_EQ(k * k, minus_one);
  EXPECT_EQ(i * j * k, minus_one);
}

TYPED_TEST(QuatTest, ProductMatchesLongDoubleReference) {
  using T = TypeParam;
  rng r(1);
  ld worst = 0;
  auto check = [&](quat<T> a, quat<T> b) {
    worst = std::fmax(worst, qdiff(to_ld(a * b), mul(to_ld(a), to_ld(b))));
  };
  const auto sp = special_quats<T>();
  for (const qld& a : sp)
    for (const qld& b : sp) check(from_ld<T>(a), from_ld<T>(b));
  for (int n = 0; n < kRandom; ++n) check(random_quat<T>(r), random_quat<T>(r));
  EXPECT_LE(worst, product_tol<T>()) << "worst " << double(worst / unit<T>()) << " units";
}

// Fixed only: every raw input, unit or not, up to lowest() and max(): the product is the exact sum of each
// component's four products rounded once (ties away from zero) and saturated. Covers both code paths of the fixed
// product (plain sums when the right operand's |b|_1 is small, sum_products otherwise) and their boundary.
TYPED_TEST(QuatTest, FixedProductIsExactSumRoundedOnceOverTheWholeRange) {
  using T = TypeParam;
  if constexpr (scalar_traits<T>::is_fixed) {
    using S = typename T::storage_type;
    constexpr unsigned F = T::frac_bits;
    auto exact = [](i128 s) -> S {
      const i128 half = i128(1) << (F - 1), one = i128(1) << F;
      const i128 q = s >= 0 ? (s + half) / one : -((-s + half) / one);
      if (q > std::numeric_limits<S>::max()) return std::numeric_limits<S>::max();
      if (q < std::numeric_limits<S>::lowest()) return std::numeric_limits<S>::lowest();
      return static_cast<S>(q);
    };
    auto check = [&](quat<T> a, quat<T> b) {
      auto p = [](T u, T v) { return i128(u.raw()) * i128(v.raw()); };
      const S w = exact(p(a.w, b.w) - p(a.x, b.x) - p(a.y, b.y) - p(a.z, b.z));
      const S x = exact(p(a.w, b.x) + p(a.x, b.w) + p(a.y, b.z) - p(a.z, b.y));
      const S y = exact(p(a.w, b.y) - p(a.x, b.z) + p(a.y, b.w) + p(a.z, b.x));
      const S z = exact(p(a.w, b.z) + p(a.x, b.y) - p(a.y, b.x) + p(a.z, b.w));
      const quat<T> c = a * b;
      ASSERT_EQ(c.w.raw(), w);
      ASSERT_EQ(c.x.raw(), x);
      ASSERT_EQ(c.y.raw(), y);
      ASSERT_EQ(c.z.raw(), z);
    };
    const S lo = std::numeric_limits<S>::lowest(), hi = std::numeric_limits<S>::max();
    const S edge[] = {lo, S(lo + 1), S(-1), S(0), S(1), S(hi - 1), hi, S(hi / 2), S(hi / 2 + 1), S(lo / 2)};
    std::mt19937_64 g(21);
    auto any = [&] { return static_cast<S>(static_cast<std::make_unsigned_t<S>>(g())); };
    auto pick = [&] { return g() % 3 == 0 ? edge[g() % 10] : any(); };
    auto q = [&](auto f) { return quat<T>{T::from_raw(f()), T::from_raw(f()), T::from_raw(f()), T::from_raw(f())}; };
    // |b|_1 on both sides of 4.0 (2^n raw for n-bit storage): random magnitudes scaled to a random L1 norm.
    auto near_l1 = [&](double l1) {
      const double u[4] = {double(g() % 1000) + 1, double(g() % 1000) + 1, double(g() % 1000) + 1,
                           double(g() % 1000) + 1};
      const double sum = u[0] + u[1] + u[2] + u[3], full = std::ldexp(1.0, 8 * int(sizeof(S)));
      S r[4];
      for (int i = 0; i < 4; ++i) {
        const double v = std::fmin(u[i] / sum * l1 * full, double(hi));
        r[i] = static_cast<S>(g() % 2 ? v : -v);
      }
      return quat<T>{T::from_raw(r[0]), T::from_raw(r[1]), T::from_raw(r[2]), T::from_raw(r[3])};
    };
    for (int n = 0; n < 200000; ++n) {
      check(q(pick), q(pick));
      check(q(pick), near_l1(0.999 + 0.002 * double(g() % 1000) / 1000.0));
    }
    // Exact ties (+-0.5 LSB and +-1.5 LSB) round away from zero in every component.
    const S t1 = S(S(1) << (F / 2)), t2 = S(S(1) << (F - 1 - F / 2)), z0 = 0;
    for (S sa : {S(1), S(-1), S(3), S(-3)})
      for (S sb : {S(1), S(-1)}) {
        const T a = T::from_raw(S(sa * t1)), b = T::from_raw(S(sb * t2)), o = T::from_raw(z0);
        check(quat<T>{a, o, o, o}, quat<T>{b, o, o, o});
        check(quat<T>{o, a, o, o}, quat<T>{o, b, o, o});
        check(quat<T>{o, a, o, o}, quat<T>{o, o, b, o});
        check(quat<T>{o, o, a, o}, quat<T>{o, b, o, o});
        check(quat<T>{a, o, o, o}, quat<T>{o, o, o, b});
      }
    for (S a : edge)
      for (S b : edge) {
        check(quat<T>{T::from_raw(a), T::from_raw(a), T::from_raw(a), T::from_raw(a)},
              quat<T>{T::from_raw(b), T::from_raw(b), T::from_raw(b), T::from_raw(b)});
        check(quat<T>{T::from_raw(a), T::from_raw(b), T::from_raw(a), T::from_raw(b)},
              quat<T>{T::from_raw(b), T::from_raw(a), T::from_raw(b == lo ? hi : S(-b)), T::from_raw(a)});
      }
  }
}

TYPED_TEST(QuatTest, RuntimeProductEqualsConstantEvaluatedProduct) {
  using T = TypeParam;
  // float multiplies with SIMD at run time and with the scalar formula in constant evaluation: bit-identical.
  constexpr quat<T> a{T(0.5), T(-0.25), T(0.625), T(0.546875)};
  constexpr quat<T> b{T(0.125), T(0.875), T(-0.375), T(0.28125)};
  constexpr quat<T> c = a * b;
  volatile int k = 0;  // keeps the run-time product out of constant folding
  const quat<T> ra = k == 0 ? a : b, rb = k == 0 ? b : a;
  EXPECT_EQ(ra * rb, c);
  rng r(18);
  for (int n = 0; n < 1000; ++n) {
    const quat<T> x = random_quat<T>(r), y = random_quat<T>(r);
    const qld p = mul(to_ld(x), to_ld(y));
    EXPECT_LE(qdiff(to_ld(x * y), p), product_tol<T>());
  }
}

// float rotate and to_mat3 (like the product) run SIMD code at run time and the scalar formula in constant
// evaluation: both must give bit-identical results, over inputs of all signs and magnitudes (not only unit).
struct simd_case {
  quat<float> q;
  vec3<float> v;
};
constexpr float lcg_float(unsigned& s) {
  s = s * 1664525u + 1013904223u;
  return float(int(s >> 8) - (1 << 23)) / float(1 << 22);  // in [-2, 2), 22 fraction bits
}
constexpr std::array<simd_case, 64> simd_cases() {
  std::array<simd_case, 64> c{};
  unsigned s = 7;
  for (auto& e : c) {
    e.q = {lcg_float(s), lcg_float(s), lcg_float(s), lcg_float(s)};
    e.v = {lcg_float(s) * 3.0f, lcg_float(s), lcg_float(s) * 0.5f};
  }
  return c;
}
constexpr std::array<simd_case, 64> k_simd_cases = simd_cases();
template <std::size_t... I>
constexpr std::array<vec3<float>, sizeof...(I)> const_rotates(std::index_sequence<I...>) {
  return {rotate(k_simd_cases[I].q, k_simd_cases[I].v)...};
}
template <std::size_t... I>
constexpr std::array<mat3<float>, sizeof...(I)> const_mats(std::index_sequence<I...>) {
  return {to_mat3(k_simd_cases[I].q)...};
}
template <std::size_t... I>
constexpr std::array<quat<float>, sizeof...(I)> const_products(std::index_sequence<I...>) {
  return {(k_simd_cases[I].q * k_simd_cases[(I + 1) % sizeof...(I)].q)...};
}

TEST(QuatFloat, RuntimeRotateAndMatrixEqualConstantEvaluated) {
  constexpr auto seq = std::make_index_sequence<64>();
  constexpr std::array<vec3<float>, 64> rot = const_rotates(seq);
  constexpr std::array<mat3<float>, 64> mat = const_mats(seq);
  constexpr std::array<quat<float>, 64> prod = const_products(seq);
  volatile unsigned salt = 0;  // keeps the run-time calls out of constant folding
  for (std::size_t i = 0; i < 64; ++i) {
    const quat<float> q = k_simd_cases[(i + salt) % 64].q;
    const vec3<float> v = k_simd_cases[(i + salt) % 64].v;
    const vec3<float> r = rotate(q, v);
    EXPECT_EQ(__builtin_bit_cast(std::uint32_t, r.x), __builtin_bit_cast(std::uint32_t, rot[i].x)) << i;
    EXPECT_EQ(__builtin_bit_cast(std::uint32_t, r.y), __builtin_bit_cast(std::uint32_t, rot[i].y)) << i;
    EXPECT_EQ(__builtin_bit_cast(std::uint32_t, r.z), __builtin_bit_cast(std::uint32_t, rot[i].z)) << i;
    const mat3<float> m = to_mat3(q);
    for (int k = 0; k < 9; ++k)
      EXPECT_EQ(__builtin_bit_cast(std::uint32_t, m.m[k]), __builtin_bit_cast(std::uint32_t, mat[i].m[k])) << i;
    const quat<float> p = q * k_simd_cases[(i + 1 + salt) % 64].q;
    EXPECT_EQ(__builtin_bit_cast(std::uint32_t, p.w), __builtin_bit_cast(std::uint32_t, prod[i].w)) << i;
    EXPECT_EQ(__builtin_bit_cast(std::uint32_t, p.x), __builtin_bit_cast(std::uint32_t, prod[i].x)) << i;
    EXPECT_EQ(__builtin_bit_cast(std::uint32_t, p.y), __builtin_bit_cast(std::uint32_t, prod[i].y)) << i;
    EXPECT_EQ(__builtin_bit_cast(std::uint32_t, p.z), __builtin_bit_cast(std::uint32_t, prod[i].z)) << i;
  }
}

TYPED_TEST(QuatTest, ProductIsAssociative) {
  using T = TypeParam;
  rng r(2);
  ld worst = 0;
  for (int n = 0; n < 10000; ++n) {
    const quat<T> a = random_quat<T>(r), b = random_quat<T>(r), c = random_quat<T>(r);
    worst = std::fmax(worst, qdiff(to_ld((a * b) * c), to_ld(a * (b * c))));
  }
  EXPECT_LE(worst, 2 * product_tol<T>() + 2 * unit<T>());
}

TYPED_TEST(QuatTest, ComposeWithInverseIsIdentity) {
  using T = TypeParam;
  rng r(3);
  const qld id{1, 0, 0, 0};
  ld worst_conj = 0, worst_inv = 0;
  auto check = [&](quat<T> q) {
    worst_conj = std::fmax(worst_conj, qdiff(to_ld(q * conjugate(q)), id));
    const result<quat<T>> inv = inverse(q);
    ASSERT_TRUE(inv.ok());
    worst_inv = std::fmax(worst_inv, qdiff(to_ld(q * inv.value), id));
  };
  for (const qld& a : special_quats<T>()) check(from_ld<T>(a));
  for (int n = 0; n < kRandom / 10; ++n) check(random_quat<T>(r));
  // q q* = |q|^2: the input's own rounding (|q|^2 - 1 <= 2 * 0.5 unit) plus the product's.
  EXPECT_LE(worst_conj, product_tol<T>() + 2 * unit<T>());
  EXPECT_LE(worst_inv, product_tol<T>() + 4 * unit<T>());
}

TYPED_TEST(QuatTest, InverseOfNonUnitQuaternion) {
  using T = TypeParam;
  const quat<T> q{T(0.5), T(0.25), T(-0.25), T(0.5)};  // |q|^2 = 0.625
  const result<quat<T>> inv = inverse(q);
  ASSERT_TRUE(inv.ok());
  const qld p = to_ld(q * inv.value);
  EXPECT_LE(qdiff(p, qld{1, 0, 0, 0}), 8 * unit<T>() + 1e-6L * (fixed_type<T>() ? 0 : 1));
  const result<quat<T>> z = inverse(quat<T>{T(0), T(0), T(0), T(0)});
  EXPECT_EQ(z.code, status::zero_length);
  EXPECT_EQ(z.value, quat<T>::identity());
}

TYPED_TEST(QuatTest, NormalizeGivesUnitAndZeroGivesIdentity) {
  using T = TypeParam;
  rng r(4);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const qld u = r.unit_quat();
    const ld s = r.uniform(0.6L, 1.4L);
    const quat<T> q = from_ld<T>(qld{u.w * s, u.x * s, u.y * s, u.z * s});
    const result<quat<T>> nq = normalize(q);
    ASSERT_TRUE(nq.ok());
    worst = std::fmax(worst, qdiff(to_ld(nq.value), qnormalize(to_ld(q))));
  }
  EXPECT_LE(worst, 2 * unit<T>()) << double(worst / unit<T>());
  const result<quat<T>> z = normalize(quat<T>{T(0), T(0), T(0), T(0)});
  EXPECT_EQ(z.code, status::zero_length);
  EXPECT_EQ(z.value, quat<T>::identity());
}

TYPED_TEST(QuatTest, NormalizeTinyAndHugeQuaternions) {
  using T = TypeParam;
  // Smallest representable direction: one raw unit (fixed) or a subnormal-squared float.
  const T tiny = fixed_type<T>() ? qorient::scalar_traits<T>::epsilon() : from_ld<T>(1e-30L);
  const result<quat<T>> a = normalize(quat<T>{tiny, tiny, T(0), T(0)});
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(double(to_ld(a.value.w)), std::sqrt(0.5), double(2 * unit<T>()));
  EXPECT_NEAR(double(to_ld(a.value.x)), std::sqrt(0.5), double(2 * unit<T>()));
  const T big = std::numeric_limits<T>::max();
  const result<quat<T>> b = normalize(quat<T>{big, -big, big, -big});
  ASSERT_TRUE(b.ok());
  EXPECT_NEAR(double(to_ld(b.value.w)), 0.5, double(2 * unit<T>()));
  EXPECT_NEAR(double(to_ld(b.value.z)), -0.5, double(2 * unit<T>()));
}

TYPED_TEST(QuatTest, NormalizeRejectsNonFinite) {
  using T = TypeParam;
  if constexpr (!fixed_type<T>()) {
    const result<quat<T>> a = normalize(quat<T>{std::numeric_limits<T>::quiet_NaN(), T(0), T(0), T(0)});
    EXPECT_EQ(a.code, status::not_finite);
    EXPECT_EQ(a.value, quat<T>::identity());
    const result<quat<T>> b = normalize(quat<T>{std::numeric_limits<T>::infinity(), T(0), T(0), T(0)});
    EXPECT_EQ(b.code, status::not_finite);
  }
}

TYPED_TEST(QuatTest, RotateMatchesSandwichReference) {
  using T = TypeParam;
  rng r(5);
  ld worst = 0;
  auto check = [&](quat<T> q, vec3<T> v) {
    worst = std::fmax(worst, vdiff(to_ld(rotate(q, v)), rotate(to_ld(q), to_ld(v))));
  };
  const auto sp = special_quats<T>();
  const vld vs[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6L, -0.8L, 0}, {0.48L, 0.6L, -0.64L}};
  for (const qld& q : sp)
    for (const vld& v : vs) check(from_ld<T>(q), from_ld<T>(v));
  for (int n = 0; n < kRandom; ++n) check(random_quat<T>(r), random_vec<T>(r));
  EXPECT_LE(worst, rotate_tol<T>()) << "worst " << double(worst / unit<T>()) << " units";
}

TYPED_TEST(QuatTest, RotateEqualsMatrixTimesVector) {
  using T = TypeParam;
  rng r(6);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const quat<T> q = random_quat<T>(r);
    const vec3<T> v = random_vec<T>(r);
    worst = std::fmax(worst, vdiff(to_ld(rotate(q, v)), to_ld(to_mat3(q) * v)));
  }
  EXPECT_LE(worst, 2 * rotate_tol<T>());
}

TYPED_TEST(QuatTest, RotatePassiveUndoesRotate) {
  using T = TypeParam;
  rng r(7);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const quat<T> q = random_quat<T>(r);
    const vec3<T> v = random_vec<T>(r);
    worst = std::fmax(worst, vdiff(to_ld(rotate_passive(q, rotate(q, v))), to_ld(v)));
  }
  EXPECT_LE(worst, 2 * rotate_tol<T>() + 2 * unit<T>());
  // The frame turned by +90 deg about z sees the world x axis at -y.
  const quat<T> qz = from_ld<T>(axis_angle_ld({0, 0, 1}, 1.57079632679489661923132169163975144L));
  const vld p = to_ld(rotate_passive(qz, vec3<T>::unit_x()));
  EXPECT_LE(vdiff(p, vld{0, -1, 0}), 4 * unit<T>());
  const vld a = to_ld(rotate(qz, vec3<T>::unit_x()));
  EXPECT_LE(vdiff(a, vld{0, 1, 0}), 4 * unit<T>());
}

TYPED_TEST(QuatTest, ToMat3MatchesReference) {
  using T = TypeParam;
  rng r(8);
  ld worst = 0;
  auto check = [&](quat<T> q) {
    const qld a = to_ld(q);
    const mat3<T> m = to_mat3(q);
    for (int c = 0; c < 3; ++c) {
      const vld e{c == 0 ? 1.0L : 0.0L, c == 1 ? 1.0L : 0.0L, c == 2 ? 1.0L : 0.0L};
      // Column c is the image of e_c; the formula is exact algebra on q's components (no unit assumption beyond
      // the formula's own: compare with the sandwich of the rounded q scaled to unit length is not the same).
      const ld w = a.w, x = a.x, y = a.y, z = a.z;
      const ld ref[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
      (void)e;
      for (int row = 0; row < 3; ++row)
        worst = std::fmax(worst, std::fabs(to_ld(m(std::size_t(row), std::size_t(c))) - ref[row][c]));
    }
  };
  for (const qld& q : special_quats<T>()) check(from_ld<T>(q));
  for (int n = 0; n < kRandom / 10; ++n) check(random_quat<T>(r));
  EXPECT_LE(worst, product_tol<T>()) << double(worst / unit<T>());
}

TYPED_TEST(QuatTest, CompositionMatchesMatrixProduct) {
  using T = TypeParam;
  rng r(9);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const quat<T> a = random_quat<T>(r), b = random_quat<T>(r);
    worst = std::fmax(worst, mdiff(to_mat3(a * b), to_mat3(a) * to_mat3(b)));
  }
  // Both sides carry a product's and a matrix conversion's rounding, the right side three roundings.
  EXPECT_LE(worst, 4 * product_tol<T>() + 4 * unit<T>());
}

TYPED_TEST(QuatTest, FromMat3OfToMat3IsPlusOrMinusQ) {
  using T = TypeParam;
  rng r(10);
  ld worst = 0;
  auto check = [&](quat<T> q) {
    const quat<T> back = from_mat3(to_mat3(q));
    EXPECT_GE(to_ld(back.w), 0.0L);
    worst = std::fmax(worst, qdiff_sign(to_ld(back), to_ld(q)));
  };
  for (const qld& q : special_quats<T>()) check(from_ld<T>(q));
  for (int n = 0; n < kRandom; ++n) check(random_quat<T>(r));
  // Issue bound: 4x the type's product error (plus the matrix's own rounding it inherits).
  EXPECT_LE(worst, 4 * product_tol<T>() + 2 * unit<T>()) << "worst " << double(worst / unit<T>()) << " units";
}

TYPED_TEST(QuatTest, FromMat3HandlesEveryShepperdBranch) {
  using T = TypeParam;
  // 180 degrees about x, y, z: the trace is -1 and the diagonal picks the branch.
  const mat3<T> rx = mat3<T>::from_rows(T(1), T(0), T(0), T(0), T(-1), T(0), T(0), T(0), T(-1));
  const mat3<T> ry = mat3<T>::from_rows(T(-1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(-1));
  const mat3<T> rz = mat3<T>::from_rows(T(-1), T(0), T(0), T(0), T(-1), T(0), T(0), T(0), T(1));
  EXPECT_LE(qdiff_sign(to_ld(from_mat3(rx)), qld{0, 1, 0, 0}), unit<T>());
  EXPECT_LE(qdiff_sign(to_ld(from_mat3(ry)), qld{0, 0, 1, 0}), unit<T>());
  EXPECT_LE(qdiff_sign(to_ld(from_mat3(rz)), qld{0, 0, 0, 1}), unit<T>());
  EXPECT_EQ(from_mat3(mat3<T>::identity()), quat<T>::identity());
  // A non-rotation still gives finite components (no division by less than 1/2).
  const mat3<T> zero{};
  const quat<T> z = from_mat3(zero);
  EXPECT_TRUE(std::isfinite(double(to_ld(z.w))));
}

TYPED_TEST(QuatTest, FromAxisAngleMatchesReference) {
  using T = TypeParam;
  using A = angle_t<T>;
  rng r(11);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const vec3<T> axis = random_vec<T>(r);
    const A theta = from_ld<A>(r.uniform(-3.14159L, 3.14159L));
    const result<quat<T>> q = from_axis_angle(axis, theta);
    ASSERT_TRUE(q.ok());
    worst = std::fmax(worst, qdiff(to_ld(q.value), axis_angle_ld(to_ld(axis), to_ld(theta))));
  }
  // sin/cos (<= 1 unit), normalised axis (<= 1 unit), one product.
  EXPECT_LE(worst, fixed_type<T>() ? 3 * unit<T>() : 4 * unit<T>()) << double(worst / unit<T>());
  const result<quat<T>> z = from_axis_angle(vec3<T>::zero(), A(1));
  EXPECT_EQ(z.code, status::zero_length);
  EXPECT_EQ(z.value, quat<T>::identity());
}

TYPED_TEST(QuatTest, FromAxisAngleRejectsNonFiniteInput) {
  using T = TypeParam;
  if constexpr (!fixed_type<T>()) {
    const result<quat<T>> a = from_axis_angle(vec3<T>::unit_z(), std::numeric_limits<T>::quiet_NaN());
    EXPECT_EQ(a.code, status::not_finite);
    EXPECT_EQ(a.value, quat<T>::identity());
    const result<quat<T>> b = from_axis_angle(vec3<T>{std::numeric_limits<T>::infinity(), T(0), T(0)}, T(1));
    EXPECT_EQ(b.code, status::not_finite);
  }
}

TYPED_TEST(QuatTest, FixedRotateSaturatesInsteadOfWrapping) {
  using T = TypeParam;
  if constexpr (fixed_type<T>() && !std::is_same<T, q16_16>::value) {
    // |v| = 1.9 turned by 90 degrees about z: the exact result fits, a half turn of (1.9, 1.9, 0) does not.
    const quat<T> qz = from_ld<T>(axis_angle_ld({0, 0, 1}, kPiL / 2));
    const vld a = to_ld(rotate(qz, vec3<T>{from_ld<T>(1.9L), T(0), T(0)}));
    EXPECT_LE(vdiff(a, vld{0, 1.9L, 0}), 8 * unit<T>());
    const vec3<T> big{from_ld<T>(1.9L), from_ld<T>(1.9L), T(0)};
    const vld b = to_ld(rotate(qz, big));  // exact (-1.9, 1.9, 0): fits
    EXPECT_LE(vdiff(b, vld{-1.9L, 1.9L, 0}), 8 * unit<T>());
    const quat<T> q45 = from_ld<T>(axis_angle_ld({0, 0, 1}, kPiL / 4));
    const vld c = to_ld(rotate(q45, big));  // exact (0, 2.687, 0): y saturates at max, never wraps negative
    EXPECT_EQ(to_ld(rotate(q45, big).y), to_ld(std::numeric_limits<T>::max()));
    EXPECT_LE(std::fabs(c.x), 8 * unit<T>());
  }
}

TYPED_TEST(QuatTest, ToAxisAngleIsAccurateNearZeroAndPi) {
  using T = TypeParam;
  using A = angle_t<T>;
  const ld pi = 3.14159265358979323846264338327950288L;
  const vld n{2.0L / 7, 3.0L / 7, 6.0L / 7};
  for (ld theta : {0.0L, 1e-7L, 1e-3L, 1.0L, 2.5L, pi - 1e-3L, pi - 1e-7L, pi}) {
    const quat<T> q = from_ld<T>(axis_angle_ld(n, theta));
    const axis_angle<T> aa = to_axis_angle(q);
    const qld qq = to_ld(q);
    const ld ref = 2 * std::atan2(std::sqrt(qq.x * qq.x + qq.y * qq.y + qq.z * qq.z), std::fabs(qq.w));
    EXPECT_LE(std::fabs(to_ld(aa.angle) - ref), 3 * angle_unit<T>()) << double(theta);
    EXPECT_GE(to_ld(aa.angle), 0.0L);
    // Rebuilding the rotation gives q back (up to sign).
    const result<quat<T>> back = from_axis_angle(aa.axis, aa.angle);
    ASSERT_TRUE(back.ok());
    EXPECT_LE(qdiff_sign(to_ld(back.value), qq), 6 * unit<T>() + (fixed_type<T>() ? 0 : 8 * unit<T>()))
        << double(theta);
  }
  const axis_angle<T> id = to_axis_angle(quat<T>::identity());
  EXPECT_EQ(id.angle, A(0));
  EXPECT_EQ(id.axis, vec3<T>::unit_x());
}

TYPED_TEST(QuatTest, AngleBetweenMatchesReference) {
  using T = TypeParam;
  rng r(12);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const quat<T> a = random_quat<T>(r), b = random_quat<T>(r);
    worst = std::fmax(worst, std::fabs(to_ld(angle_between(a, b)) - rot_angle(to_ld(a), to_ld(b))));
  }
  EXPECT_LE(worst, 8 * unit<T>() + 2 * angle_unit<T>()) << double(worst / unit<T>());
  const quat<T> q = random_quat<T>(r);
  EXPECT_LE(to_ld(angle_between(q, q)), 4 * unit<T>());
  EXPECT_LE(to_ld(angle_between(q, -q)), 4 * unit<T>());  // same rotation
}

TYPED_TEST(QuatTest, CanonicalHasNonNegativeW) {
  using T = TypeParam;
  rng r(13);
  for (int n = 0; n < 1000; ++n) {
    const quat<T> q = random_quat<T>(r);
    EXPECT_GE(to_ld(canonical(q).w), 0.0L);
    EXPECT_EQ(canonical(q), canonical(-q));
  }
  const quat<T> half_turn{T(0), T(0), T(-1), T(0)};
  EXPECT_EQ(canonical(half_turn), -half_turn);
}

TYPED_TEST(QuatTest, ExpOfLogIsCanonicalQ) {
  using T = TypeParam;
  rng r(14);
  ld worst = 0;
  for (int n = 0; n < kRandom / 10; ++n) {
    const quat<T> q = random_quat<T>(r);
    const quat<T> l = log(q);
    EXPECT_EQ(l.w, T(0));
    worst = std::fmax(worst, qdiff(to_ld(exp(l)), to_ld(canonical(q))));
  }
  EXPECT_LE(worst, 8 * unit<T>()) << double(worst / unit<T>());
  EXPECT_EQ(log(quat<T>::identity()), (quat<T>{T(0), T(0), T(0), T(0)}));
  EXPECT_EQ(exp(quat<T>{T(0), T(0), T(0), T(0)}), quat<T>::identity());
}

TYPED_TEST(QuatTest, LogIsHalfTheRotationVector) {
  using T = TypeParam;
  const quat<T> q = from_ld<T>(axis_angle_ld({0, 0, 1}, 1.0L));
  const quat<T> l = log(q);
  EXPECT_NEAR(double(to_ld(l.z)), 0.5, double(4 * unit<T>()));
  EXPECT_NEAR(double(to_ld(l.x)), 0.0, double(unit<T>()));
}

TYPED_TEST(QuatTest, IntegerPowMatchesRepeatedProduct) {
  using T = TypeParam;
  rng r(15);
  for (int n = 0; n < 200; ++n) {
    const quat<T> q = random_quat<T>(r);
    quat<T> acc = quat<T>::identity();
    for (int e = 0; e <= 9; ++e) {
      EXPECT_LE(qdiff(to_ld(pow(q, e)), to_ld(acc)), 12 * unit<T>() + 12 * product_tol<T>()) << e;
      acc = acc * q;
    }
    EXPECT_LE(qdiff(to_ld(pow(q, -1)), to_ld(conjugate(q))), 0.0L);
    EXPECT_EQ(pow(q, 0), quat<T>::identity());
  }
}

TYPED_TEST(QuatTest, RealPowScalesTheAngle) {
  using T = TypeParam;
  const ld theta = 1.2L;
  const vld n{0.6L, 0, 0.8L};
  const quat<T> q = from_ld<T>(axis_angle_ld(n, theta));
  for (ld t : {0.0L, 0.25L, 0.5L, 1.0L, -0.75L, 1.5L}) {
    const quat<T> p = pow(q, from_ld<T>(t));
    EXPECT_LE(qdiff(to_ld(p), axis_angle_ld(n, theta * t)), 8 * unit<T>() + 4 * angle_unit<T>()) << double(t);
  }
  // Half power twice is q (shortest arc).
  rng r(16);
  ld worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const quat<T> a = random_quat<T>(r);
    const quat<T> h = pow(a, from_ld<T>(0.5L));
    worst = std::fmax(worst, qdiff(to_ld(h * h), to_ld(canonical(a))));
  }
  EXPECT_LE(worst, 12 * unit<T>() + 4 * angle_unit<T>()) << double(worst / unit<T>());
  if constexpr (std::is_same<T, q16_16>::value || !fixed_type<T>()) {
    // Large exponents wrap instead of saturating: 8.5 turns of 1.2 rad.
    const quat<T> p = pow(q, from_ld<T>(8.5L));
    EXPECT_LE(qdiff_sign(to_ld(p), axis_angle_ld(n, theta * 8.5L)), 64 * unit<T>() + 16 * angle_unit<T>());
  }
}

TYPED_TEST(QuatTest, RotationBetweenMapsAToB) {
  using T = TypeParam;
  rng r(17);
  ld worst = 0;
  auto check = [&](vld a, vld b) {
    const result<quat<T>> q = rotation_between(from_ld<T>(a), from_ld<T>(b));
    ASSERT_TRUE(q.ok());
    const vld ua = to_ld(normalize(from_ld<T>(a)).value);
    const vld ub = to_ld(normalize(from_ld<T>(b)).value);
    worst = std::fmax(worst, vdiff(rotate(to_ld(q.value), ua), ub));
  };
  for (int n = 0; n < kRandom / 10; ++n) check(r.unit_vec(), r.unit_vec());
  // Parallel, antiparallel, nearly antiparallel (1e-6 rad), different lengths.
  check({1, 0, 0}, {1, 0, 0});
  check({1, 0, 0}, {-1, 0, 0});
  check({0.3L, -0.4L, 0.5L}, {-0.6L, 0.8L, -1.0L});
  check({0, 0, 1}, {1e-6L, 0, -1});
  check({0.5L, 0.5L, 0}, {0, 0, 1.5L});
  EXPECT_LE(worst, 4 * rotate_tol<T>() + 4 * unit<T>()) << double(worst / unit<T>());
}

TYPED_TEST(QuatTest, RotationBetweenAntiparallelUsesDocumentedAxis) {
  using T = TypeParam;
  const result<quat<T>> qx = rotation_between(vec3<T>::unit_x(), -vec3<T>::unit_x());
  ASSERT_TRUE(qx.ok());
  EXPECT_EQ(qx.value, (quat<T>{T(0), T(0), T(0), T(1)}));  // x -> -x: half turn about +z
  const result<quat<T>> qz = rotation_between(vec3<T>::unit_z(), -vec3<T>::unit_z());
  ASSERT_TRUE(qz.ok());
  EXPECT_EQ(qz.value, (quat<T>{T(0), T(0), T(1), T(0)}));  // z -> -z: e_k = x, axis z x x = +y
  const result<quat<T>> qy = rotation_between(vec3<T>::unit_y() * T(0.5), -vec3<T>::unit_y());
  ASSERT_TRUE(qy.ok());
  EXPECT_EQ(qy.value, (quat<T>{T(0), T(0), T(0), T(-1)}));  // y -> -y: e_k = x, axis y x x = -z
}

TYPED_TEST(QuatTest, RotationBetweenZeroInputReportsStatus) {
  using T = TypeParam;
  const result<quat<T>> a = rotation_between(vec3<T>::zero(), vec3<T>::unit_x());
  EXPECT_EQ(a.code, status::zero_length);
  EXPECT_EQ(a.value, quat<T>::identity());
  const result<quat<T>> b = rotation_between(vec3<T>::unit_y(), vec3<T>::zero());
  EXPECT_EQ(b.code, status::zero_length);
}

TYPED_TEST(QuatTest, ScalarOrderIsExplicitOnImportAndExport) {
  using T = TypeParam;
  const quat<T> a = quat<T>::from_wxyz(T(0.5), T(0.25), T(-0.25), T(0.125));
  const quat<T> b = quat<T>::from_xyzw(T(0.25), T(-0.25), T(0.125), T(0.5));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.w, T(0.5));
  T o[4];
  to_xyzw(a, o);
  EXPECT_EQ(o[0], T(0.25));
  EXPECT_EQ(o[3], T(0.5));
  to_wxyz(a, o);
  EXPECT_EQ(o[0], T(0.5));
  EXPECT_EQ(o[3], T(0.125));
}

}  // namespace
