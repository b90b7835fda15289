#include "glint/animation/orbit.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

namespace glint {

double arc(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

glm::dvec3 slerp(const glm::dvec3& a, const glm::dvec3& b, double s) {
  const double angle = arc(a, b);
  if (angle < 1e-12) return a;
  glm::dvec3 axis = glm::cross(a, b);
  if (glm::length(axis) < 1e-9 * std::sin(std::min(angle, 1.0))) {
    // Opposite: any great circle through both; the one about the axis least aligned with a.
    const glm::dvec3 helper = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    axis = glm::cross(a, helper);
  }
  axis = glm::normalize(axis);
  // Rodrigues' rotation of a about the axis (perpendicular to a) by s·angle.
  const double turn = s * angle;
  return glm::normalize(a * std::cos(turn) + glm::cross(axis, a) * std::sin(turn));
}

namespace {

struct CameraFrame {
  glm::dquat rotation;  // maps x, y, z to right, up, back (from the focal point to the eye)
  double distance;
};

CameraFrame frame_of(const Orbit& o) {
  const glm::dvec3 offset = o.position - o.focal_point;
  const double distance = glm::length(offset);
  const glm::dvec3 back = offset / distance;
  glm::dvec3 up = o.view_up - back * glm::dot(o.view_up, back);
  up = glm::normalize(up);
  const glm::dvec3 right = glm::cross(up, back);
  return {glm::normalize(glm::quat_cast(glm::dmat3(right, up, back))), distance};
}

double log_ratio(double a, double b) {
  return a > 0 && b > 0 ? std::abs(std::log(b / a)) : 0.0;
}

}  // namespace

Orbit interpolate_orbit(const Orbit& a, const Orbit& b, double s) {
  if (s <= 0) return a;
  if (s >= 1) return b;
  const CameraFrame fa = frame_of(a), fb = frame_of(b);
  const glm::dquat q = glm::slerp(fa.rotation, fb.rotation, s);  // the shorter rotation
  const glm::dmat3 m = glm::mat3_cast(q);
  Orbit o;
  o.focal_point = a.focal_point + s * (b.focal_point - a.focal_point);
  const double distance = fa.distance * std::pow(fb.distance / fa.distance, s);
  o.position = o.focal_point + m[2] * distance;
  o.view_up = m[1];
  o.parallel_scale = a.parallel_scale * std::pow(b.parallel_scale / a.parallel_scale, s);
  o.view_angle = a.view_angle + s * (b.view_angle - a.view_angle);
  return o;
}

double orbit_distance(const Orbit& a, const Orbit& b) {
  const CameraFrame fa = frame_of(a), fb = frame_of(b);
  const double cos_half = std::min(1.0, std::abs(glm::dot(fa.rotation, fb.rotation)));
  const double turn = 2 * std::acos(cos_half);
  const double size = std::max(fa.distance, fb.distance);
  return turn + log_ratio(fa.distance, fb.distance)
         + glm::length(b.focal_point - a.focal_point) / size
         + log_ratio(a.parallel_scale, b.parallel_scale)
         + std::abs(b.view_angle - a.view_angle) * std::numbers::pi / 180;
}

}  // namespace glint
