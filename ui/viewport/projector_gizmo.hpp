#pragma once
// The on-screen handles of a projected-texture highlight: its footprint (the projector's
// right/up rectangle at the maximum, drawn as the projector sees the surface), one scale handle
// per axis and a corner handle for both, and a ring around it for rotation about the look axis.
// Screen coordinates are the widget's logical pixels, y down. Qt-free geometry and hit tests.

#include <array>
#include <functional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/highlights/projector.hpp"

namespace glint::ui {

enum class GizmoPart { None, Body, ScaleU, ScaleV, ScaleUniform, Ring };

struct ProjectorGizmo {
  bool valid = false;
  glm::vec2 center{0.f};
  std::array<glm::vec2, 4> corners{};  // (−,−), (+,−), (+,+), (−,+) along right, up
  glm::vec2 handle_u{0.f}, handle_v{0.f}, handle_uniform{0.f};
  float ring_radius = 0.f;
  // +1 when right→up turns counter-clockwise on screen (the projector looks roughly the way
  // the camera does), −1 when it turns clockwise.
  float orientation = 1.f;
};

// `to_screen` maps a world point to logical widget pixels (y down).
ProjectorGizmo make_projector_gizmo(const ProjectorFrame& frame,
                                    const std::function<glm::vec2(const glm::vec3&)>& to_screen);

// Handles first, then the ring, then the body; `tolerance` in pixels.
GizmoPart hit_test(const ProjectorGizmo& gizmo, const glm::vec2& p, float tolerance = 7.f);

// Counter-clockwise angle (radians, screen y down turned to y up) of p about c.
float screen_angle(const glm::vec2& c, const glm::vec2& p);

}  // namespace glint::ui
