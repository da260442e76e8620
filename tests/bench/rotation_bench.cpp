// qorient_rotation_bench: quaternion product, rotate, to/from matrix and Euler extraction, qorient beside
// Eigen 3.4 and GLM 0.9.9 on the same inputs in one run (Google Benchmark; Release build). One operation per
// iteration over a ring of 1024 precomputed random inputs, result kept with DoNotOptimize.
//   cmake --preset release -B build/release && cmake --build build/release --target qorient_rotation_bench
//   build/release/tests/bench/qorient_rotation_bench
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <qorient/euler.hpp>
#include <qorient/quat.hpp>

namespace {

constexpr std::size_t kRing = 1024;

struct inputs {
  std::vector<double> w, x, y, z, vx, vy, vz;
  inputs() {
    std::mt19937_64 g(12345);
    std::normal_distribution<double> n;
    for (std::size_t i = 0; i < kRing; ++i) {
      double a = n(g), b = n(g), c = n(g), d = n(g);
      const double l = std::sqrt(a * a + b * b + c * c + d * d);
      w.push_back(a / l);
      x.push_back(b / l);
      y.push_back(c / l);
      z.push_back(d / l);
      a = n(g);
      b = n(g);
      c = n(g);
      const double m = std::sqrt(a * a + b * b + c * c);
      vx.push_back(a / m);
      vy.push_back(b / m);
      vz.push_back(c / m);
    }
  }
};
const inputs& in() {
  static const inputs i;
  return i;
}

template <typename T>
std::vector<qorient::quat<T>> qo_quats() {
  std::vector<qorient::quat<T>> v;
  for (std::size_t i = 0; i < kRing; ++i) v.push_back({T(in().w[i]), T(in().x[i]), T(in().y[i]), T(in().z[i])});
  return v;
}
template <typename T>
std::vector<qorient::vec3<T>> qo_vecs() {
  std::vector<qorient::vec3<T>> v;
  for (std::size_t i = 0; i < kRing; ++i) v.push_back({T(in().vx[i]), T(in().vy[i]), T(in().vz[i])});
  return v;
}
std::vector<Eigen::Quaternionf> eigen_quats() {
  std::vector<Eigen::Quaternionf> v;
  for (std::size_t i = 0; i < kRing; ++i)
    v.emplace_back(float(in().w[i]), float(in().x[i]), float(in().y[i]), float(in().z[i]));
  return v;
}
std::vector<Eigen::Vector3f> eigen_vecs() {
  std::vector<Eigen::Vector3f> v;
  for (std::size_t i = 0; i < kRing; ++i) v.emplace_back(float(in().vx[i]), float(in().vy[i]), float(in().vz[i]));
  return v;
}
std::vector<glm::quat> glm_quats() {
  std::vector<glm::quat> v;
  for (std::size_t i = 0; i < kRing; ++i)
    v.emplace_back(float(in().w[i]), float(in().x[i]), float(in().y[i]), float(in().z[i]));  // glm::quat(w, x, y, z)
  return v;
}
std::vector<glm::vec3> glm_vecs() {
  std::vector<glm::vec3> v;
  for (std::size_t i = 0; i < kRing; ++i) v.emplace_back(float(in().vx[i]), float(in().vy[i]), float(in().vz[i]));
  return v;
}

// ---- product ----
template <typename T>
void BM_product_qorient(benchmark::State& st) {
  const auto q = qo_quats<T>();
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = q[i & (kRing - 1)] * q[(i + 1) & (kRing - 1)];
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_product_eigen(benchmark::State& st) {
  const auto q = eigen_quats();
  std::size_t i = 0;
  for (auto _ : st) {
    Eigen::Quaternionf r = q[i & (kRing - 1)] * q[(i + 1) & (kRing - 1)];
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_product_glm(benchmark::State& st) {
  const auto q = glm_quats();
  std::size_t i = 0;
  for (auto _ : st) {
    glm::quat r = q[i & (kRing - 1)] * q[(i + 1) & (kRing - 1)];
    benchmark::DoNotOptimize(r);
    ++i;
  }
}

// ---- rotate ----
template <typename T>
void BM_rotate_qorient(benchmark::State& st) {
  const auto q = qo_quats<T>();
  const auto v = qo_vecs<T>();
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = qorient::rotate(q[i & (kRing - 1)], v[i & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_rotate_eigen(benchmark::State& st) {
  const auto q = eigen_quats();
  const auto v = eigen_vecs();
  std::size_t i = 0;
  for (auto _ : st) {
    Eigen::Vector3f r = q[i & (kRing - 1)] * v[i & (kRing - 1)];
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_rotate_glm(benchmark::State& st) {
  const auto q = glm_quats();
  const auto v = glm_vecs();
  std::size_t i = 0;
  for (auto _ : st) {
    glm::vec3 r = q[i & (kRing - 1)] * v[i & (kRing - 1)];
    benchmark::DoNotOptimize(r);
    ++i;
  }
}

// ---- to matrix ----
template <typename T>
void BM_to_mat3_qorient(benchmark::State& st) {
  const auto q = qo_quats<T>();
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = qorient::to_mat3(q[i & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_to_mat3_eigen(benchmark::State& st) {
  const auto q = eigen_quats();
  std::size_t i = 0;
  for (auto _ : st) {
    Eigen::Matrix3f r = q[i & (kRing - 1)].toRotationMatrix();
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_to_mat3_glm(benchmark::State& st) {
  const auto q = glm_quats();
  std::size_t i = 0;
  for (auto _ : st) {
    glm::mat3 r = glm::mat3_cast(q[i & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}

// ---- from matrix ----
template <typename T>
void BM_from_mat3_qorient(benchmark::State& st) {
  std::vector<qorient::mat3<T>> m;
  for (const auto& q : qo_quats<T>()) m.push_back(qorient::to_mat3(q));
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = qorient::from_mat3(m[i & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_from_mat3_eigen(benchmark::State& st) {
  std::vector<Eigen::Matrix3f> m;
  for (const auto& q : eigen_quats()) m.push_back(q.toRotationMatrix());
  std::size_t i = 0;
  for (auto _ : st) {
    Eigen::Quaternionf r(m[i & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_from_mat3_glm(benchmark::State& st) {
  std::vector<glm::mat3> m;
  for (const auto& q : glm_quats()) m.push_back(glm::mat3_cast(q));
  std::size_t i = 0;
  for (auto _ : st) {
    glm::quat r = glm::quat_cast(m[i & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}

// ---- Euler extraction from a matrix: intrinsic zyx (Eigen eulerAngles(2, 1, 0); GLM extractEulerAngleZYX) ----
template <typename T>
void BM_euler_zyx_qorient(benchmark::State& st) {
  std::vector<qorient::mat3<T>> m;
  for (const auto& q : qo_quats<T>()) m.push_back(qorient::to_mat3(q));
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = qorient::to_euler(m[i & (kRing - 1)], qorient::euler_sequence::zyx, qorient::euler_frame::intrinsic);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
template <typename T>
void BM_euler_zyx_from_quat_qorient(benchmark::State& st) {
  const auto q = qo_quats<T>();
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = qorient::to_euler(q[i & (kRing - 1)], qorient::euler_sequence::zyx, qorient::euler_frame::intrinsic);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_euler_zyx_eigen(benchmark::State& st) {
  std::vector<Eigen::Matrix3f> m;
  for (const auto& q : eigen_quats()) m.push_back(q.toRotationMatrix());
  std::size_t i = 0;
  for (auto _ : st) {
    Eigen::Vector3f r = m[i & (kRing - 1)].eulerAngles(2, 1, 0);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}
void BM_euler_zyx_glm(benchmark::State& st) {
  std::vector<glm::mat4> m;
  for (const auto& q : glm_quats()) m.push_back(glm::mat4(glm::mat3_cast(q)));
  std::size_t i = 0;
  for (auto _ : st) {
    float a = 0, b = 0, c = 0;
    glm::extractEulerAngleZYX(m[i & (kRing - 1)], a, b, c);
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    benchmark::DoNotOptimize(c);
    ++i;
  }
}

}  // namespace

BENCHMARK(BM_product_qorient<float>)->Name("product/qorient_float");
BENCHMARK(BM_product_eigen)->Name("product/eigen_float");
BENCHMARK(BM_product_glm)->Name("product/glm_float");
BENCHMARK(BM_product_qorient<double>)->Name("product/qorient_double");
BENCHMARK(BM_product_qorient<qorient::q2_30>)->Name("product/qorient_q2_30");
BENCHMARK(BM_product_qorient<qorient::q2_14>)->Name("product/qorient_q2_14");
BENCHMARK(BM_product_qorient<qorient::q16_16>)->Name("product/qorient_q16_16");
BENCHMARK(BM_rotate_qorient<float>)->Name("rotate/qorient_float");
BENCHMARK(BM_rotate_eigen)->Name("rotate/eigen_float");
BENCHMARK(BM_rotate_glm)->Name("rotate/glm_float");
BENCHMARK(BM_rotate_qorient<qorient::q2_30>)->Name("rotate/qorient_q2_30");
BENCHMARK(BM_to_mat3_qorient<float>)->Name("to_mat3/qorient_float");
BENCHMARK(BM_to_mat3_eigen)->Name("to_mat3/eigen_float");
BENCHMARK(BM_to_mat3_glm)->Name("to_mat3/glm_float");
BENCHMARK(BM_to_mat3_qorient<qorient::q2_30>)->Name("to_mat3/qorient_q2_30");
BENCHMARK(BM_from_mat3_qorient<float>)->Name("from_mat3/qorient_float");
BENCHMARK(BM_from_mat3_eigen)->Name("from_mat3/eigen_float");
BENCHMARK(BM_from_mat3_glm)->Name("from_mat3/glm_float");
BENCHMARK(BM_from_mat3_qorient<qorient::q2_30>)->Name("from_mat3/qorient_q2_30");
BENCHMARK(BM_euler_zyx_qorient<float>)->Name("euler_zyx/qorient_float");
BENCHMARK(BM_euler_zyx_from_quat_qorient<float>)->Name("euler_zyx/qorient_float_from_quat");
BENCHMARK(BM_euler_zyx_eigen)->Name("euler_zyx/eigen_float");
BENCHMARK(BM_euler_zyx_glm)->Name("euler_zyx/glm_float");
BENCHMARK(BM_euler_zyx_qorient<qorient::q2_30>)->Name("euler_zyx/qorient_q2_30");
