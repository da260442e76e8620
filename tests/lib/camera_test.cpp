// camera.hpp: look_at (and its fallbacks), camera position and frame, perspective (three depth variants),
// orthographic, project / unproject, orbit cameras; float, double, q16_16.
#include <qorient/camera.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "rotation_support.hpp"

namespace {

using namespace qtest;
using qorient::mat4;
using qorient::vec3;
using A = qorient::depth_range;

using CameraScalars = ::testing::Types<float, double, qorient::q16_16>;

template <typename T>
class Camera : public ::testing::Test {};
TYPED_TEST_SUITE(Camera, CameraScalars, ScalarNames);

template <typename T>
ld tol(ld scale = 1) {
  return (qorient::scalar_traits<T>::is_fixed ? 4 : 16) * unit<T>() * scale;
}
template <typename T>
vec3<T> v(ld x, ld y, ld z) {
  return from_ld<T>(vld{x, y, z});
}
template <typename T>
ld m4diff(const mat4<T>& a, const mat4<T>& b) {
  ld e = 0;
  for (int i = 0; i < 16; ++i) e = std::fmax(e, std::fabs(to_ld(a.m[i]) - to_ld(b.m[i])));
  return e;
}

TYPED_TEST(Camera, LookAtPutsTheCenterOnTheNegativeZAxis) {
  using T = TypeParam;
  rng r(31);
  for (int i = 0; i < 300; ++i) {
    const vec3<T> eye = v<T>(r.uniform(-10, 10), r.uniform(-10, 10), r.uniform(-10, 10));
    const vec3<T> ctr = v<T>(r.uniform(-10, 10), r.uniform(-10, 10), r.uniform(-10, 10));
    const auto view = qorient::look_at(eye, ctr, vec3<T>::unit_y());
    ASSERT_TRUE(view.ok());
    EXPECT_TRUE(qorient::is_isometry(view.value, from_ld<T>(tol<T>(4))));
    const vld c = to_ld(qorient::transform_point(view.value, ctr));
    const ld dist = std::sqrt(std::pow(to_ld(ctr.x - eye.x), 2) + std::pow(to_ld(ctr.y - eye.y), 2) +
                              std::pow(to_ld(ctr.z - eye.z), 2));
    EXPECT_LE(vdiff(c, vld{0, 0, -dist}), tol<T>(64));
    EXPECT_LE(vdiff(to_ld(qorient::transform_point(view.value, eye)), vld{0, 0, 0}), tol<T>(32));
    // World up stays in the camera's upper half plane: camera x has no world-y part.
    EXPECT_LE(std::fabs(to_ld(view.value(0, 1))), tol<T>());
    EXPECT_GE(to_ld(view.value(1, 1)), 0.0L);
  }
}

TYPED_TEST(Camera, LookAtMatchesTheGluFormula) {
  using T = TypeParam;
  // eye (0, 0, 5) looking at the origin, up y: the identity rotation and t = (0, 0, -5).
  const auto view = qorient::look_at(v<T>(0, 0, 5), v<T>(0, 0, 0), v<T>(0, 1, 0));
  ASSERT_TRUE(view.ok());
  EXPECT_EQ(view.value, qorient::translation(v<T>(0, 0, -5)));
  // eye on +x looking at the origin: camera right is world -z... (f = -x, s = f x y = -z).
  const auto vx = qorient::look_at(v<T>(3, 0, 0), v<T>(0, 0, 0), v<T>(0, 2, 0));
  const T rows[16] = {T(0), T(0), T(-1), T(0), T(0), T(1), T(0), T(0), T(1), T(0), T(0), T(-3),
                      T(0), T(0), T(0),  T(1)};
  EXPECT_LE(m4diff(vx.value, mat4<T>::from_rows(rows)), tol<T>());
}

TYPED_TEST(Camera, LookAtFallsBackWhenUpIsParallelOrEyeIsCenter) {
  using T = TypeParam;
  const vec3<T> eye = v<T>(1, 2, 3);
  const auto p = qorient::look_at(eye, v<T>(1, 7, 3), vec3<T>::unit_y());  // looking straight up
  EXPECT_EQ(p.code, qorient::status::zero_length);
  EXPECT_TRUE(qorient::is_isometry(p.value, from_ld<T>(tol<T>(4))));
  EXPECT_LE(vdiff(to_ld(qorient::transform_point(p.value, v<T>(1, 7, 3))), vld{0, 0, -5}), tol<T>(16));
  const auto z = qorient::look_at(eye, v<T>(2, 3, 4), vec3<T>::zero());  // no up at all
  EXPECT_EQ(z.code, qorient::status::zero_length);
  EXPECT_TRUE(qorient::is_isometry(z.value, from_ld<T>(tol<T>(4))));
  const auto s = qorient::look_at(eye, eye, vec3<T>::unit_y());
  EXPECT_EQ(s.code, qorient::status::zero_length);
  EXPECT_EQ(s.value, qorient::translation(-eye));
}

TEST(CameraFloat, LookAtReportsNonFiniteInput) {
  const auto n = qorient::look_at(qorient::vec3f{NAN, 0.f, 0.f}, qorient::vec3f{0.f, 0.f, 0.f}, {0.f, 1.f, 0.f});
  EXPECT_EQ(n.code, qorient::status::not_finite);
  for (float x : n.value.m) EXPECT_TRUE(std::isfinite(x));
}

TYPED_TEST(Camera, CameraPositionAndFrameInvertTheView) {
  using T = TypeParam;
  rng r(32);
  for (int i = 0; i < 300; ++i) {
    const vec3<T> eye = v<T>(r.uniform(-10, 10), r.uniform(-10, 10), r.uniform(-10, 10));
    const vec3<T> ctr = v<T>(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
    const auto view = qorient::look_at(eye, ctr, vec3<T>::unit_y());
    EXPECT_LE(vdiff(to_ld(qorient::camera_position(view.value)), to_ld(eye)), tol<T>(32));
    const qorient::camera_frame<T> f = qorient::to_frame(view.value);
    // front points from eye to center.
    const vld fr = to_ld(f.axes.col(2));
    const vld d = to_ld(qorient::normalize(ctr - eye).value);
    EXPECT_LE(vdiff(fr, d), tol<T>(8));
    EXPECT_LE(m4diff(qorient::to_view(f), view.value), tol<T>(64));
  }
}

TYPED_TEST(Camera, PerspectiveMapsFrustumCornersToCubeCorners) {
  using T = TypeParam;
  const ld fovy = 1.0L, aspect = 1.5L, n = 0.5L, fr = 50.0L;
  for (A range : {A::negative_one_to_one, A::zero_to_one}) {
    const auto p = qorient::perspective(qorient::angle_t<T>(fovy), from_ld<T>(aspect), from_ld<T>(n), from_ld<T>(fr),
                                        range);
    ASSERT_TRUE(p.ok());
    const ld zlo = range == A::negative_one_to_one ? -1 : 0;
    for (ld dist : {n, fr}) {
      const ld hy = dist * std::tan(fovy / 2), hx = hy * aspect;
      for (int c = 0; c < 4; ++c) {
        const vec3<T> corner = v<T>((c & 1) ? hx : -hx, (c & 2) ? hy : -hy, -dist);
        const auto ndc = qorient::project(p.value, corner);
        ASSERT_TRUE(ndc.ok());
        const vld e{(c & 1) ? 1.0L : -1.0L, (c & 2) ? 1.0L : -1.0L, dist == n ? zlo : 1.0L};
        // q16_16: the far corner's coordinates are rounded to 2^-16 at distance 50 (relative 1e-6): 2e-3 in z.
        EXPECT_LE(vdiff(to_ld(ndc.value), e), qorient::scalar_traits<T>::is_fixed ? 3e-3L : tol<T>(64));
      }
    }
  }
}

TYPED_TEST(Camera, InfinitePerspectiveIsTheLimitOfFarPlanes) {
  using T = TypeParam;
  for (A range : {A::negative_one_to_one, A::zero_to_one}) {
    const auto inf = qorient::perspective_infinite(qorient::angle_t<T>(1.2), T(2), from_ld<T>(0.25L), range);
    const auto fin = qorient::perspective(qorient::angle_t<T>(1.2), T(2), from_ld<T>(0.25L), T(10000), range);
    ASSERT_TRUE(inf.ok() && fin.ok());
    EXPECT_LE(m4diff(inf.value, fin.value), 1e-4L + tol<T>());
    const auto near_pt = qorient::project(inf.value, v<T>(0, 0, -0.25L));
    EXPECT_LE(std::fabs(to_ld(near_pt.value.z) - (range == A::negative_one_to_one ? -1 : 0)), tol<T>(4));
    const auto far_pt = qorient::project(inf.value, v<T>(0, 0, -1000));
    EXPECT_LE(std::fabs(to_ld(far_pt.value.z) - 1), 1e-3L);
  }
}

TYPED_TEST(Camera, InvalidProjectionsReportAndReturnIdentity) {
  using T = TypeParam;
  using Ang = qorient::angle_t<T>;
  for (const auto& p : {qorient::perspective(Ang(0), T(1), T(1), T(2)), qorient::perspective(Ang(1), T(0), T(1), T(2)),
                        qorient::perspective(Ang(1), T(1), T(0), T(2)), qorient::perspective(Ang(1), T(1), T(2), T(2)),
                        qorient::perspective(Ang(3.2), T(1), T(1), T(2)),
                        qorient::perspective_infinite(Ang(1), T(1), T(-1)),
                        qorient::orthographic(T(1), T(1), T(0), T(1), T(0), T(1))}) {
    EXPECT_EQ(p.code, qorient::status::zero_length);
    EXPECT_EQ(p.value, mat4<T>::identity());
  }
}

TYPED_TEST(Camera, OrthographicMapsBoxCornersToCubeCorners) {
  using T = TypeParam;
  for (A range : {A::negative_one_to_one, A::zero_to_one}) {
    const auto o = qorient::orthographic(T(-4), T(2), T(-1), T(3), from_ld<T>(0.5L), T(20), range);
    ASSERT_TRUE(o.ok());
    for (int c = 0; c < 8; ++c) {
      const vec3<T> corner = v<T>((c & 1) ? 2 : -4, (c & 2) ? 3 : -1, (c & 4) ? -20 : -0.5L);
      const auto ndc = qorient::project(o.value, corner);
      const vld e{(c & 1) ? 1.0L : -1.0L, (c & 2) ? 1.0L : -1.0L,
                  (c & 4) ? 1.0L : (range == A::negative_one_to_one ? -1.0L : 0.0L)};
      EXPECT_LE(vdiff(to_ld(ndc.value), e), tol<T>(8));
    }
  }
}

TYPED_TEST(Camera, UnprojectInvertsProject) {
  using T = TypeParam;
  rng r(33);
  const auto view = qorient::look_at(v<T>(2, 3, 6), v<T>(0, 0, 0), v<T>(0, 1, 0));
  for (A range : {A::negative_one_to_one, A::zero_to_one}) {
    const auto proj = qorient::perspective(qorient::angle_t<T>(0.9), from_ld<T>(1.25L), from_ld<T>(0.5L), T(40), range);
    const mat4<T> pv = proj.value * view.value;
    for (int i = 0; i < 300; ++i) {
      const vec3<T> p = v<T>(r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2));
      const auto ndc = qorient::project(pv, p);
      ASSERT_TRUE(ndc.ok());
      const auto back = qorient::unproject(pv, ndc.value);
      ASSERT_TRUE(back.ok());
      // q16_16: NDC depth is rounded to 2^-16 where dz/dz_ndc ~ 40: a few 1e-3 along the view ray.
      EXPECT_LE(vdiff(to_ld(back.value), to_ld(p)), qorient::scalar_traits<T>::is_fixed ? 1e-2L : tol<T>(2048));
    }
  }
  EXPECT_EQ(qorient::project(qorient::perspective(qorient::angle_t<T>(1), T(1), T(1), T(2)).value, v<T>(1, 1, 0)).code,
            qorient::status::zero_length);
  mat4<T> sing = mat4<T>::identity();
  sing(2, 2) = T(0);
  EXPECT_EQ(qorient::unproject(sing, v<T>(0, 0, 0)).code, qorient::status::zero_length);
}

TYPED_TEST(Camera, OrbitLooksAtTheTargetFromTheSphere) {
  using T = TypeParam;
  rng r(34);
  const vec3<T> target = v<T>(1, -2, 0.5L);
  for (int i = 0; i < 300; ++i) {
    const ld th = r.uniform(-3.1L, 3.1L), ph = r.uniform(-1.5L, 1.5L), radius = r.uniform(0.5L, 8);
    const mat4<T> o = qorient::orbit(target, from_ld<T>(radius), qorient::angle_t<T>(th), qorient::angle_t<T>(ph));
    EXPECT_TRUE(qorient::is_isometry(o, from_ld<T>(tol<T>(4))));
    const vld eye{1 + radius * std::cos(ph) * std::sin(th), -2 + radius * std::sin(ph),
                  0.5L + radius * std::cos(ph) * std::cos(th)};
    EXPECT_LE(vdiff(to_ld(qorient::camera_position(o)), eye), tol<T>(64));
    EXPECT_LE(vdiff(to_ld(qorient::transform_point(o, target)), vld{0, 0, -radius}), tol<T>(64));
    if (std::fabs(ph) < 1.4L) {  // away from the poles it is look_at with world up
      const auto la = qorient::look_at(from_ld<T>(eye), target, vec3<T>::unit_y());
      EXPECT_LE(m4diff(o, la.value), qorient::scalar_traits<T>::is_fixed ? 2e-3L : tol<T>(256));
    }
  }
  // Straight above: still a valid camera (no gimbal singularity), right = (cos theta, 0, -sin theta).
  const mat4<T> top = qorient::orbit(target, T(2), qorient::angle_t<T>(0), qorient::angle_t<T>(1.5707963267948966));
  EXPECT_TRUE(qorient::is_isometry(top, from_ld<T>(tol<T>(4))));
  EXPECT_LE(vdiff(to_ld(qorient::to_frame(top).axes.col(0)), vld{1, 0, 0}), tol<T>(4));
}

TYPED_TEST(Camera, OrbitRollTurnsTheCameraAboutItsViewAxis) {
  using T = TypeParam;
  const vec3<T> target = vec3<T>::zero();
  const mat4<T> o = qorient::orbit(target, T(3), qorient::angle_t<T>(0.4), qorient::angle_t<T>(0.3));
  const mat4<T> rolled = qorient::orbit(target, T(3), qorient::angle_t<T>(0.4), qorient::angle_t<T>(0.3),
                                        qorient::angle_t<T>(1.5707963267948966));
  const auto f0 = qorient::to_frame(o), f1 = qorient::to_frame(rolled);
  // Roll by +90 degrees: the new right is the old up, the new up the old -right; front and position unchanged.
  EXPECT_LE(vdiff(to_ld(f1.axes.col(0)), to_ld(f0.axes.col(1))), tol<T>(4));
  EXPECT_LE(vdiff(to_ld(f1.axes.col(1)), to_ld(-f0.axes.col(0))), tol<T>(4));
  EXPECT_LE(vdiff(to_ld(f1.axes.col(2)), to_ld(f0.axes.col(2))), tol<T>(4));
  EXPECT_LE(vdiff(to_ld(f1.position), to_ld(f0.position)), tol<T>(16));
}

}  // namespace
