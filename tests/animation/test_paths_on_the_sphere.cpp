// Directions along great circles and cameras along orbits, against closed forms: a light's
// direction keyed at two or three points of a circle, a camera keyed at two points of a turntable
// orbit or of a dolly.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/animation/orbit.hpp"

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

double degrees(double radians) {
  return radians * 180 / kPi;
}

glm::dvec3 on_circle(double degrees_from_x) {
  const double a = degrees_from_x * kPi / 180;
  return {std::cos(a), std::sin(a), 0};
}

TEST(Directions, LinearKeysMoveAtConstantAngularSpeed) {
  const Track<glm::dvec3> t = {{1, {1, 0, 0}, Interpolation::Linear}, {11, {0, 2, 0}}};
  for (double f = 1; f <= 11; f += 0.5) {
    const glm::dvec3 d = evaluate_direction(t, f, {0, 0, 1});
    EXPECT_NEAR(glm::length(d), 1.0, 1e-12) << "on the sphere, not component by component";
    EXPECT_NEAR(d.z, 0.0, 1e-12);
    EXPECT_NEAR(degrees(std::atan2(d.y, d.x)), 9.0 * (f - 1), 1e-9) << f;
  }
}

TEST(Directions, SmoothKeysKeepTheirSpeedThroughAKey) {
  // Keys at 0°, 45°, 90° on frames 1, 11, 21: the cumulative angle (0, 45, 90) has slope 4.5° per
  // frame at the middle key and 0 at the ends; at frame 6 the Hermite gives
  //   ½·45 − ⅛·(4.5·10) = 16.875°.
  const Track<glm::dvec3> t = {{1, on_circle(0)}, {11, on_circle(45)}, {21, on_circle(90)}};
  const glm::dvec3 d = evaluate_direction(t, 6.0, {0, 0, 1});
  EXPECT_NEAR(degrees(std::atan2(d.y, d.x)), 16.875, 1e-9);
  const auto angle_at = [&](double f) {
    const glm::dvec3 v = evaluate_direction(t, f, {0, 0, 1});
    return degrees(std::atan2(v.y, v.x));
  };
  const double h = 1e-4;
  EXPECT_NEAR((angle_at(11) - angle_at(11 - h)) / h, 4.5, 1e-3);
  EXPECT_NEAR((angle_at(11 + h) - angle_at(11)) / h, 4.5, 1e-3);
}

TEST(Directions, TurningBackStopsAtTheKey) {
  // Out to 60° and back: the direction never passes 60° and rests there (flat, like a scalar
  // at an extremum).
  const Track<glm::dvec3> t = {{1, on_circle(0)}, {11, on_circle(60)}, {21, on_circle(0)}};
  for (double f = 1; f <= 21; f += 0.1) {
    const glm::dvec3 v = evaluate_direction(t, f, {0, 0, 1});
    EXPECT_LE(degrees(std::atan2(v.y, v.x)), 60.0 + 1e-9);
  }
  const glm::dvec3 near_key = evaluate_direction(t, 11.01, {0, 0, 1});
  EXPECT_NEAR(degrees(std::atan2(near_key.y, near_key.x)), 60.0, 1e-3);
}

TEST(Directions, OppositeKeysStillGiveUnitDirections) {
  const Track<glm::dvec3> t = {{1, {1, 0, 0}, Interpolation::Linear}, {3, {-1, 0, 0}}};
  const glm::dvec3 mid = evaluate_direction(t, 2.0, {0, 0, 1});
  EXPECT_NEAR(glm::length(mid), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(mid, glm::dvec3(1, 0, 0)), 0.0, 1e-12);
}

TEST(Slerp, ShorterArc) {
  const glm::dvec3 a = on_circle(350), b = on_circle(10);
  const glm::dvec3 mid = slerp(a, b, 0.5);
  EXPECT_NEAR(mid.x, 1.0, 1e-12);
  EXPECT_NEAR(degrees(arc(a, b)), 20.0, 1e-9);
}

Orbit camera_at(const glm::dvec3& position, const glm::dvec3& focal = {0, 0, 0}) {
  Orbit o;
  o.position = position;
  o.focal_point = focal;
  o.view_up = {0, 1, 0};
  return o;
}

TEST(Orbits, ATurntableStaysOnItsCircle) {
  // A quarter turn about the vertical axis through a focal point away from the origin.
  const glm::dvec3 focal(100, -50, 20);
  const Track<Orbit> t = {{1, camera_at(focal + glm::dvec3(0, 0, 5), focal), Interpolation::Linear},
                          {25, camera_at(focal + glm::dvec3(5, 0, 0), focal)}};
  for (double f = 1; f <= 25; f += 0.25) {
    const Orbit o = evaluate_orbit(t, f, {});
    const glm::dvec3 offset = o.position - focal;
    EXPECT_NEAR(glm::length(offset), 5.0, 1e-9) << "a chord would come closer: " << f;
    EXPECT_NEAR(offset.y, 0.0, 1e-9);
    EXPECT_NEAR(degrees(std::atan2(offset.x, offset.z)), 90.0 * (f - 1) / 24, 1e-7);
    EXPECT_NEAR(glm::dot(o.view_up, glm::dvec3(0, 1, 0)), 1.0, 1e-12);
  }
}

TEST(Orbits, DistanceAndScaleChangeGeometrically) {
  Orbit a = camera_at({0, 0, 2}), b = camera_at({0, 0, 8});
  a.parallel_scale = 1;
  b.parallel_scale = 4;
  a.view_angle = 20;
  b.view_angle = 40;
  const Orbit mid = interpolate_orbit(a, b, 0.5);
  EXPECT_NEAR(mid.position.z, 4.0, 1e-12);
  EXPECT_NEAR(mid.parallel_scale, 2.0, 1e-12);
  EXPECT_NEAR(mid.view_angle, 30.0, 1e-12);
}

TEST(Orbits, UpTurnsWithTheView) {
  // Rolling the camera by 90° about its view: up goes from y to x through the diagonal.
  Orbit a = camera_at({0, 0, 5}), b = camera_at({0, 0, 5});
  b.view_up = {1, 0, 0};
  const Orbit mid = interpolate_orbit(a, b, 0.5);
  EXPECT_NEAR(mid.view_up.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(mid.view_up.y, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(glm::length(mid.position - glm::dvec3(0, 0, 5)), 0.0, 1e-12);
}

TEST(Orbits, EqualKeysHold) {
  const Track<Orbit> t = {{1, camera_at({0, 0, 5})}, {9, camera_at({0, 0, 5})}};
  EXPECT_EQ(evaluate_orbit(t, 4.0, {}).position, glm::dvec3(0, 0, 5));
}

}  // namespace
}  // namespace glint
