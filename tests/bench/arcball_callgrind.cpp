// qorient_arcball_callgrind: N arcball drag updates of one kind, for instruction counting under callgrind
// (tests/bench/arcball-callgrind.sh runs it for two N and reports the difference per update, so setup cancels).
//   usage: qorient_arcball_callgrind {q2_30|q16_16|float|eigen} {mixed|inside|sheet} N
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <qorient/arcball.hpp>

namespace {

using P = qorient::arcball_point<std::int32_t>;
using VP = qorient::arcball_viewport<std::int32_t>;
const VP kView = VP::from_rect(0, 0, 1280, 720);

std::vector<P> ring(int region) {
  std::vector<P> v;
  std::uint64_t s = 7;
  for (int i = 0; i < 1024; ++i) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    const double u1 = double(s >> 11) * 0x1p-53;
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    const double u2 = double(s >> 11) * 0x1p-53;
    const bool in = region == 1 || (region == 0 && (i & 1) == 0);
    const double d = in ? 0.7 * std::sqrt(u1) : 0.72 + 2.0 * u1;
    v.push_back({static_cast<std::int32_t>(std::lround(640 + 360 * d * std::cos(6.283185307179586 * u2))),
                 static_cast<std::int32_t>(std::lround(360 + 360 * d * std::sin(6.283185307179586 * u2)))});
  }
  return v;
}

template <typename T>
__attribute__((noinline)) qorient::quat<T> one_drag(qorient::arcball<T, std::int32_t>& b, P p) {
  return b.drag(p).value;
}

template <typename T>
double run(const std::vector<P>& pts, long n) {
  qorient::arcball<T, std::int32_t> ball(kView, {}, qorient::quat<T>{T(0.5), T(0.5), T(-0.5), T(0.5)});
  if (ball.begin(P{700, 300}) != qorient::status::ok) return -1;
  double acc = 0;
  for (long i = 0; i < n; ++i) acc += static_cast<double>(one_drag(ball, pts[static_cast<std::size_t>(i) & 1023]).w);
  return acc;
}

struct eigen_arcball {
  float cx, cy, inv_r;
  Eigen::Vector3f a;
  Eigen::Quaternionf q_down;
  Eigen::Vector3f project(P p) const {
    const float x = (static_cast<float>(p.x) - cx) * inv_r, y = (cy - static_cast<float>(p.y)) * inv_r;
    const float d2 = x * x + y * y;
    if (d2 <= 0.5f) return Eigen::Vector3f(x, y, std::sqrt(1.0f - d2));
    return Eigen::Vector3f(x, y, 0.5f / std::sqrt(d2)).normalized();
  }
};
__attribute__((noinline)) Eigen::Quaternionf eigen_drag(const eigen_arcball& e, P p) {
  const Eigen::Vector3f b = e.project(p);
  const Eigen::Vector3f c = e.a.cross(b);
  return Eigen::Quaternionf(e.a.dot(b), c.x(), c.y(), c.z()) * e.q_down;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s {q2_30|q16_16|float|eigen} {mixed|inside|sheet} N\n", argv[0]);
    return 2;
  }
  const int region = std::strcmp(argv[2], "inside") == 0 ? 1 : std::strcmp(argv[2], "sheet") == 0 ? 2 : 0;
  const std::vector<P> pts = ring(region);
  const long n = std::atol(argv[3]);
  double r = 0;
  if (std::strcmp(argv[1], "q2_30") == 0) {
    r = run<qorient::q2_30>(pts, n);
  } else if (std::strcmp(argv[1], "q16_16") == 0) {
    r = run<qorient::q16_16>(pts, n);
  } else if (std::strcmp(argv[1], "float") == 0) {
    r = run<float>(pts, n);
  } else {
    eigen_arcball e{640.0f, 360.0f, 1.0f / 360.0f, {}, Eigen::Quaternionf(0.5f, 0.5f, -0.5f, 0.5f)};
    e.a = e.project(P{700, 300});
    for (long i = 0; i < n; ++i) r += double(eigen_drag(e, pts[static_cast<std::size_t>(i) & 1023]).w());
  }
  std::printf("%g\n", r);
  return 0;
}
