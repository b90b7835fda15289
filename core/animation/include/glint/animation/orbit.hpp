#pragma once
// Paths on the sphere: directions along great circles, cameras along orbits. A camera between two
// keys turns its whole frame (view direction and up together) by the shorter rotation from one
// key's frame to the other's, about the moving focal point, with its distance and its parallel
// scale changing geometrically: two keys at one distance from one focal point give an orbit,
// never a chord through the model.

#include <glm/vec3.hpp>

#include "glint/animation/track.hpp"

namespace glint {

// Angle between two unit vectors, accurate near 0 and π (atan2 of |a × b| and a · b).
double arc(const glm::dvec3& a, const glm::dvec3& b);

// Unit vector a fraction s along the shorter great circle from a to b (both unit); for opposite
// vectors, about a fixed axis perpendicular to a.
glm::dvec3 slerp(const glm::dvec3& a, const glm::dvec3& b, double s);

struct Orbit {
  glm::dvec3 position{0, 0, 3};
  glm::dvec3 focal_point{0.0};
  glm::dvec3 view_up{0, 1, 0};
  double parallel_scale = 1;  // half the visible height, orthographic
  double view_angle = 30;     // degrees, perspective

  bool operator==(const Orbit&) const = default;
};

Orbit interpolate_orbit(const Orbit& a, const Orbit& b, double s);
// How far apart two cameras are, for the progress along smooth keys: the rotation angle
// between their frames plus the relative changes of distance, focal point, scale and angle.
double orbit_distance(const Orbit& a, const Orbit& b);

Orbit evaluate_orbit(const Track<Orbit>& track, double frame, const Orbit& fallback);

}  // namespace glint
