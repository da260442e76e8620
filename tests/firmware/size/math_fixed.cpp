// Size group "fixed math": every math function for q2_30, q2_14 and q16_16 (extern "C" roots so nothing is dropped).
#include <qorient/math.hpp>

using namespace qorient;
#define QO_ROOTS(T, tag)                                                                              \
  extern "C" T::storage_type qo_sqrt_##tag(T a) { return sqrt(a).raw(); }                              \
  extern "C" T::storage_type qo_rsqrt_##tag(T a) { return rsqrt(a).raw(); }                            \
  extern "C" T::storage_type qo_sin_##tag(T a) { return sin(a).raw(); }                                \
  extern "C" T::storage_type qo_cos_##tag(T a) { return cos(a).raw(); }                                \
  extern "C" angle_t<T>::storage_type qo_atan2_##tag(T a, T b) { return atan2(a, b).raw(); }           \
  extern "C" angle_t<T>::storage_type qo_asin_##tag(T a) { return asin(a).raw(); }                     \
  extern "C" angle_t<T>::storage_type qo_acos_##tag(T a) { return acos(a).raw(); }                     \
  extern "C" T::storage_type qo_mul_##tag(T a, T b) { return (a * b).raw(); }                          \
  extern "C" T::storage_type qo_div_##tag(T a, T b) { return (a / b).raw(); }
QO_ROOTS(q2_30, q2_30)
QO_ROOTS(q2_14, q2_14)
QO_ROOTS(q16_16, q16_16)
