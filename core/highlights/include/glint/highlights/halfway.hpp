#pragma once
// Blinn's halfway vector H = normalize(L + V) for a directional or point light and an
// orthographic or perspective viewer. (The seed paper writes (L + V)/2; only the direction
// matters, so Glint normalises.) This is the one CPU definition; the shaders mirror it.

#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "glint/mesh/array.hpp"

namespace glint {

struct Light {
  enum class Kind { Directional, Point };
  Kind kind = Kind::Directional;
  glm::vec3 vector{0.f, 0.f, 1.f};  // unit direction towards the light, or the light's position

  static Light directional(const glm::vec3& towards_light) {
    return {Kind::Directional, glm::normalize(towards_light)};
  }
  static Light point(const glm::vec3& position) { return {Kind::Point, position}; }
  bool operator==(const Light&) const = default;
  // Unit vector from p towards the light.
  glm::vec3 towards(const glm::vec3& p) const {
    return kind == Kind::Directional ? vector : glm::normalize(vector - p);
  }
};

struct Viewer {
  enum class Kind { Orthographic, Perspective };
  Kind kind = Kind::Orthographic;
  glm::vec3 vector{0.f, 0.f, 1.f};  // unit direction towards the viewer, or the eye position

  static Viewer orthographic(const glm::vec3& towards_viewer) {
    return {Kind::Orthographic, glm::normalize(towards_viewer)};
  }
  static Viewer perspective(const glm::vec3& eye) { return {Kind::Perspective, eye}; }
  bool operator==(const Viewer&) const = default;
  glm::vec3 towards(const glm::vec3& p) const {
    return kind == Kind::Orthographic ? vector : glm::normalize(vector - p);
  }
};

struct Illumination {
  Light light;
  Viewer viewer;

  bool operator==(const Illumination&) const = default;

  // True when H is the same at every point (directional light, orthographic viewer).
  bool uniform_halfway() const {
    return light.kind == Light::Kind::Directional && viewer.kind == Viewer::Kind::Orthographic;
  }
};

// Unit halfway vector at p; (0,0,0) where L = −V and H is undefined.
inline glm::vec3 halfway_vector(const Illumination& illumination, const glm::vec3& p) {
  const glm::vec3 sum = illumination.light.towards(p) + illumination.viewer.towards(p);
  const float length = glm::length(sum);
  return length > 1e-6f ? sum / length : glm::vec3(0.f);
}

void compute_halfway_vectors(const Illumination& illumination, const Array<glm::vec3>& positions,
                             Array<glm::vec3>& out);

}  // namespace glint
