// euler.hpp: all 12 sequences x intrinsic/extrinsic, to and from quaternions and matrices, ranges, gimbal lock,
// typed over the five scalars.
#include <qorient/euler.hpp>

#include "rotation_support.hpp"

namespace {

using namespace qorient;
using namespace qtest;

template <typename T>
class EulerTest : public ::testing::Test {};
TYPED_TEST_SUITE(EulerTest, Scalars, ScalarNames);

constexpr ld kPi = 3.14159265358979323846264338327950288L;

const euler_sequence kSeqs[] = {euler_sequence::xyz, euler_sequence::xzy, euler_sequence::yxz, euler_sequence::yzx,
                                euler_sequence::zxy, euler_sequence::zyx, euler_sequence::xyx, euler_sequence::xzx,
                                euler_sequence::yxy, euler_sequence::yzy, euler_sequence::zxz, euler_sequence::zyz};
const euler_frame kFrames[] = {euler_frame::intrinsic, euler_frame::extrinsic};

bool is_proper(euler_sequence s) { return static_cast<int>(s) >= 6; }
int axis_index(euler_sequence s, int n) {
  static const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  return names[static_cast<int>(s)][n] - 'x';
}
std::string name(euler_sequence s, euler_frame f) {
  static const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  return std::string(names[static_cast<int>(s)]) + (f == euler_frame::intrinsic ? " intrinsic" : " extrinsic");
}

// Long double reference: the product of the three axis rotations.
qld axis_q(int axis, ld t) {
  return {std::cos(t / 2), axis == 0 ? std::sin(t / 2) : 0, axis == 1 ? std::sin(t / 2) : 0,
          axis == 2 ? std::sin(t / 2) : 0};
}
qld euler_ld(euler_sequence s, euler_frame f, ld a1, ld a2, ld a3) {
  const qld q1 = axis_q(axis_index(s, 0), a1), q2 = axis_q(axis_index(s, 1), a2), q3 = axis_q(axis_index(s, 2), a3);
  return f == euler_frame::intrinsic ? mul(mul(q1, q2), q3) : mul(mul(q3, q2), q1);
}
ld wrap_diff(ld a, ld b) {
  ld d = std::fmod(a - b, 2 * kPi);
  if (d > kPi) d -= 2 * kPi;
  if (d < -kPi) d += 2 * kPi;
  return std::fabs(d);
}
// Random angles in the documented ranges, the second at least `margin` from the singular values.
struct angles3 {
  ld a1, a2, a3;
};
angles3 random_angles(rng& r, euler_sequence s, ld margin) {
  const ld a1 = r.uniform(-kPi, kPi), a3 = r.uniform(-kPi, kPi);
  const ld a2 = is_proper(s) ? r.uniform(margin, kPi - margin) : r.uniform(-kPi / 2 + margin, kPi / 2 - margin);
  return {a1, a2, a3};
}

template <typename T>
euler_angles<T> to_angles(ld a1, ld a2, ld a3) {
  using A = angle_t<T>;
  return {from_ld<A>(a1), from_ld<A>(a2), from_ld<A>(a3)};
}

// Tolerance of a composed rotation: three sin/cos (<= 1 unit each) and two products, in quaternion components.
template <typename T>
ld compose_tol() {
  return fixed_type<T>() ? 4 * unit<T>() : 4 * product_tol<T>();
}

TYPED_TEST(EulerTest, FromEulerComposesAxisRotations) {
  using T = TypeParam;
  rng r(51);
  ld worst = 0;
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      for (int n = 0; n < 1000; ++n) {
        const angles3 a = random_angles(r, s, 0);
        const euler_angles<T> e = to_angles<T>(a.a1, a.a2, a.a3);
        const qld ref = euler_ld(s, f, to_ld(e.first), to_ld(e.second), to_ld(e.third));
        worst = std::fmax(worst, qdiff(to_ld(from_euler(e, s, f)), ref));
      }
    }
  }
  EXPECT_LE(worst, compose_tol<T>()) << double(worst / unit<T>());
}

TYPED_TEST(EulerTest, IntrinsicXyzIsRightToLeftProductAndExtrinsicReversesIt) {
  using T = TypeParam;
  const euler_angles<T> e = to_angles<T>(0.1L, 0.2L, 0.3L);
  const mat3<T> rx = euler_to_mat3<T>(to_angles<T>(0.1L, 0, 0), euler_sequence::xyz, euler_frame::intrinsic);
  const mat3<T> ry = euler_to_mat3<T>(to_angles<T>(0, 0.2L, 0), euler_sequence::xyz, euler_frame::intrinsic);
  const mat3<T> rz = euler_to_mat3<T>(to_angles<T>(0, 0, 0.3L), euler_sequence::xyz, euler_frame::intrinsic);
  EXPECT_LE(mdiff(euler_to_mat3(e, euler_sequence::xyz, euler_frame::intrinsic), rx * ry * rz), 8 * unit<T>());
  EXPECT_LE(mdiff(euler_to_mat3(e, euler_sequence::xyz, euler_frame::extrinsic), rz * ry * rx), 8 * unit<T>());
  // Intrinsic zyx (yaw, pitch, roll) == extrinsic xyz (roll, pitch, yaw).
  const quat<T> a = from_euler(to_angles<T>(0.3L, 0.2L, 0.1L), euler_sequence::zyx, euler_frame::intrinsic);
  const quat<T> b = from_euler(to_angles<T>(0.1L, 0.2L, 0.3L), euler_sequence::xyz, euler_frame::extrinsic);
  EXPECT_LE(qdiff(to_ld(a), to_ld(b)), 2 * unit<T>());
}

TYPED_TEST(EulerTest, KnownYawPitchRollDecomposition) {
  using T = TypeParam;
  // q = Rz(0.3) Ry(0.2) Rx(0.1): Eigen's q.toRotationMatrix().eulerAngles(2, 1, 0) gives (0.3, 0.2, 0.1).
  const quat<T> q = from_ld<T>(mul(mul(axis_q(2, 0.3L), axis_q(1, 0.2L)), axis_q(0, 0.1L)));
  const euler_decomposition<T> d = to_euler(q, euler_sequence::zyx, euler_frame::intrinsic);
  EXPECT_FALSE(d.gimbal_lock);
  const ld tol = 8 * unit<T>() + 2 * angle_unit<T>();
  EXPECT_NEAR(double(to_ld(d.angles.first)), 0.3, double(tol));
  EXPECT_NEAR(double(to_ld(d.angles.second)), 0.2, double(tol));
  EXPECT_NEAR(double(to_ld(d.angles.third)), 0.1, double(tol));
}

TYPED_TEST(EulerTest, RoundTripAllSequencesBothFrames) {
  using T = TypeParam;
  rng r(52);
  const int per = kRandom / 24;
  ld worst = 0;
  std::string worst_name;
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      for (int n = 0; n < per; ++n) {
        const quat<T> q = random_quat<T>(r);
        const euler_decomposition<T> d = to_euler(q, s, f);
        // Ranges.
        const ld a1 = to_ld(d.angles.first), a2 = to_ld(d.angles.second), a3 = to_ld(d.angles.third);
        const ld pi_t = to_ld(scalar_traits<angle_t<T>>::pi());
        ASSERT_TRUE(a1 > -pi_t && a1 <= pi_t) << name(s, f) << " " << double(a1);
        ASSERT_TRUE(a3 > -pi_t && a3 <= pi_t) << name(s, f) << " " << double(a3);
        if (is_proper(s)) {
          ASSERT_TRUE(a2 >= 0 && a2 <= pi_t) << name(s, f);
        } else {
          ASSERT_TRUE(a2 >= -pi_t / 2 && a2 <= pi_t / 2) << name(s, f);
        }
        const ld e = qdiff_sign(to_ld(from_euler(d.angles, s, f)), to_ld(q));
        if (e > worst) {
          worst = e;
          worst_name = name(s, f);
        }
      }
    }
  }
  // Extraction (atan2: 1 angle unit each; the components' rounding amplified near lock is compensated because the
  // decomposition stays exact) plus composition.
  EXPECT_LE(worst, compose_tol<T>() + 4 * unit<T>() + 4 * angle_unit<T>())
      << double(worst / unit<T>()) << " units, " << worst_name;
}

TYPED_TEST(EulerTest, ExtractionMatchesGeneratingAnglesAwayFromGimbalLock) {
  using T = TypeParam;
  rng r(53);
  ld worst = 0;
  std::string worst_name;
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      for (int n = 0; n < 1000; ++n) {
        const angles3 a = random_angles(r, s, 0.5L);  // second >= 0.5 rad from the singularity
        const qld ref = euler_ld(s, f, a.a1, a.a2, a.a3);
        const euler_decomposition<T> d = to_euler(from_ld<T>(ref), s, f);
        ASSERT_FALSE(d.gimbal_lock);
        const ld e = std::fmax(wrap_diff(to_ld(d.angles.first), a.a1),
                               std::fmax(wrap_diff(to_ld(d.angles.second), a.a2), wrap_diff(to_ld(d.angles.third), a.a3)));
        if (e > worst) {
          worst = e;
          worst_name = name(s, f);
        }
      }
    }
  }
  // Issue bound: 4x the type's product error (fixed: 4 LSB of T), plus the angle type's own resolution (fixed
  // angles have one integer bit more than q2_30 / q2_14: 1 LSB of q3_29 = 2 LSB of q2_30) and the input's rounding.
  const ld bound = 4 * product_tol<T>() + 2 * angle_unit<T>();
  EXPECT_LE(worst, bound) << double(worst / unit<T>()) << " units, " << worst_name;
}

TYPED_TEST(EulerTest, ExtractionMatchesLongDoubleDecompositionOfSameInput) {
  using T = TypeParam;
  rng r(57);
  ld worst = 0, worst_ref_check = 0;
  std::string worst_name;
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      for (int n = 0; n < 1000; ++n) {
        const angles3 a = random_angles(r, s, 0.5L);
        const qld gen = euler_ld(s, f, a.a1, a.a2, a.a3);
        const euler3 g = euler_ref(gen, s, f);  // the reference reproduces the generating angles
        worst_ref_check = std::fmax(worst_ref_check, std::fmax(wrap_diff(g.first, a.a1), wrap_diff(g.third, a.a3)));
        const quat<T> q = from_ld<T>(gen);
        const euler3 e = euler_ref(qnormalize(to_ld(q)), s, f);
        const euler_decomposition<T> d = to_euler(q, s, f);
        const ld err = std::fmax(wrap_diff(to_ld(d.angles.first), e.first),
                                 std::fmax(wrap_diff(to_ld(d.angles.second), e.second),
                                           wrap_diff(to_ld(d.angles.third), e.third)));
        if (err > worst) {
          worst = err;
          worst_name = name(s, f);
        }
      }
    }
  }
  EXPECT_LE(worst_ref_check, 1e-15L);
  // Issue bound: 4x the type's product error (float 1.6e-6 rad, q2_30 4 LSB = 3.7e-9 rad ...).
  EXPECT_LE(worst, 4 * product_tol<T>()) << double(worst / unit<T>()) << " units, " << worst_name;
}

TYPED_TEST(EulerTest, MatrixPathMatchesQuaternionPath) {
  using T = TypeParam;
  rng r(54);
  ld worst = 0;
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      for (int n = 0; n < 500; ++n) {
        const angles3 a = random_angles(r, s, 0.5L);
        const quat<T> q = from_ld<T>(euler_ld(s, f, a.a1, a.a2, a.a3));
        const euler_decomposition<T> dm = to_euler(to_mat3(q), s, f);
        const ld e = std::fmax(wrap_diff(to_ld(dm.angles.first), a.a1),
                               std::fmax(wrap_diff(to_ld(dm.angles.second), a.a2), wrap_diff(to_ld(dm.angles.third), a.a3)));
        worst = std::fmax(worst, e);
        ASSERT_LE(qdiff_sign(to_ld(euler_to_mat3(dm.angles, s, f) == to_mat3(q) ? q : from_euler(dm.angles, s, f)),
                             to_ld(q)),
                  compose_tol<T>() + 16 * unit<T>());
      }
    }
  }
  // The matrix adds to_mat3 and from_mat3 roundings (from_mat3 within 4x product error).
  EXPECT_LE(worst, 8 * product_tol<T>() + 4 * angle_unit<T>()) << double(worst / unit<T>());
}

TYPED_TEST(EulerTest, GimbalLockIsFlaggedAndDecompositionStaysExact) {
  using T = TypeParam;
  rng r(55);
  ld worst = 0;
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      const ld singular[2] = {is_proper(s) ? 0.0L : -kPi / 2, is_proper(s) ? kPi : kPi / 2};
      for (ld sing : singular) {
        for (ld off : {0.0L, 1e-6L, -1e-6L}) {
          ld mid = sing + off;
          if (is_proper(s) && (mid < 0 || mid > kPi)) continue;
          if (!is_proper(s) && (mid < -kPi / 2 || mid > kPi / 2)) continue;
          for (int n = 0; n < 20; ++n) {
            const ld a1 = r.uniform(-kPi, kPi), a3 = r.uniform(-kPi, kPi);
            const quat<T> q = from_ld<T>(euler_ld(s, f, a1, mid, a3));
            const euler_decomposition<T> d = to_euler(q, s, f);
            // Flagged within about 2 sqrt(epsilon) of the singularity (double: 3e-8, so 1e-6 off is not flagged).
            const ld zone = 2 * std::sqrt(unit<T>());
            if (std::fabs(off) < zone / 10) {
              EXPECT_TRUE(d.gimbal_lock) << name(s, f) << " mid " << double(mid);
            }
            if (std::fabs(off) > zone * 10) {
              EXPECT_FALSE(d.gimbal_lock) << name(s, f) << " mid " << double(mid);
            }
            if (off == 0 && !fixed_type<T>()) {
              // At the singular value: the lost degree of freedom is in the first angle.
              EXPECT_EQ(d.angles.third, angle_t<T>(0)) << name(s, f);
            }
            worst = std::fmax(worst, qdiff_sign(to_ld(from_euler(d.angles, s, f)), to_ld(q)));
          }
        }
      }
    }
  }
  EXPECT_LE(worst, compose_tol<T>() + 4 * unit<T>() + 4 * angle_unit<T>()) << double(worst / unit<T>());
}

TYPED_TEST(EulerTest, ExactGimbalLockPutsLostDegreeInFirstAngle) {
  using T = TypeParam;
  using A = angle_t<T>;
  // Built in T itself, so that the components are exactly those of a locked rotation.
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      const A mid = is_proper(s) ? A(0) : scalar_traits<A>::half_pi();
      const euler_angles<T> in{from_ld<A>(0.4L), mid, from_ld<A>(0.3L)};
      const quat<T> q = from_euler(in, s, f);
      const euler_decomposition<T> d = to_euler(q, s, f);
      EXPECT_TRUE(d.gimbal_lock) << name(s, f);
      EXPECT_EQ(d.angles.third, A(0)) << name(s, f);
      EXPECT_LE(qdiff_sign(to_ld(from_euler(d.angles, s, f)), to_ld(q)), compose_tol<T>() + 4 * angle_unit<T>())
          << name(s, f);
    }
  }
}

TYPED_TEST(EulerTest, IntrinsicEqualsReversedExtrinsic) {
  using T = TypeParam;
  const std::pair<euler_sequence, euler_sequence> rev[] = {
      {euler_sequence::xyz, euler_sequence::zyx}, {euler_sequence::xzy, euler_sequence::yzx},
      {euler_sequence::yxz, euler_sequence::zxy}, {euler_sequence::xyx, euler_sequence::xyx},
      {euler_sequence::zxz, euler_sequence::zxz}};
  rng r(56);
  for (const auto& p : rev) {
    for (int n = 0; n < 200; ++n) {
      const quat<T> q = random_quat<T>(r);
      const euler_decomposition<T> a = to_euler(q, p.first, euler_frame::intrinsic);
      const euler_decomposition<T> b = to_euler(q, p.second, euler_frame::extrinsic);
      if (a.gimbal_lock) continue;
      EXPECT_EQ(a.angles.first, b.angles.third);
      EXPECT_EQ(a.angles.second, b.angles.second);
      EXPECT_EQ(a.angles.third, b.angles.first);
    }
  }
}

// Float and double: a NaN component gives NaN angles in every convention (no plausible-looking clamped angle).
TYPED_TEST(EulerTest, NanInputGivesNanAngles) {
  using T = TypeParam;
  if constexpr (!scalar_traits<T>::is_fixed) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (const quat<T>& q : {quat<T>{nan, T(0), T(0), T(0)}, quat<T>{T(0.5), T(0.5), nan, T(0.5)}})
      for (euler_sequence s : kSeqs)
        for (euler_frame f : kFrames) {
          const euler_decomposition<T> e = to_euler(q, s, f);
          EXPECT_TRUE(std::isnan(e.angles.first) && std::isnan(e.angles.second) && std::isnan(e.angles.third))
              << name(s, f) << ": " << e.angles.first << " " << e.angles.second << " " << e.angles.third;
        }
  }
}

// Float and double: the angles of s q equal those of q for s far from 1 (2^-100 .. 2^100; float hypot of the raw
// components would under- or overflow there).
TYPED_TEST(EulerTest, ScaledQuaternionGivesTheSameAngles) {
  using T = TypeParam;
  if constexpr (!scalar_traits<T>::is_fixed) {
    rng r(44);
    for (int n = 0; n < 200; ++n) {
      const quat<T> q = random_quat<T>(r);
      for (T s : {T(0x1p100), T(0x1p-100), T(0x1p60), T(0x1p-60), T(3e30), T(1e-30)})
        for (euler_sequence sq : kSeqs) {
          const euler_angles<T> a = to_euler(q, sq, euler_frame::intrinsic).angles;
          const euler_angles<T> b = to_euler(q * s, sq, euler_frame::intrinsic).angles;
          const T tol = T(8) * std::numeric_limits<T>::epsilon() * T(4);
          EXPECT_NEAR(double(a.first), double(b.first), double(tol)) << name(sq, euler_frame::intrinsic) << " " << s;
          EXPECT_NEAR(double(a.second), double(b.second), double(tol)) << name(sq, euler_frame::intrinsic) << " " << s;
          EXPECT_NEAR(double(a.third), double(b.third), double(tol)) << name(sq, euler_frame::intrinsic) << " " << s;
          // The kernel in T itself (float on targets without double hardware, Cortex-M0+/M4F).
          const euler_angles<T> c = detail::to_euler_in(q, sq, euler_frame::intrinsic).angles;
          const euler_angles<T> d = detail::to_euler_in(q * s, sq, euler_frame::intrinsic).angles;
          EXPECT_NEAR(double(c.first), double(d.first), double(tol)) << name(sq, euler_frame::intrinsic) << " " << s;
          EXPECT_NEAR(double(c.second), double(d.second), double(tol)) << name(sq, euler_frame::intrinsic) << " " << s;
          EXPECT_NEAR(double(c.third), double(d.third), double(tol)) << name(sq, euler_frame::intrinsic) << " " << s;
        }
    }
  }
}

TYPED_TEST(EulerTest, IdentityAndNearIdentity) {
  using T = TypeParam;
  for (euler_sequence s : kSeqs) {
    for (euler_frame f : kFrames) {
      const euler_decomposition<T> d = to_euler(quat<T>::identity(), s, f);
      EXPECT_EQ(from_euler(d.angles, s, f), quat<T>::identity()) << name(s, f);
      const quat<T> q = from_ld<T>(axis_angle_ld({1, 2, 3}, 1e-7L));
      const euler_decomposition<T> e = to_euler(q, s, f);
      EXPECT_LE(qdiff_sign(to_ld(from_euler(e.angles, s, f)), to_ld(q)), compose_tol<T>() + 4 * angle_unit<T>())
          << name(s, f);
    }
  }
}

}  // namespace
