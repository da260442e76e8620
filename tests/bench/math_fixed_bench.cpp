// Fixed-point math beside its peer: our q16_16 sqrt/sin/cos/atan2 and libfixmath's fix16 functions (Debian
// libfixmath-dev; Debian builds it at -O0) on the same streamed input arrays, 1024 independent ops per iteration.
// Also q2_30 for reference. Run: host-tools/quickstart bench --benchmark_filter=Fixed
#include <qorient/math.hpp>

#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#if defined(QORIENT_HAVE_LIBFIXMATH)
extern "C" {
#include <libfixmath/fix16.h>
}
#endif

namespace {

constexpr std::size_t kOps = 1024;

// Streamed inputs: 64 Ki values so that successive iterations do not repeat the same 1024 (no branch-predictor or
// cache replay of one block).
struct inputs {
  std::vector<std::int32_t> angle, pos, y, x;
  inputs() {
    std::mt19937 rng(99);
    std::uniform_int_distribution<std::int32_t> a(-205887, 205887);  // [-pi, pi] in Q16.16
    std::uniform_int_distribution<std::int32_t> p(1, 0x7fffffff);
    std::uniform_int_distribution<std::int32_t> c(-(1 << 22), 1 << 22);
    for (int i = 0; i < 65536; ++i) {
      angle.push_back(a(rng));
      pos.push_back(p(rng));
      y.push_back(c(rng));
      x.push_back(c(rng));
    }
  }
};
const inputs& in() {
  static const inputs v;
  return v;
}

template <typename F>
void run(benchmark::State& state, const std::vector<std::int32_t>& v, F f) {
  std::size_t base = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kOps; ++i) benchmark::DoNotOptimize(f(v[base + i]));
    base = (base + kOps) & 0xffff;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kOps));
}
template <typename F>
void run2(benchmark::State& state, F f) {
  std::size_t base = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kOps; ++i) benchmark::DoNotOptimize(f(in().y[base + i], in().x[base + i]));
    base = (base + kOps) & 0xffff;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kOps));
}

using qorient::q16_16;
using qorient::q2_30;

void FixedSqrt_q16_16(benchmark::State& s) {
  run(s, in().pos, [](std::int32_t r) { return qorient::sqrt(q16_16::from_raw(r)).raw(); });
}
void FixedSin_q16_16(benchmark::State& s) {
  run(s, in().angle, [](std::int32_t r) { return qorient::sin(q16_16::from_raw(r)).raw(); });
}
void FixedCos_q16_16(benchmark::State& s) {
  run(s, in().angle, [](std::int32_t r) { return qorient::cos(q16_16::from_raw(r)).raw(); });
}
void FixedAtan2_q16_16(benchmark::State& s) {
  run2(s, [](std::int32_t y, std::int32_t x) { return qorient::atan2(q16_16::from_raw(y), q16_16::from_raw(x)).raw(); });
}
void FixedSqrt_q2_30(benchmark::State& s) {
  run(s, in().pos, [](std::int32_t r) { return qorient::sqrt(q2_30::from_raw(r)).raw(); });
}
void FixedSin_q2_30(benchmark::State& s) {
  run(s, in().angle, [](std::int32_t r) { return qorient::sin(q2_30::from_raw(r)).raw(); });
}
void FixedAtan2_q2_30(benchmark::State& s) {
  run2(s, [](std::int32_t y, std::int32_t x) { return qorient::atan2(q2_30::from_raw(y), q2_30::from_raw(x)).raw(); });
}
BENCHMARK(FixedSqrt_q16_16);
BENCHMARK(FixedSin_q16_16);
BENCHMARK(FixedCos_q16_16);
BENCHMARK(FixedAtan2_q16_16);
BENCHMARK(FixedSqrt_q2_30);
BENCHMARK(FixedSin_q2_30);
BENCHMARK(FixedAtan2_q2_30);

#if defined(QORIENT_HAVE_LIBFIXMATH)
void FixedSqrt_libfixmath(benchmark::State& s) {
  run(s, in().pos, [](std::int32_t r) { return fix16_sqrt(r); });
}
void FixedSin_libfixmath(benchmark::State& s) {
  run(s, in().angle, [](std::int32_t r) { return fix16_sin(r); });
}
void FixedCos_libfixmath(benchmark::State& s) {
  run(s, in().angle, [](std::int32_t r) { return fix16_cos(r); });
}
void FixedAtan2_libfixmath(benchmark::State& s) {
  run2(s, [](std::int32_t y, std::int32_t x) { return fix16_atan2(y, x); });
}
BENCHMARK(FixedSqrt_libfixmath);
BENCHMARK(FixedSin_libfixmath);
BENCHMARK(FixedCos_libfixmath);
BENCHMARK(FixedAtan2_libfixmath);
#endif

}  // namespace
