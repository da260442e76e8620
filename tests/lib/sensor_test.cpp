// sensor.hpp: decoding and encoding of the sensor quaternion formats (byte order, component order, scale), typed
// over the five scalars for the conversions.
#include <qorient/sensor.hpp>

#include <cstring>

#include "rotation_support.hpp"

namespace {

using namespace qorient;
using namespace qtest;

template <typename T>
class SensorTest : public ::testing::Test {};
TYPED_TEST_SUITE(SensorTest, Scalars, ScalarNames);

// 90 degrees about z: (cos 45, 0, 0, sin 45). In Q30 0.70710678 * 2^30 = 759250124.99 -> 759250125 = 0x2D413CCD;
// in Q14 0.70710678 * 2^14 = 11585.2 -> 11585 = 0x2D41.
constexpr std::int32_t kQ30Half = 759250125;
constexpr std::int16_t kQ14Half = 11585;

TEST(SensorBytes, InvenSenseDmpIsBigEndianWFirst) {
  // A DMP FIFO quaternion packet for identity: w = 1.0 in Q30 = 0x40000000 (Motion Driver: quat[0] is w).
  const std::uint8_t identity[16] = {0x40, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const invensense_dmp_quat id = decode_invensense_dmp(identity);
  EXPECT_EQ(id.w, 1 << 30);
  EXPECT_EQ(id.x, 0);
  const std::uint8_t rot_z[16] = {0x2D, 0x41, 0x3C, 0xCD, 0, 0, 0, 0, 0, 0, 0, 0, 0x2D, 0x41, 0x3C, 0xCD};
  const invensense_dmp_quat r = decode_invensense_dmp(rot_z);
  EXPECT_EQ(r.w, kQ30Half);
  EXPECT_EQ(r.z, kQ30Half);
  // Negative values: -0.5 = 0xE0000000.
  const std::uint8_t neg[16] = {0xE0, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0x80, 0, 0, 0, 0x7F, 0xFF, 0xFF, 0xFF};
  const invensense_dmp_quat n = decode_invensense_dmp(neg);
  EXPECT_EQ(n.w, -(1 << 29));
  EXPECT_EQ(n.x, -1);
  EXPECT_EQ(n.y, std::numeric_limits<std::int32_t>::lowest());
  EXPECT_EQ(n.z, std::numeric_limits<std::int32_t>::max());
  std::uint8_t back[16] = {};
  encode_invensense_dmp(n, back);
  EXPECT_EQ(0, std::memcmp(back, neg, 16));
}

TEST(SensorBytes, Bno055IsLittleEndianWFirst) {
  // Registers 0x20..0x27: QUA_DATA_W_LSB, W_MSB, X_LSB, ... ; identity w = 2^14 = 0x4000.
  const std::uint8_t identity[8] = {0x00, 0x40, 0, 0, 0, 0, 0, 0};
  const bno055_quat id = decode_bno055(identity);
  EXPECT_EQ(id.w, 16384);
  const std::uint8_t rot_z[8] = {0x41, 0x2D, 0, 0, 0, 0, 0x41, 0x2D};
  const bno055_quat r = decode_bno055(rot_z);
  EXPECT_EQ(r.w, kQ14Half);
  EXPECT_EQ(r.z, kQ14Half);
  const std::uint8_t neg[8] = {0x00, 0xC0, 0xFF, 0xFF, 0x00, 0x80, 0xFF, 0x7F};
  const bno055_quat n = decode_bno055(neg);
  EXPECT_EQ(n.w, -16384);
  EXPECT_EQ(n.x, -1);
  EXPECT_EQ(n.y, std::numeric_limits<std::int16_t>::lowest());
  EXPECT_EQ(n.z, std::numeric_limits<std::int16_t>::max());
  std::uint8_t back[8] = {};
  encode_bno055(n, back);
  EXPECT_EQ(0, std::memcmp(back, neg, 8));
}

TEST(SensorBytes, Bno08xIsLittleEndianVectorFirst) {
  // i, j, k, real, accuracy: 90 degrees about z with accuracy 0.1 rad (0.1 * 2^12 = 409.6 -> 410 = 0x019A).
  const std::uint8_t report[10] = {0, 0, 0, 0, 0x41, 0x2D, 0x41, 0x2D, 0x9A, 0x01};
  const bno08x_rotation_vector r = decode_bno08x(report);
  EXPECT_EQ(r.i, 0);
  EXPECT_EQ(r.k, kQ14Half);
  EXPECT_EQ(r.real, kQ14Half);
  EXPECT_EQ(r.accuracy, 410);
  const std::uint8_t game[8] = {0x00, 0x40, 0, 0, 0, 0, 0, 0};  // game rotation vector: no accuracy field
  const bno08x_rotation_vector g = decode_bno08x(game);
  EXPECT_EQ(g.i, 16384);  // a half turn about x
  EXPECT_EQ(g.real, 0);
  EXPECT_EQ(g.accuracy, 0);
  std::uint8_t back[10] = {};
  encode_bno08x(r, back);
  EXPECT_EQ(0, std::memcmp(back, report, 10));
}

TYPED_TEST(SensorTest, InvenSenseDmpConvertsToQuaternion) {
  using T = TypeParam;
  const quat<T> q = from_invensense_dmp<T>({kQ30Half, 0, 0, kQ30Half});
  const ld h = 0.70710678118654752440L;
  const ld res = std::fmax(unit<T>(), std::ldexp(1.0L, -31));  // T's resolution or the Q30 rounding
  EXPECT_LE(qdiff(to_ld(q), qld{h, 0, 0, h}), res);
  // 90 degrees about z turns x into y.
  EXPECT_LE(vdiff(to_ld(rotate(q, vec3<T>::unit_x())), vld{0, 1, 0}), 4 * res);
  if constexpr (std::is_same<T, q2_30>::value) {
    EXPECT_EQ(q.w.raw(), kQ30Half);  // exact: the raws are q2_30's
  }
  const invensense_dmp_quat back = to_invensense_dmp(q);
  EXPECT_LE(std::abs(back.w - kQ30Half), fixed_type<T>() ? int(std::ldexp(unit<T>(), 30)) : 64);
  EXPECT_EQ(back.x, 0);
}

TYPED_TEST(SensorTest, Bno055ConvertsToQuaternion) {
  using T = TypeParam;
  const quat<T> q = from_bno055<T>({kQ14Half, 0, 0, kQ14Half});
  EXPECT_NEAR(double(to_ld(q.w)), 11585.0 / 16384, double(unit<T>()));
  EXPECT_NEAR(double(to_ld(q.z)), 11585.0 / 16384, double(unit<T>()));
  EXPECT_EQ(q.x, T(0));
  const bno055_quat back = to_bno055(q);
  EXPECT_EQ(back.w, kQ14Half);
  EXPECT_EQ(back.z, kQ14Half);
  EXPECT_EQ(back.x, 0);
  // Saturation on export: 2.5 does not fit [-2, 2).
  const bno055_quat sat = to_bno055(quat<T>{from_ld<T>(1.9999L), T(-2), T(0), T(0)});
  EXPECT_EQ(sat.x, std::numeric_limits<std::int16_t>::lowest());
}

TYPED_TEST(SensorTest, Bno08xConvertsToQuaternionWithRealLast) {
  using T = TypeParam;
  const bno08x_rotation_vector raw{0, 0, kQ14Half, kQ14Half, 410};
  const quat<T> q = from_bno08x<T>(raw);
  EXPECT_NEAR(double(to_ld(q.w)), 11585.0 / 16384, double(unit<T>()));  // real part -> w
  EXPECT_NEAR(double(to_ld(q.z)), 11585.0 / 16384, double(unit<T>()));
  EXPECT_EQ(q.x, T(0));
  EXPECT_NEAR(double(to_ld(bno08x_accuracy<T>(raw))), 410.0 / 4096, double(angle_unit<T>()));
  const bno08x_rotation_vector back = to_bno08x(q, raw.accuracy);
  EXPECT_EQ(back.real, kQ14Half);
  EXPECT_EQ(back.k, kQ14Half);
  EXPECT_EQ(back.i, 0);
  EXPECT_EQ(back.accuracy, 410);
}

TYPED_TEST(SensorTest, AllZeroReportNormalizesToStatus) {
  using T = TypeParam;
  const quat<T> q = from_bno055<T>({0, 0, 0, 0});
  const result<quat<T>> n = normalize(q);
  EXPECT_EQ(n.code, status::zero_length);
  EXPECT_EQ(n.value, quat<T>::identity());
}

}  // namespace
