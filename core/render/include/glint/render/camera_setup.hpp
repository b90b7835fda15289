#pragma once
// Placing the VTK camera the way `glint render` and Studio describe a view: an orthographic
// direction towards the viewer, or a perspective eye (looking at a target, by default the
// model's centre). Orthographic views frame the whole model.

#include <optional>

#include <glm/vec3.hpp>

#include "glint/io/mesh_report.hpp"

class vtkRenderer;

namespace glint {

struct CameraSetup {
  bool perspective = false;
  glm::vec3 vector{0.f, 0.f, 1.f};  // direction towards the viewer, or the eye position
  std::optional<glm::vec3> target;  // perspective: where the camera looks
  std::optional<glm::vec3> up;      // screen up; default +y (+z for Z-up models: pass it)

  static CameraSetup orthographic(const glm::vec3& towards_viewer) {
    CameraSetup s;
    s.vector = towards_viewer;
    return s;
  }
};

void apply_camera(vtkRenderer* renderer, const CameraSetup& setup, const BoundingBox& box);

}  // namespace glint
