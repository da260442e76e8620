// qorient_accuracy_interp: measured max and mean errors of slerp (per input class of issue 4), polar decomposition,
// look_at, perspective + project/unproject and the affine inverses, per scalar type, against long double references
// computed from the rounded inputs. Prints the "Interpolation, polar, affine, camera" section of docs/accuracy.md.
#include <qorient/camera.hpp>
#include <qorient/polar.hpp>
#include <qorient/slerp.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <type_traits>

namespace {

using ld = long double;
using namespace qorient;

struct stat {
  ld max = 0, sum = 0;
  std::size_t n = 0;
  void add(ld e) {
    if (!(e <= max)) max = e;  // NaN propagates as the max
    sum += e;
    ++n;
  }
};

template <typename T>
const char* name() {
  if (std::is_same<T, float>::value) return "float";
  if (std::is_same<T, double>::value) return "double";
  if (std::is_same<T, q2_30>::value) return "q2_30";
  return "q16_16";
}
template <typename T>
constexpr bool fixed_t() {
  return scalar_traits<T>::is_fixed;
}
template <typename T>
ld unit() {
  return static_cast<ld>(scalar_traits<T>::epsilon());
}
template <typename T>
ld L(T v) {
  return static_cast<ld>(v);
}

struct qld {
  ld w, x, y, z;
};
ld qdot(qld a, qld b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
qld qscale(qld a, ld s) { return {a.w * s, a.x * s, a.y * s, a.z * s}; }
qld qnorm(qld a) { return qscale(a, 1 / std::sqrt(qdot(a, a))); }
qld qmul(qld a, qld b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
template <typename T>
qld L(quat<T> q) {
  return {L(q.w), L(q.x), L(q.y), L(q.z)};
}
ld rot_angle(qld a, qld b) {  // rotation angle of a* b
  const qld r = qmul({a.w, -a.x, -a.y, -a.z}, b);
  return 2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), std::fabs(r.w));
}
qld ref_slerp(qld a, qld b, ld t) {
  a = qnorm(a);
  b = qnorm(b);
  if (qdot(a, b) < 0) b = qscale(b, -1);
  const qld d{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}, s{a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
  const ld th = 2 * std::atan2(std::sqrt(qdot(d, d)), std::sqrt(qdot(s, s)));
  if (th == 0) return a;
  const ld k0 = std::sin((1 - t) * th) / std::sin(th), k1 = std::sin(t * th) / std::sin(th);
  return {k0 * a.w + k1 * b.w, k0 * a.x + k1 * b.x, k0 * a.y + k1 * b.y, k0 * a.z + k1 * b.z};
}

struct gen {
  std::mt19937_64 g{20261214};
  qld quat_() {
    std::normal_distribution<double> n(0, 1);
    return qnorm({n(g), n(g), n(g), n(g)});
  }
  ld uni(ld lo, ld hi) { return std::uniform_real_distribution<double>(double(lo), double(hi))(g); }
  qld small_rot(ld max_angle) {
    std::normal_distribution<double> n(0, 1);
    const ld x = n(g), y = n(g), z = n(g), l = std::sqrt(x * x + y * y + z * z), a = uni(0, max_angle);
    return {std::cos(a / 2), std::sin(a / 2) * x / l, std::sin(a / 2) * y / l, std::sin(a / 2) * z / l};
  }
};

template <typename T>
quat<T> Q(qld q) {
  return {T(q.w), T(q.x), T(q.y), T(q.z)};
}

template <typename T>
void slerp_rows() {
  const char* classes[5] = {"random", "nearly equal (< 1e-4 rad)", "nearly antipodal (dot < -0.9999)",
                            "\\|dot\\| within 50 ULP of 1", "random"};
  for (int c = 0; c < 5; ++c) {
    gen r;
    stat ang, nrm, comp;
    for (int i = 0; i < 50000; ++i) {
      const qld a0 = r.quat_();
      qld b0{};
      switch (c) {
        case 0: case 4: b0 = r.quat_(); break;
        case 1: b0 = qmul(a0, r.small_rot(1e-4L)); break;
        case 2: b0 = qscale(qmul(a0, r.small_rot(0.028L)), -1); break;
        default: b0 = qmul(a0, r.small_rot(2 * std::sqrt(2 * 50 * unit<T>()))); break;
      }
      const quat<T> a = Q<T>(a0), b = Q<T>(b0);
      const ld ts[4] = {0, 1, 0.5L, c == 4 ? r.uni(-1, 1.9L) : r.uni(0, 1)};
      for (ld tl : ts) {
        const T t = T(tl);
        const qld g = L(slerp(a, b, t)), e = ref_slerp(L(a), L(b), L(t));
        ang.add(rot_angle(qnorm(g), e));
        nrm.add(std::fabs(std::sqrt(qdot(g, g)) - 1));
        comp.add(std::fmax(std::fmax(std::fabs(g.w - e.w), std::fabs(g.x - e.x)),
                           std::fmax(std::fabs(g.y - e.y), std::fabs(g.z - e.z))) /
                 unit<T>());
      }
    }
    std::printf("| slerp | %s | %s, t in {0, 1, 1/2, random in %s} | %.3Lg rad | %.3Lg rad | %.3Lg | %.3Lg | %zu |\n",
                name<T>(), classes[c], c == 4 ? "[-1, 1.9]" : "[0, 1]", ang.max, ang.sum / ang.n, nrm.max, comp.max,
                ang.n);
  }
}

// Long double references of look_at and perspective.
struct m4 {
  ld m[16];  // column-major
};
m4 ref_look_at(const ld e[3], const ld c[3], const ld u[3]) {
  ld f[3] = {c[0] - e[0], c[1] - e[1], c[2] - e[2]};
  ld fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (ld& v : f) v /= fl;
  ld s[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0]};
  const ld sl = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  for (ld& v : s) v /= sl;
  const ld w[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
  m4 r{};
  for (int j = 0; j < 3; ++j) {
    r.m[4 * j + 0] = s[j];
    r.m[4 * j + 1] = w[j];
    r.m[4 * j + 2] = -f[j];
  }
  r.m[12] = -(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]);
  r.m[13] = -(w[0] * e[0] + w[1] * e[1] + w[2] * e[2]);
  r.m[14] = f[0] * e[0] + f[1] * e[1] + f[2] * e[2];
  r.m[15] = 1;
  return r;
}

template <typename T>
void matrix_rows() {
  gen r;
  stat polar_rs, polar_r, svd_r, lookat, persp, roundtrip, inv, invtrs;
  stat fw_rs, fw_r, fw_svd_r;  // float computing in float (detail::decomp_work_t<float> on Cortex-M0+/M4F)
  stat refl_rs, fw_refl_rs;    // the reflection A J, J = diag(1, -1, 1): Newton's reflection case
  for (int i = 0; i < 5000; ++i) {
    // Polar: A = R K, K SPD with eigenvalues in [0.5, 2].
    const qld q = r.quat_(), qk = r.quat_();
    const mat3<ld> rq = to_mat3(quat<ld>{q.w, q.x, q.y, q.z}), v = to_mat3(quat<ld>{qk.w, qk.x, qk.y, qk.z});
    const ld dg[3] = {r.uni(0.5L, 2), r.uni(0.5L, 2), r.uni(0.5L, 2)};
    mat3<T> a{};
    for (std::size_t ii = 0; ii < 3; ++ii)
      for (std::size_t j = 0; j < 3; ++j) {
        ld s = 0;
        for (std::size_t m = 0; m < 3; ++m) {
          ld kmj = 0;
          for (std::size_t k = 0; k < 3; ++k) kmj += v(m, k) * dg[k] * v(j, k);
          s += rq(ii, m) * kmj;
        }
        a(ii, j) = T(s);
      }
    // |R S - x| of a decomposition p of x, in units.
    auto rs_error = [](const polar_decomposition<T>& p, const mat3<T>& x) {
      const mat3<T> rs = p.rotation * p.stretch;
      ld e = 0;
      for (int k = 0; k < 9; ++k) e = std::fmax(e, std::fabs(L(rs.m[k]) - L(x.m[k])));
      return e / unit<T>();
    };
    // |R S - A| of the Newton result pn, |R - R_exact| of it and of the SVD result pv, in units, into the three stats.
    auto record = [&](const polar_decomposition<T>& pn, const polar_decomposition<T>& pv, stat& rs_s, stat& r_s,
                      stat& svd_s) {
      ld e_r = 0, e_s = 0;
      for (int k = 0; k < 9; ++k) {
        e_r = std::fmax(e_r, std::fabs(L(pn.rotation.m[k]) - rq.m[k]));
        e_s = std::fmax(e_s, std::fabs(L(pv.rotation.m[k]) - rq.m[k]));
      }
      rs_s.add(rs_error(pn, a));
      r_s.add(e_r / unit<T>());
      svd_s.add(e_s / unit<T>());
    };
    record(polar(a), polar_svd(a), polar_rs, polar_r, svd_r);
    if constexpr (std::is_same<T, float>::value)
      record(detail::polar_in<T>(a, true), detail::polar_in<T>(a, false), fw_rs, fw_r, fw_svd_r);
    // |R S - A J| of the reflection case (status not_rotation, S with one negative eigenvalue).
    mat3<T> aj = a;
    for (std::size_t k = 0; k < 3; ++k) aj(k, 1) = -aj(k, 1);
    refl_rs.add(rs_error(polar(aj), aj));
    if constexpr (std::is_same<T, float>::value) fw_refl_rs.add(rs_error(detail::polar_in<T>(aj, true), aj));
    // look_at.
    const ld e[3] = {r.uni(-10, 10), r.uni(-10, 10), r.uni(-10, 10)}, c[3] = {r.uni(-10, 10), r.uni(-10, 10),
                                                                              r.uni(-10, 10)};
    const vec3<T> te{T(e[0]), T(e[1]), T(e[2])}, tc{T(c[0]), T(c[1]), T(c[2])};
    const ld er[3] = {L(te.x), L(te.y), L(te.z)}, cr[3] = {L(tc.x), L(tc.y), L(tc.z)}, up[3] = {0, 1, 0};
    const m4 ref = ref_look_at(er, cr, up);
    const mat4<T> got = look_at(te, tc, vec3<T>::unit_y()).value;
    ld el = 0;
    for (int k = 0; k < 16; ++k) el = std::fmax(el, std::fabs(L(got.m[k]) - ref.m[k]) / (k >= 12 ? 10 : 1));
    lookat.add(el / unit<T>());
    // perspective entries.
    const ld fovy = r.uni(0.3L, 2.5L), asp = r.uni(0.5L, 2.5L), n = 0.1L, fa = 100;
    const mat4<T> pm = perspective(angle_t<T>(fovy), T(asp), T(n), T(fa)).value;
    const ld fr = L(angle_t<T>(fovy)), ar = L(T(asp)), nr = L(T(n));
    const ld f = 1 / std::tan(fr / 2);
    const ld pe[5] = {f / ar, f, (fa + nr) / (nr - fa), 2 * fa * nr / (nr - fa), -1};
    const ld pg[5] = {L(pm(0, 0)), L(pm(1, 1)), L(pm(2, 2)), L(pm(2, 3)), L(pm(3, 2))};
    ld ep = 0;
    for (int k = 0; k < 5; ++k) ep = std::fmax(ep, std::fabs(pg[k] - pe[k]) / std::fmax(ld(1), std::fabs(pe[k])));
    persp.add(ep / unit<T>());
    // project -> unproject of points within 2 of the origin, seen from eye.
    const mat4<T> pv = pm * got;
    const vec3<T> pt{T(r.uni(-2, 2)), T(r.uni(-2, 2)), T(r.uni(-2, 2))};
    const result<vec3<T>> nd = project(pv, pt);
    if (nd.ok()) {
      const result<vec3<T>> back = unproject(pv, nd.value);
      roundtrip.add(std::fmax(std::fmax(std::fabs(L(back.value.x) - L(pt.x)), std::fabs(L(back.value.y) - L(pt.y))),
                              std::fabs(L(back.value.z) - L(pt.z))));
    }
    // inverse vs inverse_trs of T R S.
    const vec3<T> tt{T(r.uni(-5, 5)), T(r.uni(-5, 5)), T(r.uni(-5, 5))};
    const quat<T> rr = Q<T>(r.quat_());
    const vec3<T> ss{T(r.uni(0.5L, 2)), T(r.uni(0.5L, 2)), T(r.uni(0.5L, 2))};
    const mat4<T> m = translation(tt) * rotation(rr) * scaling(ss);
    const mat4<T> i1 = inverse(m).value * m, i2 = inverse_trs(tt, rr, ss).value * m;
    ld e1 = 0, e2 = 0;
    for (int k = 0; k < 16; ++k) {
      const ld id = (k % 5 == 0) ? 1 : 0;
      e1 = std::fmax(e1, std::fabs(L(i1.m[k]) - id));
      e2 = std::fmax(e2, std::fabs(L(i2.m[k]) - id));
    }
    inv.add(e1 / unit<T>());
    invtrs.add(e2 / unit<T>());
  }
  const char* u = fixed_t<T>() ? "LSB" : "ULP(1)";
  std::printf("| polar (Newton): \\|R S - A\\| | %s | A = R K, eig(K) in [0.5, 2] | %.3Lg | %.3Lg | %s | %zu |\n",
              name<T>(), polar_rs.max, polar_rs.sum / polar_rs.n, u, polar_rs.n);
  std::printf("| polar (Newton): \\|R - R_exact\\| | %s | same | %.3Lg | %.3Lg | %s | %zu |\n", name<T>(), polar_r.max,
              polar_r.sum / polar_r.n, u, polar_r.n);
  std::printf("| polar_svd: \\|R - R_exact\\| | %s | same | %.3Lg | %.3Lg | %s | %zu |\n", name<T>(), svd_r.max,
              svd_r.sum / svd_r.n, u, svd_r.n);
  std::printf("| polar (Newton), reflection: \\|R S - A J\\| | %s | the same A, J = diag(1, -1, 1) | %.3Lg | %.3Lg | %s "
              "| %zu |\n",
              name<T>(), refl_rs.max, refl_rs.sum / refl_rs.n, u, refl_rs.n);
  if (fw_rs.n != 0) {
    const char* w = "float, computing in float (Cortex-M0+, M4F)";
    std::printf("| polar (Newton): \\|R S - A\\| | %s | same | %.3Lg | %.3Lg | %s | %zu |\n", w, fw_rs.max,
                fw_rs.sum / fw_rs.n, u, fw_rs.n);
    std::printf("| polar (Newton): \\|R - R_exact\\| | %s | same | %.3Lg | %.3Lg | %s | %zu |\n", w, fw_r.max,
                fw_r.sum / fw_r.n, u, fw_r.n);
    std::printf("| polar_svd: \\|R - R_exact\\| | %s | same | %.3Lg | %.3Lg | %s | %zu |\n", w, fw_svd_r.max,
                fw_svd_r.sum / fw_svd_r.n, u, fw_svd_r.n);
    std::printf("| polar (Newton), reflection: \\|R S - A J\\| | %s | same | %.3Lg | %.3Lg | %s | %zu |\n", w,
                fw_refl_rs.max, fw_refl_rs.sum / fw_refl_rs.n, u, fw_refl_rs.n);
  }
  std::printf("| look_at (translation column / 10) | %s | eye, center in [-10, 10]^3, up y | %.3Lg | %.3Lg | %s "
              "| %zu |\n",
              name<T>(), lookat.max, lookat.sum / lookat.n, u, lookat.n);
  std::printf("| perspective (relative to max(1, \\|entry\\|)) | %s | fovy in [0.3, 2.5], near 0.1, far 100 | %.3Lg | "
              "%.3Lg | %s | %zu |\n",
              name<T>(), persp.max, persp.sum / persp.n, u, persp.n);
  std::printf("| unproject(project(p)) - p | %s | p in [-2, 2]^3, the look_at views above | %.3Lg | %.3Lg | absolute | "
              "%zu |\n",
              name<T>(), roundtrip.max, roundtrip.sum / roundtrip.n, roundtrip.n);
  std::printf("| inverse(M) M - I | %s | M = T R S, \\|t\\| <= 5, s in [0.5, 2] | %.3Lg | %.3Lg | %s | %zu |\n",
              name<T>(), inv.max, inv.sum / inv.n, u, inv.n);
  std::printf("| inverse_trs(t, r, s) M - I | %s | same | %.3Lg | %.3Lg | %s | %zu |\n", name<T>(), invtrs.max,
              invtrs.sum / invtrs.n, u, invtrs.n);
}

}  // namespace

int main() {
  std::printf("## Interpolation, polar decomposition, affine and camera matrices\n\n");
  std::printf("Made by `qorient_accuracy_interp` (tests/accuracy/interp_accuracy.cpp); reference: long double from the "
              "rounded inputs. Slerp: the rotation angle between result and exact slerp, \\|norm - 1\\|, and the "
              "largest "
              "component error in units of the type (ULP(1) for float/double, LSB for fixed). Issue 4 targets: float "
              "<= 1.5e-7 rad and \\|norm - 1\\| <= 1.2e-7, q2_30 <= 8 LSB.\n\n");
  std::printf("| function | type | inputs | max angle error | mean angle error | max \\|norm - 1\\| | max component "
              "error (units) | samples |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  slerp_rows<float>();
  slerp_rows<double>();
  slerp_rows<q2_30>();
  slerp_rows<q16_16>();
  std::printf("\n| function | type | inputs | max error | mean error | unit | samples |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  matrix_rows<float>();
  matrix_rows<double>();
  matrix_rows<q16_16>();
  std::printf("\n");
  return 0;
}
