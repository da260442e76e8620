// Size group "polar": polar, polar_svd, interpolate_affine, for q16_16 and float.
#include <qorient/polar.hpp>

using namespace qorient;
#define QO_ROOTS(T, tag)                                                                                    \
  extern "C" void qo_polar_##tag(const mat3<T>* a, polar_decomposition<T>* o) { *o = polar(*a); }         \
  extern "C" void qo_polar_svd_##tag(const mat3<T>* a, polar_decomposition<T>* o) { *o = polar_svd(*a); } \
  extern "C" void qo_interpolate_affine_##tag(const mat4<T>* a, const mat4<T>* b, T t, mat4<T>* o) {      \
    *o = interpolate_affine(*a, *b, t).value;                                                               \
  }
QO_ROOTS(q16_16, q16_16)
QO_ROOTS(float, float)
