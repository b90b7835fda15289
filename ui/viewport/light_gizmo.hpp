#pragma once
// The key light's direction gizmo: a small disc in a corner of the viewport that stands for the
// hemisphere facing the camera. The light is a point on it (filled when in front of the model,
// hollow behind); dragging moves it like an arc-ball, absolutely, so the dot stays under the
// cursor. Qt-free: camera axes in, world direction out.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint::ui {

struct CameraAxes {
  glm::vec3 right{1.f, 0.f, 0.f};
  glm::vec3 up{0.f, 1.f, 0.f};
  glm::vec3 back{0.f, 0.f, 1.f};  // towards the viewer
};

struct LightGizmo {
  glm::vec2 center{0.f};  // logical pixels, y down
  float radius = 44.f;
};

// Where the direction towards the light shows on the disc, and whether it faces the viewer.
glm::vec2 light_dot(const LightGizmo& gizmo, const CameraAxes& axes, const glm::vec3& towards_light,
                    bool* in_front = nullptr);
// The direction towards the light for a cursor at p: on the front hemisphere inside the disc,
// on the rim outside it; `behind` mirrors it to the back hemisphere.
glm::vec3 light_from_cursor(const LightGizmo& gizmo, const CameraAxes& axes, const glm::vec2& p,
                            bool behind = false);
bool over_gizmo(const LightGizmo& gizmo, const glm::vec2& p);

}  // namespace glint::ui
