// Size group "interpolation": slerp, slerp_long, nlerp, blend, average, for q2_30 and float.
#include <qorient/slerp.hpp>

using namespace qorient;
#define QO_ROOTS(T, tag)                                                                                   \
  extern "C" void qo_slerp_##tag(const quat<T>* a, const quat<T>* b, T t, quat<T>* o) { *o = slerp(*a, *b, t); } \
  extern "C" void qo_slerp_long_##tag(const quat<T>* a, const quat<T>* b, T t, quat<T>* o) {              \
    *o = slerp_long(*a, *b, t);                                                                            \
  }                                                                                                        \
  extern "C" void qo_nlerp_##tag(const quat<T>* a, const quat<T>* b, T t, quat<T>* o) { *o = nlerp(*a, *b, t); } \
  extern "C" void qo_blend_##tag(const quat<T>* q, const T* w, unsigned n, quat<T>* o) { *o = blend(q, w, n).value; } \
  extern "C" void qo_average_##tag(const quat<T>* q, const T* w, unsigned n, quat<T>* o) {                \
    *o = average(q, w, n).value;                                                                           \
  }
QO_ROOTS(q2_30, q2_30)
QO_ROOTS(float, float)
