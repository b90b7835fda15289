#include "viewport/projector_gizmo.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glint::ui {

namespace {

float cross2(const glm::vec2& a, const glm::vec2& b) {
  return a.x * b.y - a.y * b.x;
}

bool inside_quad(const std::array<glm::vec2, 4>& q, const glm::vec2& p) {
  float sign = 0.f;
  for (int i = 0; i < 4; ++i) {
    const float c = cross2(q[(i + 1) % 4] - q[i], p - q[i]);
    if (c == 0.f) continue;
    if (sign == 0.f)
      sign = c;
    else if ((c > 0.f) != (sign > 0.f))
      return false;
  }
  return true;
}

}  // namespace

ProjectorGizmo make_projector_gizmo(const ProjectorFrame& f,
                                    const std::function<glm::vec2(const glm::vec3&)>& to_screen) {
  ProjectorGizmo g;
  const glm::vec3 hu = 0.5f * f.size.x * f.right, hv = 0.5f * f.size.y * f.up;
  g.center = to_screen(f.center);
  g.corners = {to_screen(f.center - hu - hv), to_screen(f.center + hu - hv),
               to_screen(f.center + hu + hv), to_screen(f.center - hu + hv)};
  g.handle_u = to_screen(f.center + hu);
  g.handle_v = to_screen(f.center + hv);
  g.handle_uniform = g.corners[2];
  float reach = 0.f;
  for (const glm::vec2& c : g.corners)
    reach = std::max(reach, glm::length(c - g.center));
  g.ring_radius = std::max(28.f, 1.2f * reach);
  // Screen y points down: a counter-clockwise turn has a negative cross product there.
  g.orientation = cross2(g.handle_u - g.center, g.handle_v - g.center) <= 0.f ? 1.f : -1.f;
  g.valid = std::isfinite(g.center.x) && std::isfinite(g.center.y) && std::isfinite(reach);
  return g;
}

GizmoPart hit_test(const ProjectorGizmo& g, const glm::vec2& p, float tolerance) {
  if (!g.valid) return GizmoPart::None;
  const auto near = [&](const glm::vec2& h) { return glm::length(p - h) <= tolerance; };
  if (near(g.handle_uniform)) return GizmoPart::ScaleUniform;
  if (near(g.handle_u)) return GizmoPart::ScaleU;
  if (near(g.handle_v)) return GizmoPart::ScaleV;
  if (std::abs(glm::length(p - g.center) - g.ring_radius) <= tolerance) return GizmoPart::Ring;
  if (inside_quad(g.corners, p) || glm::length(p - g.center) <= tolerance * 2.f)
    return GizmoPart::Body;
  return GizmoPart::None;
}

float screen_angle(const glm::vec2& c, const glm::vec2& p) {
  return std::atan2(-(p.y - c.y), p.x - c.x);
}

}  // namespace glint::ui
