#pragma once
// Viewport navigation on a vtkCamera, the way Blender and Maya artists expect it: turntable
// orbit about the focal point around the model's up axis (never rolling, never flipping over the
// pole), pan in the view plane at the speed that keeps the point under the cursor under the
// cursor, zoom, frame-all and the six standard views. Also the cursor ray and the projection
// of world points to the display, both in VTK's display convention (pixels, y up).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/highlights/highlight_document.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/surface_pick.hpp"

class vtkCamera;
class vtkRenderer;

namespace glint {

enum class StandardView { Front, Back, Left, Right, Top, Bottom };

// Turntable orbit: `azimuth` degrees about `world_up` through the focal point, then `elevation`
// degrees about the camera's right axis, stopped 1° short of looking along `world_up`.
void orbit_camera(vtkCamera* camera, double azimuth, double elevation, const glm::vec3& world_up);
// Moves camera and focal point so that the view slides by (dx, dy) pixels of a viewport
// `height` pixels tall (content follows the cursor).
void pan_camera(vtkCamera* camera, double dx, double dy, int height);
// factor > 1 brings the model closer (orthographic: smaller parallel scale; perspective: dolly).
void zoom_camera(vtkCamera* camera, double factor);
// Keeps the view direction and frames the whole box.
void frame_all(vtkRenderer* renderer, const BoundingBox& box);
void look_from(vtkRenderer* renderer, StandardView view, const BoundingBox& box,
               const glm::vec3& world_up);
// Switches projection keeping what is seen at the focal point the same size.
void set_perspective(vtkCamera* camera, bool perspective);

CameraState camera_state(vtkCamera* camera);
void apply_camera_state(vtkCamera* camera, const CameraState& state);

// The ray through display point (x, y), from the near plane towards the far plane.
Ray display_ray(vtkRenderer* renderer, double x, double y);
// Display coordinates (pixels, y up) and depth in [0, 1] of a world point.
glm::vec3 world_to_display(vtkRenderer* renderer, const glm::vec3& p);

}  // namespace glint
