// qorient_accuracy_rotation: worst and mean error of the rotation operations (vec, mat, quat, rodrigues, euler)
// per scalar type against a long double reference, printed as a markdown section for docs/accuracy.md.
// Inputs: 100000 seeded random unit quaternions / unit vectors / angles per row (plus the special cases the unit
// tests use); each reference is computed in long double from the same rounded inputs the type saw.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <qorient/euler.hpp>
#include <qorient/quat.hpp>
#include <qorient/rodrigues.hpp>

#include "../lib/rotation_reference.hpp"

namespace {

using namespace qorient;
using ld = long double;
constexpr ld kPi = 3.14159265358979323846264338327950288L;
constexpr int kN = 100000;

using qtest::qld;
using qtest::vld;
using qtest::mul;
using qtest::qdiff;
using qtest::qdiff_sign;
using qtest::vdiff;
template <typename T>
ld L(T v) {
  return static_cast<ld>(v);
}
template <typename T>
qld L(quat<T> q) {
  return {L(q.w), L(q.x), L(q.y), L(q.z)};
}
template <typename T>
vld L(vec3<T> v) {
  return {L(v.x), L(v.y), L(v.z)};
}
template <typename T>
quat<T> Q(qld q) {
  return {T(q.w), T(q.x), T(q.y), T(q.z)};
}
template <typename T>
vec3<T> V(vld v) {
  return {T(v.x), T(v.y), T(v.z)};
}
vld rot(qld q, vld v) { return qtest::rotate(q, v); }
ld wrap(ld d) { return std::fabs(qtest::wrap_pi(d)); }
qld axis_q(int axis, ld t) {
  return {std::cos(t / 2), axis == 0 ? std::sin(t / 2) : 0, axis == 1 ? std::sin(t / 2) : 0,
          axis == 2 ? std::sin(t / 2) : 0};
}
class rng {
 public:
  explicit rng(unsigned s) : r_(s) {}
  qld quat() { return r_.unit_quat(); }
  vld vec() { return r_.unit_vec(); }
  ld uni(ld lo, ld hi) { return r_.uniform(lo, hi); }

 private:
  qtest::rng r_;
};

struct stat {
  ld max = 0, sum = 0;
  long n = 0;
  void add(ld e) {
    max = std::fmax(max, e);
    sum += e;
    ++n;
  }
};

template <typename T>
ld unit() {
  return L(scalar_traits<T>::epsilon());
}

template <typename T>
void row(const char* type, const char* op, const stat& s, const char* bound_text) {
  const ld u = unit<T>();
  std::printf("| %s | %s | %.3Lg | %.3Lg | %.2Lf | %s |\n", op, type, s.max, s.sum / ld(s.n ? s.n : 1), s.max / u,
              bound_text);
}

template <typename T>
void measure(const char* type) {
  using A = angle_t<T>;
  const bool fx = scalar_traits<T>::is_fixed;
  {
    rng r(1);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const quat<T> a = Q<T>(r.quat()), b = Q<T>(r.quat());
      s.add(qdiff(L(a * b), mul(L(a), L(b))));
    }
    row<T>(type, "quaternion product", s, fx ? "1 LSB" : "float 4e-7");
  }
  {
    rng r(2);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const quat<T> q = Q<T>(r.quat());
      const vec3<T> v = V<T>(r.vec());
      s.add(vdiff(L(rotate(q, v)), rot(L(q), L(v))));
    }
    row<T>(type, "rotate(q, v)", s, fx ? "4 LSB" : "float 4e-7");
  }
  {
    rng r(3);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const quat<T> q = Q<T>(r.quat());
      const qld a = L(q);
      const mat3<T> m = to_mat3(q);
      const ld w = a.w, x = a.x, y = a.y, z = a.z;
      const ld ref[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
                         2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
                         2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
      ld e = 0;
      for (int k = 0; k < 9; ++k) e = std::fmax(e, std::fabs(L(m.m[k]) - ref[k]));
      s.add(e);
    }
    row<T>(type, "to_mat3 (per entry)", s, fx ? "1 LSB" : "4e-7");
  }
  {
    rng r(4);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const quat<T> q = Q<T>(r.quat());
      s.add(qdiff_sign(L(from_mat3(to_mat3(q))), L(q)));
    }
    row<T>(type, "from_mat3(to_mat3(q)) vs q", s, "4x product + matrix rounding");
  }
  {
    rng r(11);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const mat3<T> a = to_mat3(Q<T>(r.quat())), b = to_mat3(Q<T>(r.quat()));
      const mat3<T> p = a * b;
      ld e = 0;
      for (std::size_t row = 0; row < 3; ++row)
        for (std::size_t col = 0; col < 3; ++col) {
          ld ref = 0;
          for (std::size_t k = 0; k < 3; ++k) ref += L(a(row, k)) * L(b(k, col));
          e = std::fmax(e, std::fabs(L(p(row, col)) - ref));
        }
      s.add(e);
    }
    row<T>(type, "mat3 product (per entry)", s, fx ? "0.5 LSB" : "2 units");
  }
  {
    rng r(12);
    stat s, p;
    for (int i = 0; i < kN; ++i) {
      const quat<T> q = Q<T>(r.quat());
      s.add(qdiff(L(exp(log(q))), L(canonical(q))));
      const quat<T> h = pow(q, T(0.5));
      p.add(qdiff(L(h * h), L(canonical(q))));
    }
    row<T>(type, "exp(log(q)) vs canonical(q)", s, "8 units");
    row<T>(type, "pow(q, 0.5)^2 vs canonical(q)", p, "12 units + 4 angle units");
  }
  {
    rng r(5);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const qld u = r.quat();
      const ld k = r.uni(0.5L, 1.5L);
      const quat<T> q = Q<T>(qld{u.w * k, u.x * k, u.y * k, u.z * k});
      const qld a = L(q);
      const ld n = std::sqrt(a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z);
      s.add(qdiff(L(normalize(q).value), qld{a.w / n, a.x / n, a.y / n, a.z / n}));
    }
    row<T>(type, "normalize(q), norm(q) in [0.5, 1.5]", s, fx ? "2 LSB" : "2 units");
  }
  {
    rng r(6);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const vec3<T> n = V<T>(r.vec());
      const A t = A(r.uni(-kPi, kPi));
      const vld nl = L(n);
      const ld len = std::sqrt(nl.x * nl.x + nl.y * nl.y + nl.z * nl.z), th = L(t);
      const ld sn = std::sin(th / 2) / len;
      s.add(qdiff(L(from_axis_angle(n, t).value), qld{std::cos(th / 2), nl.x * sn, nl.y * sn, nl.z * sn}));
    }
    row<T>(type, "from_axis_angle", s, fx ? "3 LSB" : "4 units");
  }
  {
    rng r(7);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const quat<T> q = Q<T>(r.quat());
      const qld a = L(q);
      const ld ref = 2 * std::atan2(std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z), std::fabs(a.w));
      s.add(std::fabs(L(to_axis_angle(q).angle) - ref));
    }
    row<T>(type, "to_axis_angle (angle, rad)", s, "3 angle units");
  }
  {
    rng r(8);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const vec3<T> v = V<T>(r.vec()), n = V<T>(r.vec());
      const A t = A(r.uni(-kPi, kPi));
      const vld vl = L(v), nl = L(n);
      const ld th = L(t), c = std::cos(th), sn = std::sin(th);
      const ld d = vl.x * nl.x + vl.y * nl.y + vl.z * nl.z;
      const vld nv{nl.y * vl.z - nl.z * vl.y, nl.z * vl.x - nl.x * vl.z, nl.x * vl.y - nl.y * vl.x};
      const vld ref{c * vl.x + sn * nv.x + (1 - c) * d * nl.x, c * vl.y + sn * nv.y + (1 - c) * d * nl.y,
                    c * vl.z + sn * nv.z + (1 - c) * d * nl.z};
      s.add(vdiff(L(rodrigues(v, n, t).value), ref));
    }
    row<T>(type, "rodrigues(v, n, theta)", s, "6 units + 2 angle units");
  }
  {
    rng r(9);
    stat s;
    for (int i = 0; i < kN; ++i) {
      const vld a = r.vec(), b = r.vec();
      const quat<T> q = rotation_between(V<T>(a), V<T>(b)).value;
      const vld ua = L(normalize(V<T>(a)).value), ub = L(normalize(V<T>(b)).value);
      s.add(vdiff(rot(L(q), ua), ub));
    }
    row<T>(type, "rotate(rotation_between(a, b), a) vs b", s, "4x rotate + 4 units");
  }
  {
    // Euler extraction away from gimbal lock (second >= 0.5 rad from the singularity), all 12 x 2 conventions.
    rng r(10);
    stat s;
    const euler_sequence seqs[] = {euler_sequence::xyz, euler_sequence::xzy, euler_sequence::yxz,
                                   euler_sequence::yzx, euler_sequence::zxy, euler_sequence::zyx,
                                   euler_sequence::xyx, euler_sequence::xzx, euler_sequence::yxy,
                                   euler_sequence::yzy, euler_sequence::zxz, euler_sequence::zyz};
    const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
    stat rt, ex;
    for (int si = 0; si < 12; ++si) {
      for (int fi = 0; fi < 2; ++fi) {
        const euler_frame f = fi == 0 ? euler_frame::intrinsic : euler_frame::extrinsic;
        for (int i = 0; i < kN / 24; ++i) {
          const bool proper = si >= 6;
          const ld a1 = r.uni(-kPi, kPi), a3 = r.uni(-kPi, kPi);
          const ld a2 = proper ? r.uni(0.5L, kPi - 0.5L) : r.uni(-kPi / 2 + 0.5L, kPi / 2 - 0.5L);
          const qld q1 = axis_q(names[si][0] - 'x', a1), q2 = axis_q(names[si][1] - 'x', a2),
                    q3 = axis_q(names[si][2] - 'x', a3);
          const qld ref = fi == 0 ? mul(mul(q1, q2), q3) : mul(mul(q3, q2), q1);
          const quat<T> q = Q<T>(ref);
          const euler_decomposition<T> d = to_euler(q, seqs[si], f);
          s.add(std::fmax(std::fmax(wrap(L(d.angles.first) - a1), wrap(L(d.angles.second) - a2)),
                          wrap(L(d.angles.third) - a3)));
          rt.add(qdiff_sign(L(from_euler(d.angles, seqs[si], f)), L(q)));
          const qtest::euler3 e = qtest::euler_ref(qtest::qnormalize(L(q)), seqs[si], f);
          ex.add(std::fmax(std::fmax(wrap(L(d.angles.first) - e.first), wrap(L(d.angles.second) - e.second)),
                           wrap(L(d.angles.third) - e.third)));
        }
      }
    }
    row<T>(type, "to_euler vs exact angles of the rounded q (rad)", ex, "4x product");
    row<T>(type, "to_euler vs generating angles (rad)", s, "4x product + 2 angle units");
    row<T>(type, "from_euler(to_euler(q)) vs q, random q", rt, "composition");
  }
}

}  // namespace

int main() {
  std::printf("## Rotations (issue 3)\n\n");
  std::printf("Measured by `qorient_accuracy_rotation` (tests/accuracy/rotation_accuracy.cpp): %d seeded random cases "
              "per row, unit inputs, against long double computed from the same rounded inputs. Units: ULP(1) for "
              "float/double (2^-23, 2^-52), one LSB for fixed (q2_30 2^-30, q2_14 2^-14, q16_16 2^-16); angles in "
              "radians. Bounds are those asserted in tests/lib/*_test.cpp.\n\n",
              kN);
  std::printf("| operation | type | max error | mean error | max (units) | asserted bound |\n");
  std::printf("|---|---|---|---|---|---|\n");
  measure<float>("float");
  measure<double>("double");
  measure<q2_30>("q2_30");
  measure<q2_14>("q2_14");
  measure<q16_16>("q16_16");
  return 0;
}
