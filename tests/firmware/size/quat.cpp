// Size group "quaternion": product, rotate, normalize, to/from mat3, axis-angle, for q2_30 and float.
#include <qorient/quat.hpp>

using namespace qorient;
#define QO_ROOTS(T, tag)                                                                                  \
  extern "C" void qo_mul_##tag(const quat<T>* a, const quat<T>* b, quat<T>* o) { *o = *a * *b; }          \
  extern "C" void qo_rotate_##tag(const quat<T>* a, const vec3<T>* v, vec3<T>* o) { *o = rotate(*a, *v); } \
  extern "C" void qo_normalize_##tag(const quat<T>* a, quat<T>* o) { *o = normalize(*a).value; }          \
  extern "C" void qo_to_mat3_##tag(const quat<T>* a, mat3<T>* o) { *o = to_mat3(*a); }                    \
  extern "C" void qo_from_mat3_##tag(const mat3<T>* m, quat<T>* o) { *o = from_mat3(*m); }                \
  extern "C" void qo_from_axis_angle_##tag(const vec3<T>* n, const angle_t<T>* a, quat<T>* o) {          \
    *o = from_axis_angle(*n, *a).value;                                                                   \
  }                                                                                                       \
  extern "C" void qo_to_axis_angle_##tag(const quat<T>* q, axis_angle<T>* o) { *o = to_axis_angle(*q); }
QO_ROOTS(q2_30, q2_30)
QO_ROOTS(float, float)
