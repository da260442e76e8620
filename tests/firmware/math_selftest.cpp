// Firmware self-test of the math functions: every function of every fixed alias over a deterministic input
// sequence, folded into one digest per type and compared with the digest the host computes from the same source
// (golden_math.hpp; regenerate with `qorient_fw_math_host --golden`). Float and double get property checks with
// the documented bounds. Links with -nostdlib on the targets: any libm/libc/heap symbol fails the symbol check.
#include <qorient/math.hpp>

#include "fwtest.hpp"
#include "golden_math.hpp"

#if !defined(QORIENT_FW_TARGET)
#include <cstring>
#endif

namespace {

using namespace qorient;

fwtest::lcg g_inputs{12345u};
std::uint32_t next_u32() { return g_inputs.next(); }

template <typename T>
T next_fixed() {
  using S = typename T::storage_type;
  const std::uint32_t u = next_u32();
  // Mix full-range values with values in [-1, 1] (the domain of asin/acos) and small ones.
  const std::uint32_t sel = u & 3u;
  std::int64_t raw = static_cast<std::int64_t>(static_cast<std::int32_t>(u >> 2 | ((u & 0x80000000u) ? 0xc0000000u : 0u)));
  if (sizeof(S) == 2) raw = detail::floor_shift<std::int64_t>(raw, 16);
  if (sel == 1) raw = detail::floor_shift<std::int64_t>(raw, T::int_bits);
  if (sel == 2) raw = detail::floor_shift<std::int64_t>(raw, 12);
  return T::from_raw(detail::saturate<S>(raw));
}

template <typename T>
std::uint64_t u(T v) {
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(v.raw()));
}

template <typename T>
std::uint64_t digest_type(unsigned n) {
  fwtest::digest d;
  for (unsigned i = 0; i < n; ++i) {
    const T a = next_fixed<T>();
    const T b = next_fixed<T>();
    d.add(u(a + b));
    d.add(u(a - b));
    d.add(u(a * b));
    d.add(u(a / b));
    d.add(u(sqrt(a)));
    d.add(u(rsqrt(a)));
    const sin_cos<T> sc = sincos(a);
    d.add(u(sc.sin));
    d.add(u(sc.cos));
    d.add(u(sin(b)));
    d.add(u(cos(b)));
    d.add(u(atan2(a, b)));
    d.add(u(asin(a)));
    d.add(u(acos(b)));
    d.add(u(abs(a)));
    d.add(u(min(a, b)));
    d.add(u(max(a, b)));
    d.add(u(clamp(a, -abs(b), abs(b))));
    d.add(u(copysign(a, b)));
    d.add(u(sum_products(a, b, b, a, a, a, b, b)));
  }
  return d.h;
}

template <typename T>
void float_properties() {
  const T pi = scalar_traits<T>::pi();
  FW_CHECK(qorient::sqrt(T(4)) == T(2));
  FW_CHECK(qorient::sqrt(T(2)) * qorient::sqrt(T(2)) - T(2) < T(4) * scalar_traits<T>::epsilon());
  FW_CHECK(qorient::sin(T(0)) == T(0));
  FW_CHECK(qorient::cos(T(0)) == T(1));
  FW_CHECK(qorient::abs(qorient::sin(pi)) < T(2e-7));
  FW_CHECK(qorient::abs(qorient::atan2(T(1), T(1)) - pi / T(4)) <= T(2) * scalar_traits<T>::epsilon());
  FW_CHECK(qorient::acos(T(1.5)) == T(0));
  FW_CHECK(qorient::abs(qorient::acos(T(-1)) - pi) <= T(2) * scalar_traits<T>::epsilon());
  FW_CHECK(qorient::abs(qorient::asin(T(0.5)) - pi / T(6)) <= T(2) * scalar_traits<T>::epsilon());
  volatile T x = T(0.1);
  for (int i = 0; i < 200; ++i) {
    const sin_cos<T> sc = qorient::sincos(T(x));
    FW_CHECK(qorient::abs(sc.sin * sc.sin + sc.cos * sc.cos - T(1)) <= T(4) * scalar_traits<T>::epsilon());
    x = T(x) * T(1.07) + T(0.01);
    if (T(x) > T(100)) x = T(x) - T(200);
  }
}


}  // namespace

int main(int argc, char** argv) {
  constexpr unsigned n = 200;
  const fwtest::digest_row r[] = {
      {"q1_15", digest_type<q1_15>(n), qorient_golden::q1_15},
      {"q2_14", digest_type<q2_14>(n), qorient_golden::q2_14},
      {"q3_13", digest_type<q3_13>(n), qorient_golden::q3_13},
      {"q1_31", digest_type<q1_31>(n), qorient_golden::q1_31},
      {"q2_30", digest_type<q2_30>(n), qorient_golden::q2_30},
      {"q3_29", digest_type<q3_29>(n), qorient_golden::q3_29},
      {"q16_16", digest_type<q16_16>(n), qorient_golden::q16_16},
  };
#if !defined(QORIENT_FW_TARGET)
  if (argc > 1 && std::strcmp(argv[1], "--golden") == 0) {
    fwtest::print_golden(r, "qorient_golden", "qorient_fw_math_host");
    return 0;
  }
#else
  (void)argc;
  (void)argv;
#endif
  fwtest::check_digests(r);
  float_properties<float>();
  float_properties<double>();
  return fwtest::finish();
}
