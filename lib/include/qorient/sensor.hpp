// Quaternions as orientation sensors put them on the wire, and back. Each format is a raw struct in the sensor's
// own component order and scale, a byte decoder/encoder in its byte order, and conversions to and from quat<T>
// for any scalar T (exact to q2_30 / q2_14 raws; rounded to nearest and saturated the other way).
//
//   format                          components          scale         bytes on the wire
//   InvenSense MPU DMP quaternion   int32 w, x, y, z    Q30: 2^30=1   16, big-endian per int32 (DMP FIFO packet)
//   Bosch BNO055 QUA_DATA           int16 w, x, y, z    2^14 = 1      8, little-endian per int16, registers
//                                                                     0x20 (QUA_DATA_W_LSB) to 0x27
//   CEVA/Bosch BNO08x (SH-2)        int16 i, j, k, real Q14: 2^14=1   8 (+2: accuracy, Q12 rad), little-endian,
//     rotation vector report 0x05                                     after the 4-byte report header
//
// The decoded quaternion is not renormalised (sensors emit |q| = 1 to a few LSB; a BNO055 that has not started
// fusion emits all zeros): call normalize() where a unit quaternion is required; it reports zero_length for zeros.
#ifndef QORIENT_SENSOR_HPP
#define QORIENT_SENSOR_HPP

#include <cstdint>

#include <qorient/fixed.hpp>
#include <qorient/quat.hpp>

namespace qorient {

struct invensense_dmp_quat {
  std::int32_t w, x, y, z;  // Q30
};
struct bno055_quat {
  std::int16_t w, x, y, z;  // 1.0 = 2^14
};
struct bno08x_rotation_vector {
  std::int16_t i, j, k, real;  // Q14
  std::int16_t accuracy;       // estimated heading accuracy, radians in Q12 (0 when absent)
};

namespace detail {
constexpr std::int32_t signed32(std::uint32_t u) noexcept {
  return u < 0x80000000u ? static_cast<std::int32_t>(u) : -static_cast<std::int32_t>(~u) - 1;
}
constexpr std::int16_t signed16(std::uint16_t u) noexcept {
  return u < 0x8000u ? static_cast<std::int16_t>(u) : static_cast<std::int16_t>(-static_cast<int>(~u & 0xffffu) - 1);
}
constexpr std::int32_t load_be32(const std::uint8_t* b) noexcept {
  return signed32((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) |
                  std::uint32_t(b[3]));
}
constexpr std::int16_t load_le16(const std::uint8_t* b) noexcept {
  return signed16(static_cast<std::uint16_t>(std::uint32_t(b[0]) | (std::uint32_t(b[1]) << 8)));
}
constexpr void store_be32(std::int32_t v, std::uint8_t* b) noexcept {
  const std::uint32_t u = static_cast<std::uint32_t>(v);  // modulo 2^32: well defined
  b[0] = static_cast<std::uint8_t>(u >> 24);
  b[1] = static_cast<std::uint8_t>((u >> 16) & 0xffu);
  b[2] = static_cast<std::uint8_t>((u >> 8) & 0xffu);
  b[3] = static_cast<std::uint8_t>(u & 0xffu);
}
constexpr void store_le16(std::int16_t v, std::uint8_t* b) noexcept {
  const std::uint16_t u = static_cast<std::uint16_t>(v);
  b[0] = static_cast<std::uint8_t>(u & 0xffu);
  b[1] = static_cast<std::uint8_t>(u >> 8);
}
}  // namespace detail

// InvenSense MPU-6050/6500/9250 DMP (Motion Driver dmp_read_fifo "quat": long[4], w x y z, Q30)
constexpr invensense_dmp_quat decode_invensense_dmp(const std::uint8_t (&bytes)[16]) noexcept {
  return {detail::load_be32(bytes), detail::load_be32(bytes + 4), detail::load_be32(bytes + 8),
          detail::load_be32(bytes + 12)};
}
constexpr void encode_invensense_dmp(invensense_dmp_quat raw, std::uint8_t (&bytes)[16]) noexcept {
  detail::store_be32(raw.w, bytes);
  detail::store_be32(raw.x, bytes + 4);
  detail::store_be32(raw.y, bytes + 8);
  detail::store_be32(raw.z, bytes + 12);
}
// Exact for T = q2_30 (the raws are its raws); rounded for q2_14 / q16_16 / float.
template <typename T>
constexpr quat<T> from_invensense_dmp(invensense_dmp_quat raw) noexcept {
  return {T(q2_30::from_raw(raw.w)), T(q2_30::from_raw(raw.x)), T(q2_30::from_raw(raw.y)), T(q2_30::from_raw(raw.z))};
}
// Rounded to nearest, saturated to [-2, 2 - 2^-30].
template <typename T>
constexpr invensense_dmp_quat to_invensense_dmp(quat<T> q) noexcept {
  return {q2_30(q.w).raw(), q2_30(q.x).raw(), q2_30(q.y).raw(), q2_30(q.z).raw()};
}

// Bosch BNO055 (datasheet 3.6.5.5, table 3-31: 1 quaternion unit = 2^14 LSB; registers w, x, y, z)
constexpr bno055_quat decode_bno055(const std::uint8_t (&bytes)[8]) noexcept {
  return {detail::load_le16(bytes), detail::load_le16(bytes + 2), detail::load_le16(bytes + 4),
          detail::load_le16(bytes + 6)};
}
constexpr void encode_bno055(bno055_quat raw, std::uint8_t (&bytes)[8]) noexcept {
  detail::store_le16(raw.w, bytes);
  detail::store_le16(raw.x, bytes + 2);
  detail::store_le16(raw.y, bytes + 4);
  detail::store_le16(raw.z, bytes + 6);
}
template <typename T>
constexpr quat<T> from_bno055(bno055_quat raw) noexcept {
  return {T(q2_14::from_raw(raw.w)), T(q2_14::from_raw(raw.x)), T(q2_14::from_raw(raw.y)), T(q2_14::from_raw(raw.z))};
}
template <typename T>
constexpr bno055_quat to_bno055(quat<T> q) noexcept {
  return {q2_14(q.w).raw(), q2_14(q.x).raw(), q2_14(q.y).raw(), q2_14(q.z).raw()};
}

// CEVA/Bosch BNO08x, SH-2 rotation vector (report 0x05; also game rotation vector 0x08 without accuracy):
// the vector part FIRST (i, j, k), then the real part, Q14; accuracy Q12 radians (SH-2 reference manual 6.5.18).
// `bytes` starts at the i field, after the report ID, sequence number, status and delay bytes.
constexpr bno08x_rotation_vector decode_bno08x(const std::uint8_t (&bytes)[8]) noexcept {
  return {detail::load_le16(bytes), detail::load_le16(bytes + 2), detail::load_le16(bytes + 4),
          detail::load_le16(bytes + 6), 0};
}
constexpr bno08x_rotation_vector decode_bno08x(const std::uint8_t (&bytes)[10]) noexcept {
  return {detail::load_le16(bytes), detail::load_le16(bytes + 2), detail::load_le16(bytes + 4),
          detail::load_le16(bytes + 6), detail::load_le16(bytes + 8)};
}
constexpr void encode_bno08x(bno08x_rotation_vector raw, std::uint8_t (&bytes)[10]) noexcept {
  detail::store_le16(raw.i, bytes);
  detail::store_le16(raw.j, bytes + 2);
  detail::store_le16(raw.k, bytes + 4);
  detail::store_le16(raw.real, bytes + 6);
  detail::store_le16(raw.accuracy, bytes + 8);
}
template <typename T>
constexpr quat<T> from_bno08x(bno08x_rotation_vector raw) noexcept {
  return {T(q2_14::from_raw(raw.real)), T(q2_14::from_raw(raw.i)), T(q2_14::from_raw(raw.j)),
          T(q2_14::from_raw(raw.k))};
}
// The accuracy estimate in radians, as T's angle type.
template <typename T>
constexpr angle_t<T> bno08x_accuracy(bno08x_rotation_vector raw) noexcept {
  return angle_t<T>(fixed<std::int16_t, std::int32_t, 12>::from_raw(raw.accuracy));
}
// accuracy_q12: the accuracy field to send (default 0).
template <typename T>
constexpr bno08x_rotation_vector to_bno08x(quat<T> q, std::int16_t accuracy_q12 = 0) noexcept {
  return {q2_14(q.x).raw(), q2_14(q.y).raw(), q2_14(q.z).raw(), q2_14(q.w).raw(), accuracy_q12};
}

}  // namespace qorient

#endif
