// qorient_accuracy_arcball: the arcball section of docs/accuracy.md. Closed-loop return error of absolute drags,
// of loops split into one drag per edge, and of incremental chains (shoemake vs shortest_arc drift); agreement of
// float and q2_30 with double on the same integer inputs; projection error against long double.
// Units: ULP(1) for float/double (2^-23 / 2^-52), LSB for fixed; angles in radians.
#include <qorient/arcball.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using namespace qorient;
using ld = long double;
using P = arcball_point<std::int32_t>;
using VP = arcball_viewport<std::int32_t>;
const VP kView = VP::from_rect(0, 0, 800, 600);
const ld kPi = 3.14159265358979323846L;

struct qld {
  ld w, x, y, z;
};
template <typename T>
qld L(quat<T> q) {
  return {ld(q.w), ld(q.x), ld(q.y), ld(q.z)};
}
template <typename T>
ld unit() {
  return ld(scalar_traits<T>::epsilon());
}
ld qdiff(qld a, qld b) {
  return std::fmax(std::fmax(std::fabs(a.w - b.w), std::fabs(a.x - b.x)),
                   std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}
ld angle_to_identity(qld q) { return 2 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), std::fabs(q.w)); }

std::mt19937_64 g(2026);
P random_point() {
  std::uniform_real_distribution<double> u(0, 1);
  const double rad = u(g) < 0.5 ? 1.2 * u(g) : 5 * u(g), phi = 2 * 3.14159265358979 * u(g);
  return {static_cast<std::int32_t>(std::lround(400 + 300 * rad * std::cos(phi))),
          static_cast<std::int32_t>(std::lround(300 + 300 * rad * std::sin(phi)))};
}
struct path {
  const char* name;
  std::vector<P> pts;
};
std::vector<path> paths() {
  std::vector<path> v;
  v.push_back({"square", {{250, 150}, {550, 150}, {550, 450}, {250, 450}, {250, 150}}});
  path c{"circle r=2/3 (360 events)", {}}, e{"figure eight (360 events)", {}};
  for (int i = 0; i <= 360; ++i) {
    const double t = i * 3.14159265358979 / 180;
    c.pts.push_back({static_cast<std::int32_t>(std::lround(400 + 200 * std::cos(t))),
                     static_cast<std::int32_t>(std::lround(300 + 200 * std::sin(t)))});
    e.pts.push_back({static_cast<std::int32_t>(std::lround(400 + 250 * std::sin(t))),
                     static_cast<std::int32_t>(std::lround(300 + 150 * std::sin(2 * t)))});
  }
  c.pts.back() = c.pts.front();
  e.pts.back() = e.pts.front();
  v.push_back(c);
  v.push_back(e);
  path r{"random closed polylines (200 x 30 events)", {}};
  v.push_back(r);
  return v;
}

template <typename T>
quat<T> random_quat() {
  std::normal_distribution<double> n;
  const double a = n(g), b = n(g), c = n(g), d = n(g), l = std::sqrt(a * a + b * b + c * c + d * d);
  return {T(a / l), T(b / l), T(c / l), T(d / l)};
}

// Max over start orientations (and random polylines) of |q_end - q_start| in units, for one path.
template <typename T>
ld loop_error(const path& p, arcball_update mode, arcball_rule rule, bool per_edge, ld* angle) {
  ld worst = 0, worst_angle = 0;
  const int polys = p.pts.empty() ? 200 : 1;
  for (int k = 0; k < polys; ++k) {
    std::vector<P> pts = p.pts;
    if (pts.empty()) {
      for (int i = 0; i < 30; ++i) pts.push_back(random_point());
      pts.push_back(pts.front());
    }
    for (int s = 0; s < (polys == 1 ? 50 : 1); ++s) {
      const quat<T> q0 = s == 0 ? quat<T>::identity() : random_quat<T>();
      arcball_options<T> o;
      o.update = mode;
      o.rule = rule;
      arcball<T, std::int32_t> b(kView, o, q0);
      (void)b.begin(pts.front());
      for (std::size_t i = 1; i < pts.size(); ++i) {
        (void)b.drag(pts[i]);
        if (per_edge && i + 1 < pts.size()) {
          b.end();
          (void)b.begin(pts[i]);
        }
      }
      const quat<T> q1 = b.end();
      const qld r = {L(q0).w, L(q0).x, L(q0).y, L(q0).z};
      const qld a = L(q1);
      worst = std::fmax(worst, std::fmin(qdiff(a, r), qdiff(a, qld{-r.w, -r.x, -r.y, -r.z})));
      // the rotation left over: q1 q0^-1
      const qld d = {a.w * r.w + a.x * r.x + a.y * r.y + a.z * r.z, -a.w * r.x + a.x * r.w - a.y * r.z + a.z * r.y,
                     -a.w * r.y + a.x * r.z + a.y * r.w - a.z * r.x, -a.w * r.z - a.x * r.y + a.y * r.x + a.z * r.w};
      worst_angle = std::fmax(worst_angle, angle_to_identity(d));
    }
  }
  if (angle) *angle = worst_angle;
  return worst / unit<T>();
}

template <typename T>
void loop_row(const char* tn, const path& p) {
  ld a_inc = 0, a_sa = 0, a_edge = 0;
  const ld abs_err = loop_error<T>(p, arcball_update::absolute, arcball_rule::shoemake, false, nullptr);
  const ld edge = loop_error<T>(p, arcball_update::absolute, arcball_rule::shoemake, true, &a_edge);
  const ld inc = loop_error<T>(p, arcball_update::incremental, arcball_rule::shoemake, false, &a_inc);
  loop_error<T>(p, arcball_update::incremental, arcball_rule::shortest_arc, false, &a_sa);
  std::printf("| %s | %s | %.1Lf | %.1Lf | %.1Lf (%.2Le rad) | %.4Lf |\n", p.name, tn, abs_err, edge, inc, a_inc, a_sa);
}

struct v3 {
  ld x, y, z;
};
v3 project_ref(P p, arcball_projection proj) {
  const ld x = (ld(p.x) - ld(kView.cx)) / ld(kView.rx), y = -(ld(p.y) - ld(kView.cy)) / ld(kView.ry);
  const ld u = x * x + y * y;
  if (u <= (proj == arcball_projection::sphere ? 1.0L : 0.5L)) return {x, y, std::sqrt(1 - u)};
  const ld d = std::sqrt(u);
  if (proj == arcball_projection::sphere) return {x / d, y / d, 0};
  const ld z = 1 / (2 * d), n = std::sqrt(u + z * z);
  return {x / n, y / n, z / n};
}

// The ball point read back from a drag from the centre (q = [b_z, -b_y, b_x, 0]) against long double.
template <typename T>
void projection_row(const char* tn) {
  ld worst[2] = {0, 0};
  for (int pr = 0; pr < 2; ++pr) {
    arcball_options<T> o;
    o.projection = arcball_projection(pr);
    for (int i = 0; i < 200000; ++i) {
      const P p = random_point();
      const qld q = L(arcball_rotation<T>(P{400, 300}, p, kView, o).value);
      const v3 b = project_ref(p, o.projection);
      worst[pr] = std::fmax(worst[pr], std::fmax(std::fabs(q.w - b.z), std::fmax(std::fabs(q.y - b.x), std::fabs(q.x + b.y))));
    }
  }
  std::printf("| %s | %.2Lf | %.2Lf |\n", tn, worst[0] / unit<T>(), worst[1] / unit<T>());
}

}  // namespace

int main() {
  std::printf("## Arcball (arcball.hpp)\n\n");
  std::printf("Source: tests/accuracy/arcball_accuracy.cpp. 800 x 600 window, ball radius 300, hyperbolic projection.\n");
  std::printf("Errors in ULP(1) (float 2^-23, double 2^-52) or LSB; max over 50 start orientations (random polylines:\n");
  std::printf("200 paths). *absolute*: one drag along the path (bound 4 ULP / 8 LSB, tests/lib/arcball_test.cpp);\n");
  std::printf("*per edge*: one drag per edge (errors of successive drags compound); *incremental*: composed per event,\n");
  std::printf("shoemake (error, and the leftover rotation angle) vs shortest_arc (leftover angle in rad: the drift; for\n");
  std::printf("the circle it is the enclosed solid angle 2 pi (1 - sqrt(5)/3) = 1.59996).\n\n");
  std::printf("| loop | type | absolute | per edge | incremental shoemake | incremental shortest_arc drift (rad) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const path& p : paths()) {
    loop_row<float>("float", p);
    loop_row<double>("double", p);
    loop_row<q2_30>("q2_30", p);
    loop_row<q16_16>("q16_16", p);
    loop_row<q2_14>("q2_14", p);
  }
  // Agreement on the same integer inputs.
  ld one_f = 0, one_q = 0, ses_f = 0, ses_q = 0;
  for (int i = 0; i < 200000; ++i) {
    const P a = random_point(), b = random_point();
    const qld d = L(arcball_rotation<double>(a, b, kView).value);
    one_f = std::fmax(one_f, qdiff(L(arcball_rotation<float>(a, b, kView).value), d));
    one_q = std::fmax(one_q, qdiff(L(arcball_rotation<q2_30>(a, b, kView).value), d));
  }
  arcball<float, std::int32_t> bf(kView);
  arcball<double, std::int32_t> bd(kView);
  arcball<q2_30, std::int32_t> bq(kView);
  for (int k = 0; k < 1000; ++k) {
    const P a = random_point();
    (void)bf.begin(a);
    (void)bd.begin(a);
    (void)bq.begin(a);
    for (int i = 0; i < 50; ++i) {
      const P p = random_point();
      const qld d = L(bd.drag(p).value);
      ses_f = std::fmax(ses_f, qdiff(L(bf.drag(p).value), d));
      ses_q = std::fmax(ses_q, qdiff(L(bq.drag(p).value), d));
    }
    bf.end();
    bd.end();
    bq.end();
  }
  std::printf("\nAgreement with double on the same integer inputs (max component difference; test bounds 8 / 64):\n\n");
  std::printf("| | one drag (200k random pairs) | session (1000 drags x 50 events) |\n|---|---|---|\n");
  std::printf("| float | %.2Lf ULP | %.2Lf ULP |\n| q2_30 | %.2Lf LSB | %.2Lf LSB |\n", one_f / unit<float>(),
              ses_f / unit<float>(), one_q / unit<q2_30>(), ses_q / unit<q2_30>());
  std::printf("\nProjection (unit ball point vs long double, max component error; sphere: near the rim z is\n");
  std::printf("ill-conditioned in d, the input rounding grows by d/z):\n\n| type | hyperbolic | sphere |\n|---|---|---|\n");
  projection_row<float>("float");
  projection_row<double>("double");
  projection_row<q2_30>("q2_30");
  projection_row<q16_16>("q16_16");
  projection_row<q2_14>("q2_14");
  std::printf("\nSoak (10^7 incremental updates, max ||q| - 1|): qorient_arcball_bench BM_soak_incremental.\n\n");
  return 0;
}
