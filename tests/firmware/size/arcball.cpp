// Size group "arcball": an arcball's begin, drag and end, for q2_30 and float (int32 pointer coordinates).
#include <qorient/arcball.hpp>

using namespace qorient;
#define QO_ROOTS(T, tag)                                                                                     \
  extern "C" void qo_arcball_begin_##tag(arcball<T, std::int32_t>* b, const arcball_point<std::int32_t>* p) { \
    (void)b->begin(*p);                                                                                      \
  }                                                                                                          \
  extern "C" void qo_arcball_drag_##tag(arcball<T, std::int32_t>* b, const arcball_point<std::int32_t>* p,   \
                                        quat<T>* o) {                                                        \
    *o = b->drag(*p).value;                                                                                  \
  }                                                                                                          \
  extern "C" void qo_arcball_end_##tag(arcball<T, std::int32_t>* b) { (void)b->end(); }
QO_ROOTS(q2_30, q2_30)
QO_ROOTS(float, float)
