#include "viewport/light_gizmo.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace glint::ui {

glm::vec2 light_dot(const LightGizmo& g, const CameraAxes& a, const glm::vec3& towards_light,
                    bool* in_front) {
  const glm::vec3 l = glm::normalize(towards_light);
  if (in_front) *in_front = glm::dot(l, a.back) >= 0.f;
  return g.center + g.radius * glm::vec2(glm::dot(l, a.right), -glm::dot(l, a.up));
}

glm::vec3 light_from_cursor(const LightGizmo& g, const CameraAxes& a, const glm::vec2& p,
                            bool behind) {
  glm::vec2 q = (p - g.center) / g.radius;
  q.y = -q.y;
  const float r2 = glm::dot(q, q);
  if (r2 > 1.f) q /= std::sqrt(r2);
  const float z = std::sqrt(std::max(0.f, 1.f - glm::dot(q, q))) * (behind ? -1.f : 1.f);
  return glm::normalize(q.x * a.right + q.y * a.up + z * a.back);
}

bool over_gizmo(const LightGizmo& g, const glm::vec2& p) {
  return glm::length(p - g.center) <= g.radius + 6.f;
}

}  // namespace glint::ui
