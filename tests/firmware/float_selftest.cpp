// Firmware self-test of the float results: every function group on deterministic inputs, each value compared with
// the host's (golden_float.hpp; regenerate with `qorient_fw_float_host --golden`) within the group's tolerance, the
// sum of the documented worst errors of the two code paths (docs/accuracy.md): the host evaluates float functions
// in double and its decompositions in double, Cortex-M0+/M4F use single-precision kernels (sin, cos, atan2, asin,
// acos: 2 ULP; rsqrt on M4F: 1 ULP) and decompose in float (detail::decomp_work_t). Each group prints its largest
// difference in its unit. Exact where both paths are the same IEEE operations (sqrt, the products, slerp in double).
#include <qorient/qorient.hpp>
#include <qorient/affine.hpp>
#include <qorient/arcball.hpp>
#include <qorient/camera.hpp>
#include <qorient/euler.hpp>
#include <qorient/polar.hpp>
#include <qorient/slerp.hpp>

#include "fwtest.hpp"

#include "golden_float.hpp"

#if !defined(QORIENT_FW_TARGET)
#include <cstdio>
#include <cstring>
#endif

namespace {

using namespace qorient;

fwtest::lcg g_in{4242u};
// A float in [-scale, scale) with 24 significant bits, the same on every target.
float uni(float scale = 1.0f) {
  return static_cast<float>(static_cast<std::int32_t>(g_in.next()) >> 8) * (scale * 0x1p-23f);
}
quatf unit_quat() { return normalize(quatf{uni(), uni(), uni(), uni()}).value; }

// Spacing of float at |x| (the unit of the relative rows), and at max(1, |x|) (the absolute rows, "ULP(1)").
float ulp_at(float x) {
  const float a = qorient::abs(x);
  if (a < 0x1p-126f) return 0x1p-149f;
  float u = 0x1p-149f;
  while (u * 0x1p23f * 2.0f <= a) u *= 2.0f;
  return u;
}

enum class unit { rel, abs1 };

// Golden mode (host): prints each value; check mode: compares value i of the group with want[i].
struct sink {
  bool golden = false;
  const float* want = nullptr;
  unsigned n = 0, i = 0;
  unit u = unit::abs1;
  float worst = 0.0f;
  bool bad = false;
  void operator()(float v) {
#if !defined(QORIENT_FW_TARGET)
    if (golden) {
      std::printf("%s%a", i % 6 == 0 ? "\n    " : " ", static_cast<double>(v));
      std::printf("f,");
      ++i;
      return;
    }
#endif
    if (i >= n || !isfinite(v)) {
      bad = true;
      ++i;
      return;
    }
    const float w = want[i++];
    const float d = qorient::abs(v - w) / ulp_at(u == unit::rel ? w : qorient::max(1.0f, qorient::abs(w)));
    worst = qorient::max(worst, d);
  }
  void quat(const quatf& q) { (*this)(q.w), (*this)(q.x), (*this)(q.y), (*this)(q.z); }
  void vec(const vec3f& v) { (*this)(v.x), (*this)(v.y), (*this)(v.z); }
  void mat(const mat3f& m) {
    for (float v : m.m) (*this)(v);
  }
  void mat(const mat4f& m) {
    for (float v : m.m) (*this)(v);
  }
};

// sqrt: correctly rounded everywhere (tolerance 0).
void g_sqrt(sink& s) {
  for (int i = 0; i < 60; ++i) s(qorient::sqrt(qorient::abs(uni(100.0f))));
}
// sin, cos, atan2, asin, acos: 2 ULP each path (relative).
void g_trig(sink& s) {
  for (int i = 0; i < 60; ++i) {
    const float x = uni(10.0f), y = uni(), z = uni();
    s(qorient::sin(x)), s(qorient::cos(x)), s(qorient::atan2(y, z)), s(qorient::asin(y)), s(qorient::acos(z));
  }
}
// Products, rotation, normalize (rsqrt 1 ULP on M4F), matrix conversions: 3 ULP(1) (rotate 2.95e-7 = 2.5).
void g_quat(sink& s) {
  for (int i = 0; i < 30; ++i) {
    const quatf a = unit_quat(), b = unit_quat();
    const vec3f v{uni(), uni(), uni()};
    s.quat(a * b);
    s.vec(rotate(a, v));
    s.quat(normalize(quatf{uni(), uni(), uni(), uni()}).value);
    s.mat(to_mat3(a));
    s.quat(from_mat3(to_mat3(b)));
  }
}
// to_euler (atan2/asin kernels: 2 ULP each path, 1.19e-7 rad measured on the host) and from_euler: 6 ULP(1).
void g_euler(sink& s) {
  for (int i = 0; i < 24; ++i) {
    const quatf q = unit_quat();
    const euler_sequence seq = static_cast<euler_sequence>(i % 12);
    const euler_frame fr = i % 2 ? euler_frame::extrinsic : euler_frame::intrinsic;
    const euler_decomposition<float> e = to_euler(q, seq, fr);
    s(e.angles.first), s(e.angles.second), s(e.angles.third);
    s.quat(from_euler(euler_angles<float>{uni(3.0f), uni(1.5f), uni(3.0f)}, seq, fr));
  }
}
// slerp, nlerp and blend compute in double on every target: 0.
void g_slerp(sink& s) {
  for (int i = 0; i < 30; ++i) {
    const quatf a = unit_quat(), b = unit_quat();
    const float t = uni() * 0.5f + 0.5f;
    s.quat(slerp(a, b, t));
    s.quat(nlerp(a, b, t));
  }
}
// polar / polar_svd: R |R - R_exact| 0.48 (host) + 1.34 / 2.3 (in float), S via |R S - A| 2 + 4: 8 ULP(1).
void g_polar(sink& s) {
  for (int i = 0; i < 24; ++i) {
    const quatf q = unit_quat(), k = unit_quat();
    const mat3f v = to_mat3(k);
    // Singular values in [0.5, 2]; well apart for the reflections (else the flipped direction is ill-conditioned).
    const bool mirror = i % 3 == 2;
    const float d0 = mirror ? 0.6f + 0.1f * uni() : 0.5f + 0.75f * (uni() + 1.0f);
    const float d1 = mirror ? 1.1f + 0.1f * uni() : 0.5f + 0.75f * (uni() + 1.0f);
    const float d2 = mirror ? 1.8f + 0.2f * uni() : 0.5f + 0.75f * (uni() + 1.0f);
    const float d[3] = {d0, d1, d2};
    mat3f kk{};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) kk(r, c) = v(r, 0) * d[0] * v(c, 0) + v(r, 1) * d[1] * v(c, 1) + v(r, 2) * d[2] * v(c, 2);
    mat3f a = to_mat3(q) * kk;
    if (mirror)
      for (std::size_t r = 0; r < 3; ++r) a(r, 1) = -a(r, 1);
    const polar_decomposition<float> p = polar(a), ps = polar_svd(a);
    s.mat(p.rotation), s.mat(p.stretch), s.mat(ps.rotation), s.mat(ps.stretch);
  }
}
// average (Jacobi in float on M0+/M4F): the unit test's 64 ULP(1) between the two working types.
void g_average(sink& s) {
  for (int i = 0; i < 20; ++i) {
    const quatf c = unit_quat();
    quatf q[4];
    float w[4];
    for (int j = 0; j < 4; ++j) {
      q[j] = normalize(c + quatf{uni(0.2f), uni(0.2f), uni(0.2f), uni(0.2f)}).value;
      w[j] = 0.25f + 0.125f * (uni() + 1.0f);
    }
    s.quat(average(q, w).value);
  }
}
// look_at (2 ULP(1)), perspective (1.35), a T R S matrix's inverse (3): 6 ULP(1).
void g_camera(sink& s) {
  for (int i = 0; i < 16; ++i) {
    const vec3f eye{uni(10.0f), uni(10.0f), uni(10.0f)}, centre{uni(10.0f), uni(10.0f), uni(10.0f)};
    s.mat(look_at(eye, centre, vec3f::unit_y()).value);
    // (each draw named first: the order in which function arguments are evaluated differs between compilers)
    const float fovy = 0.4f + 1.0f * (uni() + 1.0f), aspect = 1.0f + 0.5f * (uni() + 1.0f);
    s.mat(perspective(angle_t<float>(fovy), aspect, 0.1f, 100.0f).value);
    const vec3f t{uni(5.0f), uni(5.0f), uni(5.0f)};
    const quatf r = unit_quat();
    const vec3f sc{1.0f + 0.5f * uni(), 1.0f + 0.5f * uni(), 1.0f + 0.5f * uni()};
    const mat4f m = translation(t) * rotation(r) * scaling(sc);
    s.mat(inverse(m).value);
  }
}
// One arcball drag (8 ULP measured bound each path, docs/accuracy.md): 16 ULP(1).
void g_arcball(sink& s) {
  const arcball_viewport<std::int32_t> vp = arcball_viewport<std::int32_t>::from_rect(0, 0, 800, 600);
  for (int i = 0; i < 40; ++i) {
    const arcball_point<std::int32_t> p1{static_cast<std::int32_t>(g_in.next() % 800u),
                                         static_cast<std::int32_t>(g_in.next() % 600u)};
    const arcball_point<std::int32_t> p2{static_cast<std::int32_t>(g_in.next() % 800u),
                                         static_cast<std::int32_t>(g_in.next() % 600u)};
    s.quat(arcball_rotation<float>(p1, p2, vp).value);
  }
}

struct group {
  const char* name;
  void (*run)(sink&);
  unit u;
  float tol;
};
constexpr group groups[] = {
    {"sqrt", g_sqrt, unit::rel, 0.0f},        {"trig", g_trig, unit::rel, 4.0f},
    {"quat", g_quat, unit::abs1, 3.0f},       {"euler", g_euler, unit::abs1, 6.0f},
    {"slerp", g_slerp, unit::abs1, 0.0f},     {"polar", g_polar, unit::abs1, 8.0f},
    {"average", g_average, unit::abs1, 64.0f}, {"camera", g_camera, unit::abs1, 6.0f},
    {"arcball", g_arcball, unit::abs1, 16.0f},
};

template <std::size_t N>
constexpr unsigned count(const float (&)[N]) {
  return N;
}
struct golden_ref {
  const float* p;
  unsigned n;
};
const golden_ref golden[] = {
    {qorient_golden_float::sqrt, count(qorient_golden_float::sqrt)},
    {qorient_golden_float::trig, count(qorient_golden_float::trig)},
    {qorient_golden_float::quat, count(qorient_golden_float::quat)},
    {qorient_golden_float::euler, count(qorient_golden_float::euler)},
    {qorient_golden_float::slerp, count(qorient_golden_float::slerp)},
    {qorient_golden_float::polar, count(qorient_golden_float::polar)},
    {qorient_golden_float::average, count(qorient_golden_float::average)},
    {qorient_golden_float::camera, count(qorient_golden_float::camera)},
    {qorient_golden_float::arcball, count(qorient_golden_float::arcball)},
};
static_assert(sizeof(golden) / sizeof(golden[0]) == sizeof(groups) / sizeof(groups[0]), "one golden per group");

void put_units(float v) {  // v >= 0, to 2 decimals
  const auto c = static_cast<std::uint64_t>(v * 100.0f + 0.5f);
  fwtest::put_u64(c / 100);
  fw_puts(".");
  fw_puts(c % 100 < 10 ? "0" : "");
  fwtest::put_u64(c % 100);
}

}  // namespace

int main(int argc, char** argv) {
#if !defined(QORIENT_FW_TARGET)
  if (argc > 1 && std::strcmp(argv[1], "--golden") == 0) {
    std::printf("// Generated by `qorient_fw_float_host --golden`: the float self-test's values on the host.\n");
    std::printf("#pragma once\nnamespace qorient_golden_float {\n");
    for (const group& g : groups) {
      sink s;
      s.golden = true;
      std::printf("inline constexpr float %s[] = {", g.name);
      g.run(s);
      std::printf("\n};\n");
    }
    std::printf("}  // namespace qorient_golden_float\n");
    return 0;
  }
#else
  (void)argc;
  (void)argv;
#endif
  unsigned k = 0;
  for (const group& g : groups) {
    sink s;
    s.want = golden[k].p;
    s.n = golden[k].n;
    s.u = g.u;
    ++k;
    g.run(s);
    fw_puts(g.name);
    fw_puts(": ");
    fwtest::put_u64(s.i);
    fw_puts(" values, largest difference ");
    put_units(s.worst);
    fw_puts(g.u == unit::rel ? " ULP" : " ULP(1)");
    fw_puts(", tolerance ");
    put_units(g.tol);
    fw_puts("\n");
    FW_CHECK(!s.bad && s.i == s.n);
    FW_CHECK(s.worst <= g.tol);
  }
  return fwtest::finish();
}
