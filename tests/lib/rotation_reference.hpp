// Long double references for the rotation suites and the accuracy tool (no GoogleTest here): quaternion and
// vector algebra, seeded random rotations, and an independent long double Euler decomposition.
#ifndef QORIENT_TESTS_ROTATION_REFERENCE_HPP
#define QORIENT_TESTS_ROTATION_REFERENCE_HPP

#include <cmath>
#include <random>
#include <string>

#include <qorient/euler.hpp>
#include <qorient/mat.hpp>
#include <qorient/quat.hpp>
#include <qorient/vec.hpp>

namespace qtest {

using ld = long double;
constexpr ld kPiL = 3.14159265358979323846264338327950288L;

template <typename T>
ld to_ld(T v) {
  return static_cast<ld>(v);
}
template <typename T>
T from_ld(ld v) {
  return T(v);
}

struct qld {
  ld w, x, y, z;
};
struct vld {
  ld x, y, z;
};

template <typename T>
qld to_ld(qorient::quat<T> q) {
  return {to_ld(q.w), to_ld(q.x), to_ld(q.y), to_ld(q.z)};
}
template <typename T>
vld to_ld(qorient::vec3<T> v) {
  return {to_ld(v.x), to_ld(v.y), to_ld(v.z)};
}
template <typename T>
qorient::quat<T> from_ld(qld q) {
  return {from_ld<T>(q.w), from_ld<T>(q.x), from_ld<T>(q.y), from_ld<T>(q.z)};
}
template <typename T>
qorient::vec3<T> from_ld(vld v) {
  return {from_ld<T>(v.x), from_ld<T>(v.y), from_ld<T>(v.z)};
}

inline qld mul(qld a, qld b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline qld conj(qld a) { return {a.w, -a.x, -a.y, -a.z}; }
inline vld rotate(qld q, vld v) {
  const qld r = mul(mul(q, qld{0, v.x, v.y, v.z}), conj(q));
  return {r.x, r.y, r.z};
}
inline ld qdiff(qld a, qld b) {
  return std::fmax(std::fmax(std::fabs(a.w - b.w), std::fabs(a.x - b.x)),
                   std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}
// Distance up to sign (q and -q are one rotation).
inline ld qdiff_sign(qld a, qld b) {
  return std::fmin(qdiff(a, b), qdiff(a, qld{-b.w, -b.x, -b.y, -b.z}));
}
inline ld vdiff(vld a, vld b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}
template <typename T>
ld mdiff(const qorient::mat3<T>& a, const qorient::mat3<T>& b) {
  ld e = 0;
  for (int i = 0; i < 9; ++i) e = std::fmax(e, std::fabs(to_ld(a.m[i]) - to_ld(b.m[i])));
  return e;
}
// Rotation angle between two unit quaternions (long double), in radians.
inline ld rot_angle(qld a, qld b) {
  const qld r = mul(conj(a), b);
  return 2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), std::fabs(r.w));
}

inline qld qnormalize(qld q) {
  const ld n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}
inline qld axis_angle_ld(vld n, ld theta) {
  const ld l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  const ld s = std::sin(theta / 2) / l;
  return {std::cos(theta / 2), n.x * s, n.y * s, n.z * s};
}

// Seeded source of inputs: uniform random rotations (Shoemake's subgroup algorithm via normal deviates), unit
// vectors, and angles.
class rng {
 public:
  explicit rng(unsigned seed = 20261214u) : g_(seed) {}
  qld unit_quat() {
    std::normal_distribution<double> n(0.0, 1.0);
    return qnormalize(qld{n(g_), n(g_), n(g_), n(g_)});
  }
  vld unit_vec() {
    std::normal_distribution<double> n(0.0, 1.0);
    const ld x = n(g_), y = n(g_), z = n(g_);
    const ld l = std::sqrt(x * x + y * y + z * z);
    return {x / l, y / l, z / l};
  }
  ld uniform(ld lo, ld hi) { return std::uniform_real_distribution<double>(double(lo), double(hi))(g_); }

 private:
  std::mt19937_64 g_;
};

// Euler sequences by name, for the long double reference.
inline const char* seq_name(qorient::euler_sequence s) {
  static const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  return names[static_cast<int>(s)];
}
inline bool seq_proper(qorient::euler_sequence s) { return static_cast<int>(s) >= 6; }

inline ld wrap_pi(ld d) {
  d = std::fmod(d, 2 * kPiL);
  if (d > kPiL) d -= 2 * kPiL;
  if (d <= -kPiL) d += 2 * kPiL;
  return d;
}

// Exact (long double) Euler angles of a unit q away from gimbal lock, by the classic matrix formulas (independent
// of euler.hpp's quaternion method): extrinsic Tait-Bryan (i, j, k), R = R_k(c) R_j(b) R_i(a), parity e:
// b = asin(-e R[k][i]), a = atan2(e R[k][j], R[k][k]), c = atan2(e R[j][i], R[i][i]); extrinsic proper (i, j, i)
// with m the remaining axis: b = acos(R[i][i]), a = atan2(R[i][j], e R[i][m]), c = atan2(R[j][i], -e R[m][i]).
struct euler3 {
  ld first, second, third;
};
inline euler3 euler_ref(qld q, qorient::euler_sequence s, qorient::euler_frame f) {
  const ld w = q.w, x = q.x, y = q.y, z = q.z;
  const ld R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                      {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                      {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  const char* n = seq_name(s);
  int i = n[0] - 'x', j = n[1] - 'x', k = n[2] - 'x';
  const bool intrinsic = f == qorient::euler_frame::intrinsic;
  if (intrinsic) std::swap(i, k);  // intrinsic (i, j, k) == extrinsic (k, j, i), angles reversed
  euler3 r{};
  if (i != k) {
    // Extrinsic Tait-Bryan: R = R_k(c) R_j(b) R_i(a); e = +1 for cyclic (i, j, k).
    const ld e = (j == (i + 1) % 3) ? 1 : -1;
    r.second = std::asin(std::fmax(-1.0L, std::fmin(1.0L, -e * R[k][i])));
    r.first = std::atan2(e * R[k][j], R[k][k]);
    r.third = std::atan2(e * R[j][i], R[i][i]);
  } else {
    // Extrinsic proper: R = R_i(c) R_j(b) R_i(a); m the third axis, e the parity of (i, j, m).
    const int m = 3 - i - j;
    const ld e = (j == (i + 1) % 3) ? 1 : -1;
    r.second = std::acos(std::fmax(-1.0L, std::fmin(1.0L, R[i][i])));
    r.first = std::atan2(R[i][j], e * R[i][m]);
    r.third = std::atan2(R[j][i], -e * R[m][i]);
  }
  if (intrinsic) std::swap(r.first, r.third);
  return r;
}

}  // namespace qtest

#endif
