#include "glint/render/camera_navigation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace glint {

namespace {

glm::dvec3 get(const double* v) {
  return {v[0], v[1], v[2]};
}

struct Pose {
  glm::dvec3 position, focal, up;
};

Pose pose_of(vtkCamera* camera) {
  return {get(camera->GetPosition()), get(camera->GetFocalPoint()), get(camera->GetViewUp())};
}

void set_pose(vtkCamera* camera, const Pose& p) {
  camera->SetFocalPoint(p.focal.x, p.focal.y, p.focal.z);
  camera->SetPosition(p.position.x, p.position.y, p.position.z);
  camera->SetViewUp(p.up.x, p.up.y, p.up.z);
  camera->OrthogonalizeViewUp();
}

constexpr double kDegrees = std::numbers::pi / 180.0;

}  // namespace

void orbit_camera(vtkCamera* camera, double azimuth, double elevation,
                  const glm::vec3& world_up_f) {
  Pose p = pose_of(camera);
  const glm::dvec3 world_up = glm::normalize(glm::dvec3(world_up_f));
  glm::dvec3 offset = p.position - p.focal;
  const double distance = glm::length(offset);
  if (!(distance > 0)) return;
  // Azimuth about the world up axis.
  const glm::dquat turn = glm::angleAxis(-azimuth * kDegrees, world_up);
  offset = turn * offset;
  glm::dvec3 up = turn * p.up;
  // Elevation about the camera's right axis, clamped short of the poles.
  const glm::dvec3 dir = offset / distance;  // from focal point to eye
  glm::dvec3 right = glm::cross(up, dir);
  if (glm::length(right) < 1e-9) right = glm::cross(world_up, dir);
  right = glm::normalize(right);
  const double current = std::asin(std::clamp(glm::dot(dir, world_up), -1.0, 1.0));
  const double limit = (90.0 - 1.0) * kDegrees;
  const double target = std::clamp(current + elevation * kDegrees, -limit, limit);
  const glm::dquat tilt = glm::angleAxis(-(target - current), right);
  offset = tilt * offset;
  // Up stays in the plane of world up and the view direction, on world up's side: no roll.
  const glm::dvec3 d = glm::normalize(offset);
  up = glm::normalize(world_up - glm::dot(world_up, d) * d);
  p.position = p.focal + offset;
  p.up = up;
  set_pose(camera, p);
}

void pan_camera(vtkCamera* camera, double dx, double dy, int height) {
  if (height <= 0) return;
  Pose p = pose_of(camera);
  const glm::dvec3 dir = glm::normalize(p.focal - p.position);
  const glm::dvec3 up = glm::normalize(p.up - glm::dot(p.up, dir) * dir);
  const glm::dvec3 right = glm::cross(dir, up);
  const double visible_height = camera->GetParallelProjection()
                                    ? 2.0 * camera->GetParallelScale()
                                    : 2.0 * glm::length(p.focal - p.position)
                                          * std::tan(0.5 * camera->GetViewAngle() * kDegrees);
  const double world_per_pixel = visible_height / height;
  const glm::dvec3 shift = -(dx * right + dy * up) * world_per_pixel;
  p.position += shift;
  p.focal += shift;
  set_pose(camera, p);
}

void zoom_camera(vtkCamera* camera, double factor) {
  if (!(factor > 0)) return;
  if (camera->GetParallelProjection())
    camera->SetParallelScale(camera->GetParallelScale() / factor);
  else
    camera->Dolly(factor);
}

void frame_all(vtkRenderer* renderer, const BoundingBox& box) {
  const double bounds[6] = {box.min.x, box.max.x, box.min.y, box.max.y, box.min.z, box.max.z};
  renderer->ResetCamera(bounds);
  renderer->ResetCameraClippingRange(bounds);
}

void look_from(vtkRenderer* renderer, StandardView view, const BoundingBox& box,
               const glm::vec3& world_up_f) {
  // Front looks along −Z at a Y-up model (the viewer sits on +Z); the others follow from it.
  const glm::dvec3 up = glm::normalize(glm::dvec3(world_up_f));
  glm::dvec3 front = std::abs(up.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, -1, 0);
  front = glm::normalize(front - glm::dot(front, up) * up);
  const glm::dvec3 right = glm::cross(up, front);
  glm::dvec3 towards = front, screen_up = up;
  switch (view) {
    case StandardView::Front:
      break;
    case StandardView::Back:
      towards = -front;
      break;
    case StandardView::Right:
      towards = right;
      break;
    case StandardView::Left:
      towards = -right;
      break;
    case StandardView::Top:
      towards = up;
      screen_up = -front;
      break;
    case StandardView::Bottom:
      towards = -up;
      screen_up = front;
      break;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  const glm::dvec3 focal = 0.5 * (glm::dvec3(box.min) + glm::dvec3(box.max));
  const glm::dvec3 eye = focal + towards * std::max(1e-6, double(box.diagonal()));
  set_pose(camera, {eye, focal, screen_up});
  frame_all(renderer, box);
}

void set_perspective(vtkCamera* camera, bool perspective) {
  if (bool(camera->GetParallelProjection()) != perspective) return;
  const double distance = camera->GetDistance();
  const double half_angle = 0.5 * camera->GetViewAngle() * kDegrees;
  if (perspective) {
    // The parallel scale becomes the half height seen at the focal distance.
    const double wanted = camera->GetParallelScale() / std::tan(half_angle);
    camera->ParallelProjectionOff();
    camera->Dolly(distance / wanted);
  } else {
    camera->SetParallelScale(distance * std::tan(half_angle));
    camera->ParallelProjectionOn();
  }
}

CameraState camera_state(vtkCamera* camera) {
  CameraState s;
  s.perspective = !camera->GetParallelProjection();
  s.position = glm::vec3(get(camera->GetPosition()));
  s.focal_point = glm::vec3(get(camera->GetFocalPoint()));
  s.view_up = glm::vec3(get(camera->GetViewUp()));
  s.parallel_scale = camera->GetParallelScale();
  s.view_angle = camera->GetViewAngle();
  return s;
}

void apply_camera_state(vtkCamera* camera, const CameraState& s) {
  camera->SetParallelProjection(!s.perspective);
  set_pose(camera, {glm::dvec3(s.position), glm::dvec3(s.focal_point), glm::dvec3(s.view_up)});
  camera->SetParallelScale(s.parallel_scale);
  camera->SetViewAngle(s.view_angle);
}

Ray display_ray(vtkRenderer* renderer, double x, double y) {
  double near_point[4], far_point[4];
  renderer->SetDisplayPoint(x, y, 0.0);
  renderer->DisplayToWorld();
  renderer->GetWorldPoint(near_point);
  renderer->SetDisplayPoint(x, y, 1.0);
  renderer->DisplayToWorld();
  renderer->GetWorldPoint(far_point);
  glm::dvec3 a(near_point[0], near_point[1], near_point[2]),
      b(far_point[0], far_point[1], far_point[2]);
  if (near_point[3] != 0) a /= near_point[3];
  if (far_point[3] != 0) b /= far_point[3];
  return {glm::vec3(a), glm::vec3(b - a)};
}

glm::vec3 world_to_display(vtkRenderer* renderer, const glm::vec3& p) {
  renderer->SetWorldPoint(p.x, p.y, p.z, 1.0);
  renderer->WorldToDisplay();
  double d[3];
  renderer->GetDisplayPoint(d);
  return {float(d[0]), float(d[1]), float(d[2])};
}

}  // namespace glint
