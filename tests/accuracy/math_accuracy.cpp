// qorient_accuracy_math: max and mean error of every math function per scalar type against a long double
// reference, printed as the markdown section of docs/accuracy.md (tests/accuracy/make-accuracy-md runs it).
// Float/double errors in ULP of the exact result; fixed errors in LSB of the result's format.
#include <qorient/math.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace qorient;

struct stat {
  long double max = 0, sum = 0;
  long double arg = 0, arg2 = 0;
  std::size_t n = 0;
  void add(long double e, long double a, long double a2 = 0) {
    if (e > max) {
      max = e;
      arg = a;
      arg2 = a2;
    }
    sum += e;
    ++n;
  }
};

template <typename F>
long double ulp_error(F got, long double exact) {
  if (std::isnan(exact)) return std::isnan(got) ? 0 : INFINITY;
  if (exact == 0) return got == 0 ? 0 : INFINITY;
  int e = 0;
  std::frexp(exact, &e);  // |exact| in [2^(e-1), 2^e)
  const int min_e = std::numeric_limits<F>::min_exponent;
  const int ue = (e < min_e ? min_e : e) - std::numeric_limits<F>::digits;
  return std::fabs(static_cast<long double>(got) - exact) / std::ldexp(1.0L, ue);
}

void row(const char* fn, const char* type, const stat& s, const char* unit, const char* domain) {
  std::printf("| %s | %s | %s | %.3Lg | %.3Lg | %s | %zu |\n", fn, type, domain, s.max, s.n ? s.sum / s.n : 0.0L,
              unit, s.n);
}

template <typename F>
void float_rows(const char* type, long double trig_max, unsigned n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<long double> trig(-trig_max, trig_max), unit(-1, 1), pos(0, 1e6);
  std::uniform_real_distribution<long double> expo(-40, 40);
  stat s_sqrt, s_rsqrt, s_sin, s_cos, s_atan2, s_asin, s_acos;
  for (unsigned i = 0; i < n; ++i) {
    const F p = static_cast<F>(std::ldexp(1.0L, 0) * std::pow(2.0L, expo(rng)));
    s_sqrt.add(ulp_error(qorient::sqrt(p), std::sqrt(static_cast<long double>(p))), p);
    s_rsqrt.add(ulp_error(qorient::rsqrt(p), 1 / std::sqrt(static_cast<long double>(p))), p);
    const F x = static_cast<F>(i % 4 == 0 ? trig(rng) / 1024 : trig(rng));
    s_sin.add(ulp_error(qorient::sin(x), std::sin(static_cast<long double>(x))), x);
    s_cos.add(ulp_error(qorient::cos(x), std::cos(static_cast<long double>(x))), x);
    const F y = static_cast<F>(unit(rng) * std::pow(2.0L, expo(rng) / 4)), z = static_cast<F>(unit(rng));
    s_atan2.add(ulp_error(qorient::atan2(y, z), std::atan2(static_cast<long double>(y), static_cast<long double>(z))), y,
                z);
    const F u = static_cast<F>(i % 3 == 0 ? 1 - std::pow(2.0L, -expo(rng) / 2 - 21) : unit(rng));
    s_asin.add(ulp_error(qorient::asin(u), std::asin(static_cast<long double>(u))), u);
    s_acos.add(ulp_error(qorient::acos(u), std::acos(static_cast<long double>(u))), u);
  }
  char dom[64];
  std::snprintf(dom, sizeof dom, "\\|x\\| <= %.0Lf", trig_max);
  row("sqrt", type, s_sqrt, "ULP", "2^-40..2^40");
  row("rsqrt", type, s_rsqrt, "ULP", "2^-40..2^40");
  row("sin", type, s_sin, "ULP", dom);
  row("cos", type, s_cos, "ULP", dom);
  row("atan2", type, s_atan2, "ULP", "random");
  row("asin", type, s_asin, "ULP", "[-1, 1], dense near 1");
  row("acos", type, s_acos, "ULP", "[-1, 1], dense near 1");
}

template <typename T>
long double val(T v) {
  return static_cast<long double>(v.raw()) / std::ldexp(1.0L, int(T::frac_bits));
}
template <typename T>
long double lsb(T got, long double exact) {
  using S = typename T::storage_type;
  const long double sc = std::ldexp(1.0L, int(T::frac_bits));
  const long double hi = static_cast<long double>(std::numeric_limits<S>::max()) / sc;
  const long double lo = static_cast<long double>(std::numeric_limits<S>::lowest()) / sc;
  const long double e = exact > hi ? hi : exact < lo ? lo : exact;
  return std::fabs(val(got) - e) * sc;
}

template <typename T>
void fixed_rows(const char* type) {
  using S = typename T::storage_type;
  using A = angle_t<T>;
  const std::int64_t lo = std::numeric_limits<S>::lowest(), hi = std::numeric_limits<S>::max();
  std::vector<std::int64_t> in;
  const std::int64_t step = sizeof(S) == 2 ? 1 : 4099;
  for (std::int64_t r = lo; r <= hi; r += step) in.push_back(r);
  stat s_sqrt, s_rsqrt, s_sin, s_cos, s_atan2, s_asin, s_acos;
  for (std::int64_t r : in) {
    const T x = T::from_raw(static_cast<S>(r));
    const long double v = val(x);
    if (r > 0) {
      s_sqrt.add(lsb(qorient::sqrt(x), std::sqrt(v)), v);
      s_rsqrt.add(lsb(qorient::rsqrt(x), 1 / std::sqrt(v)), v);
    }
    s_sin.add(lsb(qorient::sin(x), std::sin(v)), v);
    s_cos.add(lsb(qorient::cos(x), std::cos(v)), v);
    const long double c = v > 1 ? 1 : v < -1 ? -1 : v;
    s_asin.add(lsb(qorient::asin(x), std::asin(c)), v);
    s_acos.add(lsb(qorient::acos(x), std::acos(c)), v);
  }
  for (std::size_t i = 0; i < in.size(); i += in.size() / 1500 + 1)
    for (std::size_t j = 0; j < in.size(); j += in.size() / 1500 + 1) {
      if (in[i] == 0 && in[j] == 0) continue;
      const A a = qorient::atan2(T::from_raw(static_cast<S>(in[i])), T::from_raw(static_cast<S>(in[j])));
      s_atan2.add(lsb(a, std::atan2(static_cast<long double>(in[i]), static_cast<long double>(in[j]))), 0);
    }
  const std::string at = std::string("LSB of ") + (std::is_same<A, q3_29>::value   ? "q3_29"
                                                     : std::is_same<A, q3_13>::value ? "q3_13"
                                                                                     : type);
  const char* dom = sizeof(S) == 2 ? "every raw value" : "every 4099th raw value";
  row("sqrt", type, s_sqrt, "LSB", dom);
  row("rsqrt", type, s_rsqrt, "LSB", dom);
  row("sin", type, s_sin, "LSB", dom);
  row("cos", type, s_cos, "LSB", dom);
  row("atan2", type, s_atan2, at.c_str(), "1500 x 1500 grid");
  row("asin", type, s_asin, at.c_str(), dom);
  row("acos", type, s_acos, at.c_str(), dom);
}

}  // namespace

int main() {
  std::printf("## Math functions\n\n");
  std::printf("Made by `qorient_accuracy_math` (tests/accuracy/math_accuracy.cpp), reference: long double.\n\n");
  std::printf("| function | type | inputs | max error | mean error | unit | samples |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  float_rows<float>("float", 4096, 400000);
  float_rows<double>("double", 1048576, 400000);
  fixed_rows<q1_15>("q1_15");
  fixed_rows<q2_14>("q2_14");
  fixed_rows<q3_13>("q3_13");
  fixed_rows<q1_31>("q1_31");
  fixed_rows<q2_30>("q2_30");
  fixed_rows<q3_29>("q3_29");
  fixed_rows<q16_16>("q16_16");
  std::printf("\n");
  return 0;
}
