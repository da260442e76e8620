// Size group "affine and camera": mat4 product, inverse, inverse_trs, transform_point, look_at, perspective,
// orthographic, project, unproject, orbit, for q16_16 and float.
#include <qorient/affine.hpp>
#include <qorient/camera.hpp>

using namespace qorient;
#define QO_ROOTS(T, tag)                                                                                     \
  extern "C" void qo_mat4_mul_##tag(const mat4<T>* a, const mat4<T>* b, mat4<T>* o) { *o = *a * *b; }       \
  extern "C" void qo_inverse_##tag(const mat4<T>* a, mat4<T>* o) { *o = inverse(*a).value; }               \
  extern "C" void qo_inverse_trs_##tag(const vec3<T>* t, const quat<T>* r, const vec3<T>* s, mat4<T>* o) {  \
    *o = inverse_trs(*t, *r, *s).value;                                                                      \
  }                                                                                                          \
  extern "C" void qo_transform_point_##tag(const mat4<T>* a, const vec3<T>* v, vec3<T>* o) {                \
    *o = transform_point(*a, *v);                                                                            \
  }                                                                                                          \
  extern "C" void qo_look_at_##tag(const vec3<T>* e, const vec3<T>* c, const vec3<T>* u, mat4<T>* o) {      \
    *o = look_at(*e, *c, *u).value;                                                                          \
  }                                                                                                          \
  extern "C" void qo_perspective_##tag(angle_t<T> f, T a, T n, T fa, mat4<T>* o) {                         \
    *o = perspective(f, a, n, fa).value;                                                                     \
  }                                                                                                          \
  extern "C" void qo_orthographic_##tag(const T* p, mat4<T>* o) {                                           \
    *o = orthographic(p[0], p[1], p[2], p[3], p[4], p[5]).value;                                             \
  }                                                                                                          \
  extern "C" void qo_project_##tag(const mat4<T>* a, const vec3<T>* v, vec3<T>* o) { *o = project(*a, *v).value; } \
  extern "C" void qo_unproject_##tag(const mat4<T>* a, const vec3<T>* v, vec3<T>* o) {                      \
    *o = unproject(*a, *v).value;                                                                            \
  }                                                                                                          \
  extern "C" void qo_orbit_##tag(const vec3<T>* c, T d, angle_t<T> y, angle_t<T> p, mat4<T>* o) {           \
    *o = orbit(*c, d, y, p);                                                                                 \
  }
QO_ROOTS(q16_16, q16_16)
QO_ROOTS(float, float)
