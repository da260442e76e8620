// Stack probe: one out-of-line call of each public function (per scalar type a firmware uses), with inputs from
// and results to external globals so that nothing folds away and the wrappers' own frames stay small.
// tests/firmware/stack-table.sh compiles it for Cortex-M0+ and M4F with -fcallgraph-info=su and reports the
// deepest call chain under each probe:: function. Compiled only, never linked or run.
#include <cstdint>

#include <qorient/qorient.hpp>

namespace probe {

using namespace qorient;

template <typename T>
struct in {
  inline static quat<T> q{}, r{};
  inline static vec3<T> v{}, w{};
  inline static mat3<T> m{};
  inline static mat4<T> a{}, b{};
  inline static T s{};
  inline static angle_t<T> th{};
  inline static euler_angles<T> e{};
};

template <typename X>
struct out {
  inline static X x{};
};
template <typename X>
void put(const X& x) {
  out<X>::x = x;
}

#define QORIENT_PROBE(name, expr)                 \
  template <typename T>                           \
  __attribute__((noinline)) void name() {         \
    using I = in<T>;                              \
    put(expr);                                    \
  }
// math.hpp
QORIENT_PROBE(sqrt_, sqrt(I::s))
QORIENT_PROBE(rsqrt_, rsqrt(I::s))
QORIENT_PROBE(sin_, sin(I::th))
QORIENT_PROBE(cos_, cos(I::th))
QORIENT_PROBE(sincos_, sincos(I::th))
QORIENT_PROBE(atan2_, atan2(I::s, I::q.w))
QORIENT_PROBE(asin_, asin(I::s))
QORIENT_PROBE(acos_, acos(I::s))
// vec.hpp, quat.hpp
QORIENT_PROBE(vec_normalize, normalize(I::v))
QORIENT_PROBE(vec_norm, norm(I::v))
QORIENT_PROBE(cross_, cross(I::v, I::w))
QORIENT_PROBE(quat_product, I::q * I::r)
QORIENT_PROBE(quat_normalize, normalize(I::q))
QORIENT_PROBE(quat_inverse, inverse(I::q))
QORIENT_PROBE(quat_norm, norm(I::q))
QORIENT_PROBE(rotate_, rotate(I::q, I::v))
QORIENT_PROBE(rotate_passive_, rotate_passive(I::q, I::v))
QORIENT_PROBE(to_mat3_, to_mat3(I::q))
QORIENT_PROBE(from_mat3_, from_mat3(I::m))
QORIENT_PROBE(from_axis_angle_, from_axis_angle(I::v, I::th))
QORIENT_PROBE(to_axis_angle_, to_axis_angle(I::q))
QORIENT_PROBE(rotation_between_, rotation_between(I::v, I::w))
QORIENT_PROBE(angle_between_, angle_between(I::q, I::r))
QORIENT_PROBE(canonical_, canonical(I::q))
QORIENT_PROBE(exp_, exp(I::q))
QORIENT_PROBE(log_, log(I::q))
QORIENT_PROBE(pow_int, pow(I::q, 5))
QORIENT_PROBE(pow_t, pow(I::q, I::s))
// mat.hpp
QORIENT_PROBE(mat3_product, I::m * I::m)
QORIENT_PROBE(determinant_, determinant(I::m))
QORIENT_PROBE(orthonormalize_, orthonormalize(I::m))
QORIENT_PROBE(is_rotation_, is_rotation(I::m, I::s))
// euler.hpp
QORIENT_PROBE(to_euler_quat, to_euler(I::q, euler_sequence::zyx, euler_frame::intrinsic))
QORIENT_PROBE(to_euler_proper, to_euler(I::q, euler_sequence::zxz, euler_frame::extrinsic))
QORIENT_PROBE(to_euler_mat, to_euler(I::m, euler_sequence::xyz, euler_frame::intrinsic))
QORIENT_PROBE(from_euler_, from_euler(I::e, euler_sequence::zyx, euler_frame::intrinsic))
QORIENT_PROBE(euler_to_mat3_, euler_to_mat3(I::e, euler_sequence::yzy, euler_frame::extrinsic))
// rodrigues.hpp
QORIENT_PROBE(rodrigues_, rodrigues(I::v, I::w, I::th))
QORIENT_PROBE(rodrigues_matrix_, rodrigues_matrix(I::v, I::th))
// slerp.hpp
QORIENT_PROBE(slerp_, slerp(I::q, I::r, I::s))
QORIENT_PROBE(slerp_long_, slerp_long(I::q, I::r, I::s))
QORIENT_PROBE(nlerp_, nlerp(I::q, I::r, I::s))
template <typename T>
__attribute__((noinline)) void blend_() {
  const quat<T> q[3] = {in<T>::q, in<T>::r, in<T>::q};
  const T w[3] = {in<T>::s, in<T>::s, in<T>::s};
  put(blend(q, w));
}
template <typename T>
__attribute__((noinline)) void average_() {
  const quat<T> q[3] = {in<T>::q, in<T>::r, in<T>::q};
  const T w[3] = {in<T>::s, in<T>::s, in<T>::s};
  put(average(q, w));
}
// polar.hpp
QORIENT_PROBE(polar_, polar(I::m))
QORIENT_PROBE(polar_svd_, polar_svd(I::m))
QORIENT_PROBE(interpolate_affine_, interpolate_affine(I::a, I::b, I::s))
// affine.hpp, camera.hpp
QORIENT_PROBE(mat4_product, I::a * I::b)
QORIENT_PROBE(mat4_inverse, inverse(I::a))
QORIENT_PROBE(inverse_trs_, inverse_trs(I::v, I::q, I::w))
QORIENT_PROBE(transform_point_, transform_point(I::a, I::v))
QORIENT_PROBE(look_at_, look_at(I::v, I::w, vec3<T>::unit_y()))
QORIENT_PROBE(perspective_, perspective(I::th, I::s, I::q.x, I::q.y))
QORIENT_PROBE(orthographic_, orthographic(I::q.w, I::q.x, I::q.y, I::q.z, I::s, I::r.w))
QORIENT_PROBE(project_, project(I::a, I::v))
QORIENT_PROBE(unproject_, unproject(I::a, I::v))
QORIENT_PROBE(orbit_, orbit(I::v, I::s, I::th, I::th))
// arcball.hpp
template <typename T>
arcball<T, std::int32_t> g_ball;
template <typename T>
arcball_point<std::int32_t> g_pt;
template <typename T>
__attribute__((noinline)) void arcball_begin() {
  put(g_ball<T>.begin(g_pt<T>));
}
template <typename T>
__attribute__((noinline)) void arcball_drag() {
  put(g_ball<T>.drag(g_pt<T>));
}
template <typename T>
__attribute__((noinline)) void arcball_end() {
  put(g_ball<T>.end());
}
#undef QORIENT_PROBE

template <typename T>
void all() {
  void (*const f[])() = {
      sqrt_<T>, rsqrt_<T>, sin_<T>, cos_<T>, sincos_<T>, atan2_<T>, asin_<T>, acos_<T>, vec_normalize<T>,
      vec_norm<T>, cross_<T>, quat_product<T>, quat_normalize<T>, quat_inverse<T>, quat_norm<T>, rotate_<T>,
      rotate_passive_<T>, to_mat3_<T>, from_mat3_<T>, from_axis_angle_<T>, to_axis_angle_<T>,
      rotation_between_<T>, angle_between_<T>, canonical_<T>, exp_<T>, log_<T>, pow_int<T>, pow_t<T>,
      mat3_product<T>, determinant_<T>, orthonormalize_<T>, is_rotation_<T>, to_euler_quat<T>,
      to_euler_proper<T>, to_euler_mat<T>, from_euler_<T>, euler_to_mat3_<T>, rodrigues_<T>,
      rodrigues_matrix_<T>, slerp_<T>, slerp_long_<T>, nlerp_<T>, blend_<T>, average_<T>, polar_<T>,
      polar_svd_<T>, interpolate_affine_<T>, mat4_product<T>, mat4_inverse<T>, inverse_trs_<T>,
      transform_point_<T>, look_at_<T>, perspective_<T>, orthographic_<T>, project_<T>, unproject_<T>, orbit_<T>,
      arcball_begin<T>, arcball_drag<T>, arcball_end<T>};
  for (auto* p : f) put(p);
}

}  // namespace probe

void qorient_stack_probe() {
  probe::all<float>();
  probe::all<qorient::q2_30>();
  probe::all<qorient::q2_14>();
  probe::all<qorient::q16_16>();
}
