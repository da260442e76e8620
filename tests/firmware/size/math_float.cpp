// Size group "float math": every math function for float and double.
#include <qorient/math.hpp>

using namespace qorient;
#define QO_ROOTS(T)                                                  \
  extern "C" T qo_sqrt_##T(T a) { return sqrt(a); }                  \
  extern "C" T qo_rsqrt_##T(T a) { return rsqrt(a); }                \
  extern "C" T qo_sin_##T(T a) { return sin(a); }                    \
  extern "C" T qo_cos_##T(T a) { return cos(a); }                    \
  extern "C" T qo_atan2_##T(T a, T b) { return atan2(a, b); }        \
  extern "C" T qo_asin_##T(T a) { return asin(a); }                  \
  extern "C" T qo_acos_##T(T a) { return acos(a); }
QO_ROOTS(float)
QO_ROOTS(double)
