// Interpolation and camera matrices beside Eigen 3 and GLM on the same streamed inputs (1024 independent calls per
// iteration, never replaying the same 1024 inputs). Targets (issue 4): float slerp <= 0.5x Eigen's time; look_at
// and perspective <= 1.0x GLM's. Run (Release):
//   cmake --preset release -B build/interp-rel && cmake --build build/interp-rel --target qorient_interp_bench -j2 &&
//   build/interp-rel/tests/bench/qorient_interp_bench
#include <qorient/camera.hpp>
#include <qorient/polar.hpp>
#include <qorient/slerp.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#define GLM_FORCE_RADIANS
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

constexpr std::size_t kOps = 1024;
constexpr std::size_t kLen = 16384;

struct inputs {
  std::vector<float> q1, q2, t;   // 4 floats per quaternion (w, x, y, z)
  std::vector<float> eye, ctr;    // 3 floats per point
  std::vector<float> fovy, aspect;
  inputs() {
    std::mt19937_64 g(11);
    std::normal_distribution<double> n(0, 1);
    std::uniform_real_distribution<double> u(0, 1), p(-10, 10), f(0.3, 2.5), a(0.5, 2.5);
    auto unit = [&](std::vector<float>& v) {
      double c[4] = {n(g), n(g), n(g), n(g)};
      const double l = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
      for (double x : c) v.push_back(static_cast<float>(x / l));
    };
    for (std::size_t i = 0; i < kLen; ++i) {
      unit(q1);
      unit(q2);
      t.push_back(static_cast<float>(u(g)));
      for (int k = 0; k < 3; ++k) {
        eye.push_back(static_cast<float>(p(g)));
        ctr.push_back(static_cast<float>(p(g)));
      }
      fovy.push_back(static_cast<float>(f(g)));
      aspect.push_back(static_cast<float>(a(g)));
    }
  }
};
const inputs& in() {
  static const inputs v;
  return v;
}

template <typename F>
void run(benchmark::State& state, F f) {
  std::size_t base = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kOps; ++i) benchmark::DoNotOptimize(f(base + i));
    base = (base + kOps) & (kLen - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kOps));
}

void SlerpFloat_qorient(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* a = &d.q1[4 * i];
    const float* b = &d.q2[4 * i];
    return qorient::slerp(qorient::quatf{a[0], a[1], a[2], a[3]}, qorient::quatf{b[0], b[1], b[2], b[3]}, d.t[i]);
  });
}
void SlerpFloat_Eigen(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* a = &d.q1[4 * i];
    const float* b = &d.q2[4 * i];
    return Eigen::Quaternionf(a[0], a[1], a[2], a[3]).slerp(d.t[i], Eigen::Quaternionf(b[0], b[1], b[2], b[3]));
  });
}
void SlerpFloat_GLM(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* a = &d.q1[4 * i];
    const float* b = &d.q2[4 * i];
    return glm::slerp(glm::quat(a[0], a[1], a[2], a[3]), glm::quat(b[0], b[1], b[2], b[3]), d.t[i]);
  });
}
void NlerpFloat_qorient(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* a = &d.q1[4 * i];
    const float* b = &d.q2[4 * i];
    return qorient::nlerp(qorient::quatf{a[0], a[1], a[2], a[3]}, qorient::quatf{b[0], b[1], b[2], b[3]}, d.t[i]);
  });
}
void SlerpDouble_qorient(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* a = &d.q1[4 * i];
    const float* b = &d.q2[4 * i];
    return qorient::slerp(qorient::quatd{a[0], a[1], a[2], a[3]}, qorient::quatd{b[0], b[1], b[2], b[3]},
                          double(d.t[i]));
  });
}
void SlerpQ30_qorient(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* a = &d.q1[4 * i];
    const float* b = &d.q2[4 * i];
    using Q = qorient::q2_30;
    return qorient::slerp(qorient::quat_q30{Q(a[0]), Q(a[1]), Q(a[2]), Q(a[3])},
                          qorient::quat_q30{Q(b[0]), Q(b[1]), Q(b[2]), Q(b[3])}, Q(d.t[i]));
  });
}

void LookAtFloat_qorient(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* e = &d.eye[3 * i];
    const float* c = &d.ctr[3 * i];
    return qorient::look_at(qorient::vec3f{e[0], e[1], e[2]}, qorient::vec3f{c[0], c[1], c[2]},
                            qorient::vec3f{0.f, 1.f, 0.f});
  });
}
void LookAtFloat_GLM(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* e = &d.eye[3 * i];
    const float* c = &d.ctr[3 * i];
    return glm::lookAtRH(glm::vec3(e[0], e[1], e[2]), glm::vec3(c[0], c[1], c[2]), glm::vec3(0.f, 1.f, 0.f));
  });
}
void PerspectiveFloat_qorient(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) { return qorient::perspective(d.fovy[i], d.aspect[i], 0.1f, 100.f); });
}
void PerspectiveFloat_GLM(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) { return glm::perspectiveRH_NO(d.fovy[i], d.aspect[i], 0.1f, 100.f); });
}
void PolarFloat_qorient(benchmark::State& s) {
  const inputs& d = in();
  run(s, [&d](std::size_t i) {
    const float* a = &d.q1[4 * i];
    const float* b = &d.eye[3 * i];
    const qorient::mat3f m = qorient::to_mat3(qorient::quatf{a[0], a[1], a[2], a[3]}) *
                             qorient::mat3f::from_rows(1.5f, b[0] * 0.01f, 0.f, b[1] * 0.01f, 1.f, 0.f, 0.f,
                                                       b[2] * 0.01f, 0.7f);
    return qorient::polar(m);
  });
}

}  // namespace

BENCHMARK(SlerpFloat_qorient);
BENCHMARK(SlerpFloat_Eigen);
BENCHMARK(SlerpFloat_GLM);
BENCHMARK(NlerpFloat_qorient);
BENCHMARK(SlerpDouble_qorient);
BENCHMARK(SlerpQ30_qorient);
BENCHMARK(LookAtFloat_qorient);
BENCHMARK(LookAtFloat_GLM);
BENCHMARK(PerspectiveFloat_qorient);
BENCHMARK(PerspectiveFloat_GLM);
BENCHMARK(PolarFloat_qorient);
