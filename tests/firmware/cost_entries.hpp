// The operations whose instruction counts docs/firmware.md tabulates (one call each, see cost_bench.cpp).
#ifndef QORIENT_COST_ENTRIES_HPP
#define QORIENT_COST_ENTRIES_HPP

#include <qorient/math.hpp>

namespace cost {

struct entry {
  const char* name;
  void (*run)();
};

template <typename T>
struct io {
  static volatile typename T::storage_type a, b, out;
  static T in_a() { return T::from_raw(a); }
  static T in_b() { return T::from_raw(b); }
  static void put(T v) { out = v.raw(); }
};
template <typename T>
volatile typename T::storage_type io<T>::a = T(0.7).raw();
template <typename T>
volatile typename T::storage_type io<T>::b = T(-0.3).raw();
template <typename T>
volatile typename T::storage_type io<T>::out = 0;

volatile float g_fa = 0.7f, g_fb = -0.3f, g_fout;

__attribute__((noinline)) void empty() {}
template <typename T>
__attribute__((noinline)) void mul() {
  io<T>::put(io<T>::in_a() * io<T>::in_b());
}
template <typename T>
__attribute__((noinline)) void sqrt_() {
  io<T>::put(qorient::sqrt(io<T>::in_a()));
}
template <typename T>
__attribute__((noinline)) void sin_() {
  io<T>::put(qorient::sin(io<T>::in_a()));
}
template <typename T>
__attribute__((noinline)) void atan2_() {
  io<T>::put(T(qorient::atan2(io<T>::in_a(), io<T>::in_b())));
}
__attribute__((noinline)) void sqrt_f() { g_fout = qorient::sqrt(g_fa); }
__attribute__((noinline)) void sin_f() { g_fout = qorient::sin(g_fa); }
__attribute__((noinline)) void atan2_f() { g_fout = qorient::atan2(g_fa, g_fb); }

inline constexpr entry k_entries[] = {
      {"empty", empty},
      {"q2_30 multiply", mul<qorient::q2_30>},
      {"q2_30 sqrt", sqrt_<qorient::q2_30>},
      {"q2_30 sin", sin_<qorient::q2_30>},
      {"q2_30 atan2", atan2_<qorient::q2_30>},
      {"q2_14 multiply", mul<qorient::q2_14>},
      {"q2_14 sqrt", sqrt_<qorient::q2_14>},
      {"q2_14 sin", sin_<qorient::q2_14>},
      {"q2_14 atan2", atan2_<qorient::q2_14>},
      {"q16_16 sqrt", sqrt_<qorient::q16_16>},
      {"q16_16 sin", sin_<qorient::q16_16>},
      {"q16_16 atan2", atan2_<qorient::q16_16>},
      {"float sqrt", sqrt_f},
      {"float sin", sin_f},
      {"float atan2", atan2_f},
};
inline const entry* entries() { return k_entries; }
inline constexpr unsigned entry_count() { return sizeof(k_entries) / sizeof(k_entries[0]); }

}  // namespace cost

#endif
