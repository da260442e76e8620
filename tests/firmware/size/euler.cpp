// Size group "Euler": to_euler (quaternion and matrix) and from_euler / euler_to_mat3, every sequence and frame
// (run-time arguments), for q2_30 and float.
#include <qorient/euler.hpp>

using namespace qorient;
#define QO_ROOTS(T, tag)                                                                                      \
  extern "C" void qo_to_euler_##tag(const quat<T>* q, euler_sequence s, euler_frame f, euler_decomposition<T>* o) { \
    *o = to_euler(*q, s, f);                                                                                  \
  }                                                                                                           \
  extern "C" void qo_to_euler_m_##tag(const mat3<T>* m, euler_sequence s, euler_frame f,                      \
                                      euler_decomposition<T>* o) {                                            \
    *o = to_euler(*m, s, f);                                                                                  \
  }                                                                                                           \
  extern "C" void qo_from_euler_##tag(const euler_angles<T>* e, euler_sequence s, euler_frame f, quat<T>* o) { \
    *o = from_euler(*e, s, f);                                                                                \
  }                                                                                                           \
  extern "C" void qo_euler_to_mat3_##tag(const euler_angles<T>* e, euler_sequence s, euler_frame f, mat3<T>* o) { \
    *o = euler_to_mat3(*e, s, f);                                                                             \
  }
QO_ROOTS(q2_30, q2_30)
QO_ROOTS(float, float)
