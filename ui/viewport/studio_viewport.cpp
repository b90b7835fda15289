#include "viewport/studio_viewport.hpp"

#include <algorithm>
#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <glm/geometric.hpp>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "glint/io/document_check.hpp"
#include "glint/io/mesh_report.hpp"

#include "document/studio_document.hpp"
#include "viewport/tools/camera_drag.hpp"
#include "viewport/tools/light_drag.hpp"
#include "viewport/tools/projector_drag.hpp"
#include "viewport/tools/region_stroke.hpp"
#include "viewport/tools/texture_stroke.hpp"

namespace glint::ui {

QString tool_name(Tool tool) {
  switch (tool) {
    case Tool::Move:
      return QObject::tr("Move");
    case Tool::Rotate:
      return QObject::tr("Rotate");
    case Tool::Scale:
      return QObject::tr("Scale");
    case Tool::PickRegion:
      return QObject::tr("Pick Region");
    case Tool::PaintRegion:
      return QObject::tr("Paint Region");
    case Tool::PaintTexture:
      return QObject::tr("Paint Texture");
  }
  return {};
}

StudioViewport::StudioViewport(StudioDocument& document, BrushSettings& brush, QWidget* parent,
                               vtkCamera* camera)
    : VtkViewport(parent),
      document_(document),
      brush_(brush),
      scene_(std::make_unique<SceneController>(document)) {
  render_window()->AddRenderer(scene_->renderer().renderer());
  if (camera) scene_->renderer().renderer()->SetActiveCamera(camera);
  // A mid-grey gradient, as in Maya and Blender: dark outlines and light highlights both read.
  scene_->renderer().set_background({0.30f, 0.31f, 0.34f});
  renderer()->GradientBackgroundOn();
  renderer()->SetBackground2(0.50, 0.51, 0.55);
  region_ = std::make_unique<RegionOverlay>(renderer());
  overlay_ = new ViewportOverlay(this);
  overlay_->resize(size());
  connect(this, &VtkViewport::about_to_render, this, [this] {
    scene_->prepare_frame();
    update_region();  // a character's region follows its pose
  });
  connect(this, &VtkViewport::frame_rendered, this, [this] { after_frame(); });
  connect(scene_.get(), &SceneController::needs_render, this, [this] { update(); });
  connect(&document_, &StudioDocument::current_layer_changed, this, [this] {
    update_region();
    update();
  });
  connect(&document_, &StudioDocument::changed, this, &StudioViewport::update_region);
  connect(&document_, &StudioDocument::model_replaced, this, [this] { region_->forget(); });
  setMinimumSize(160, 120);
}

StudioViewport::~StudioViewport() {
  region_.reset();
}

vtkRenderer* StudioViewport::renderer() {
  return scene_->renderer().renderer();
}
vtkCamera* StudioViewport::camera() {
  return renderer()->GetActiveCamera();
}

void StudioViewport::set_tool(Tool tool) {
  tool_ = tool;
  const bool brush = tool == Tool::PaintRegion || tool == Tool::PaintTexture;
  setCursor(brush ? Qt::BlankCursor
                  : (tool == Tool::PickRegion ? Qt::PointingHandCursor : Qt::ArrowCursor));
  if (!brush) overlay_state_.brush.reset();
  update_region();
  update_overlay();
  update();
}

void StudioViewport::update_region() {
  const bool region_tool = tool_ == Tool::PaintRegion || tool_ == Tool::PickRegion;
  const HighlightLayer* l = document_.layer(document_.current_layer());
  region_->show(region_tool && l && document_.has_model() ? &document_.surface() : nullptr,
                l ? &l->region : nullptr);
}

void StudioViewport::set_gizmos_visible(bool visible) {
  gizmos_visible_ = visible;
  overlay_state_.show_light = visible;
  update_overlay();
}

void StudioViewport::set_caption(const QString& caption) {
  overlay_state_.caption = caption;
  overlay_->set_state(overlay_state_);
}

void StudioViewport::set_outline(const QImage& outline) {
  overlay_state_.outline = outline;
  overlay_->set_state(overlay_state_);
}

void StudioViewport::camera_moved() {
  update();
  Q_EMIT camera_changed();
}

void StudioViewport::frame_all() {
  if (!document_.has_model()) return;
  glint::frame_all(renderer(), document_.model().bounds);
  camera_moved();
}

void StudioViewport::standard_view(StandardView view) {
  if (!document_.has_model()) return;
  look_from(renderer(), view, document_.model().bounds, {0.f, 1.f, 0.f});
  camera_moved();
}

void StudioViewport::set_perspective(bool perspective) {
  glint::set_perspective(camera(), perspective);
  camera_moved();
}

void StudioViewport::resizeEvent(QResizeEvent* event) {
  VtkViewport::resizeEvent(event);
  overlay_->resize(size());
  overlay_state_.light.center = {float(width()) - 62.f, 62.f};
}

glm::vec2 StudioViewport::to_screen(const glm::vec3& world) const {
  auto* self = const_cast<StudioViewport*>(this);
  const glm::vec3 d = world_to_display(self->renderer(), world);
  const double ratio = pixel_ratio();
  const int device_height = render_window()->GetSize()[1];
  return {float(d.x / ratio), float((double(device_height) - double(d.y)) / ratio)};
}

Ray StudioViewport::cursor_ray(const QPointF& p) const {
  auto* self = const_cast<StudioViewport*>(this);
  const double ratio = pixel_ratio();
  const int device_height = render_window()->GetSize()[1];
  return display_ray(self->renderer(), p.x() * ratio, device_height - p.y() * ratio);
}

std::optional<SurfaceHit> StudioViewport::pick(const QPointF& p) const {
  if (!document_.has_model()) return std::nullopt;
  return pick_surface(document_.surface(), cursor_ray(p));
}

CameraAxes StudioViewport::camera_axes() const {
  auto* cam = const_cast<StudioViewport*>(this)->scene_->renderer().camera();
  double pos[3], focal[3], up[3];
  cam->GetPosition(pos);
  cam->GetFocalPoint(focal);
  cam->GetViewUp(up);
  CameraAxes a;
  a.back = glm::normalize(glm::vec3(pos[0] - focal[0], pos[1] - focal[1], pos[2] - focal[2]));
  a.up = glm::vec3(up[0], up[1], up[2]);
  a.right = glm::normalize(glm::cross(a.up, a.back));
  a.up = glm::cross(a.back, a.right);
  return a;
}

float StudioViewport::world_per_pixel(const glm::vec3& at) const {
  auto* cam = const_cast<StudioViewport*>(this)->scene_->renderer().camera();
  const float h = float(std::max(1, height()));
  if (cam->GetParallelProjection()) return float(2.0 * cam->GetParallelScale()) / h;
  double pos[3];
  cam->GetPosition(pos);
  const float distance = glm::length(at - glm::vec3(pos[0], pos[1], pos[2]));
  return 2.f * distance * float(std::tan(cam->GetViewAngle() * M_PI / 360.0)) / h;
}

bool StudioViewport::current_projected_layer(const SolvedLayer** solved) const {
  const HighlightLayer* l = document_.layer(document_.current_layer());
  if (!l || l->method != HighlightMethod::ProjectedTexture) return false;
  const SolvedLayer* s = scene_->solved_layer(document_.current_layer());
  if (!s || !s->found) return false;
  if (solved) *solved = s;
  return true;
}

void StudioViewport::after_frame() {
  update_overlay();
}

void StudioViewport::update_overlay() {
  overlay_state_.projector.reset();
  const SolvedLayer* solved = nullptr;
  const bool show_projector =
      gizmos_visible_ && tool_ != Tool::PaintRegion && tool_ != Tool::PickRegion;
  if (show_projector && document_.has_model() && current_projected_layer(&solved))
    overlay_state_.projector =
        make_projector_gizmo(solved->frame, [this](const glm::vec3& p) { return to_screen(p); });
  if (document_.has_model()) {
    overlay_state_.light_dot =
        light_dot(overlay_state_.light, camera_axes(), document_.shown().light.vector,
                  &overlay_state_.light_in_front);
  }
  overlay_state_.show_light = gizmos_visible_ && document_.has_model();
  overlay_->set_state(overlay_state_);
}

void StudioViewport::leaveEvent(QEvent* event) {
  VtkViewport::leaveEvent(event);
  overlay_state_.brush.reset();
  if (!interaction_) overlay_state_.hot = GizmoPart::None;
  overlay_->set_state(overlay_state_);
}

void StudioViewport::mousePressEvent(QMouseEvent* event) {
  if (interaction_ || !document_.has_model()) return;
  setFocus(Qt::MouseFocusReason);  // Esc reaches the view while it drags
  interaction_ = start_interaction(event->position(), event->button(), event->modifiers());
  if (interaction_) {
    interaction_->overlay(overlay_state_);
    overlay_->set_state(overlay_state_);
  }
}

std::unique_ptr<Interaction> StudioViewport::start_interaction(const QPointF& p,
                                                               Qt::MouseButton button,
                                                               Qt::KeyboardModifiers mods) {
  using Camera = CameraDrag::Kind;
  using Kind = ProjectorDrag::Kind;
  const glm::vec2 q(p.x(), p.y());
  if (button == Qt::MiddleButton)
    return std::make_unique<CameraDrag>(*this,
                                        (mods & (Qt::ShiftModifier | Qt::AltModifier)) ? Camera::Pan
                                        : (mods & Qt::ControlModifier) ? Camera::Zoom
                                                                       : Camera::Orbit,
                                        p);
  if (button == Qt::RightButton) return std::make_unique<CameraDrag>(*this, Camera::Zoom, p);
  if (button != Qt::LeftButton) return nullptr;
  if (mods & Qt::AltModifier) return std::make_unique<CameraDrag>(*this, Camera::Orbit, p);
  if (overlay_state_.show_light && over_gizmo(overlay_state_.light, q))
    return std::make_unique<LightDrag>(*this, p, mods);
  switch (tool_) {
    case Tool::PickRegion:
      pick_region_at(p);
      return nullptr;
    case Tool::PaintRegion:
      if (pick(p)) return std::make_unique<RegionStroke>(*this, p, mods);
      break;
    case Tool::PaintTexture:
      if (pick(p) && current_projected_layer(nullptr))
        return std::make_unique<TextureStroke>(*this, p);
      break;
    default: {
      const GizmoPart part =
          overlay_state_.projector ? hit_test(*overlay_state_.projector, q) : GizmoPart::None;
      switch (part) {
        case GizmoPart::Body:
          return std::make_unique<ProjectorDrag>(
              *this,
              (mods & Qt::ControlModifier) || tool_ == Tool::Rotate ? Kind::Rotate
              : tool_ == Tool::Scale                                ? Kind::ScaleUniform
                                                                    : Kind::Translate,
              part, p);
        case GizmoPart::Ring:
          return std::make_unique<ProjectorDrag>(*this, Kind::Rotate, part, p);
        case GizmoPart::ScaleU:
          return std::make_unique<ProjectorDrag>(*this, Kind::ScaleU, part, p);
        case GizmoPart::ScaleV:
          return std::make_unique<ProjectorDrag>(*this, Kind::ScaleV, part, p);
        case GizmoPart::ScaleUniform:
          return std::make_unique<ProjectorDrag>(*this, Kind::ScaleUniform, part, p);
        case GizmoPart::None:
          break;
      }
    }
  }
  return std::make_unique<CameraDrag>(*this, Camera::Orbit, p);
}

void StudioViewport::pick_region_at(const QPointF& p) {
  const std::optional<SurfaceHit> hit = pick(p);
  const int layer = document_.current_layer();
  if (!hit || !document_.layer(layer)) {
    Q_EMIT status_message(hit ? tr("Add a layer first") : tr("Nothing under the cursor"));
    return;
  }
  const SceneContents& scene = document_.model().scene;
  if (hit->face < scene.face_part.size() && scene.face_part[hit->face] < scene.parts.size()) {
    // A character's part by its material: "the sword's material", as artists name it.
    const std::string& name = scene.parts[scene.face_part[hit->face]].material;
    document_.edit_layer(layer, tr("Set Region to Part"), [&](HighlightLayer& l) {
      l.region = part_region(scene, name);
      l.anchor = SurfacePoint{hit->face, hit->alpha, hit->beta};
    });
    Q_EMIT status_message(tr("Region: part '%1' (%n face(s))", nullptr,
                             int(document_.layer(layer)->region.faces.size()))
                              .arg(QString::fromStdString(name)));
    return;
  }
  const Index component = document_.surface().topology().face_component[hit->face];
  document_.edit_layer(layer, tr("Set Region to Part"), [&](HighlightLayer& l) {
    l.region = LayerRegion{};
    l.region.kind = LayerRegion::Kind::Component;
    l.region.component = component;
    l.anchor = SurfacePoint{hit->face, hit->alpha, hit->beta};  // the maximum nearest the click
  });
  Q_EMIT status_message(tr("Region: part %1 of %2")
                            .arg(component + 1)
                            .arg(document_.surface().topology().component_count));
}

void StudioViewport::end_interaction(bool cancelled) {
  if (!interaction_) return;
  std::unique_ptr<Interaction> done = std::move(interaction_);
  if (cancelled) {
    done->cancel();
    Q_EMIT status_message(tr("%1 cancelled").arg(done->name()));
  } else {
    done->release();
  }
  done.reset();
  overlay_state_.light_hot = false;
  overlay_state_.hot = GizmoPart::None;
  update_overlay();
}

void StudioViewport::cancel_interaction() {
  end_interaction(true);
}

void StudioViewport::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p = event->position();
  const glm::vec2 q(p.x(), p.y());
  const bool brush_tool = tool_ == Tool::PaintRegion || tool_ == Tool::PaintTexture;
  if (brush_tool) {
    overlay_state_.brush = q;
    overlay_state_.brush_radius = brush_.radius;
    overlay_state_.brush_erase =
        tool_ == Tool::PaintRegion && (brush_.erase || (event->modifiers() & Qt::ControlModifier));
  }
  if (interaction_) {
    if (brush_tool) overlay_->set_state(overlay_state_);
    interaction_->move(p, event->modifiers());
    return;
  }
  GizmoPart hot =
      overlay_state_.projector ? hit_test(*overlay_state_.projector, q) : GizmoPart::None;
  if (brush_tool) hot = GizmoPart::None;
  const bool light_hot = overlay_state_.show_light && over_gizmo(overlay_state_.light, q);
  if (hot != overlay_state_.hot || light_hot != overlay_state_.light_hot || brush_tool) {
    overlay_state_.hot = hot;
    overlay_state_.light_hot = light_hot;
    overlay_->set_state(overlay_state_);
  }
  if (!brush_tool && tool_ != Tool::PickRegion)
    setCursor(hot == GizmoPart::Body   ? Qt::SizeAllCursor
              : hot == GizmoPart::None ? Qt::ArrowCursor
                                       : Qt::CrossCursor);
}

void StudioViewport::mouseReleaseEvent(QMouseEvent*) {
  end_interaction(false);
}

bool StudioViewport::event(QEvent* event) {
  // While a drag runs, Esc is the view's (it cancels the drag), not a window shortcut's.
  if (event->type() == QEvent::ShortcutOverride && interaction_
      && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    event->accept();
    return true;
  }
  return VtkViewport::event(event);
}

void StudioViewport::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && interaction_) {
    cancel_interaction();
    return;
  }
  VtkViewport::keyPressEvent(event);
}

void StudioViewport::refresh_brush() {
  overlay_state_.brush_radius = brush_.radius;
  overlay_->set_state(overlay_state_);
}

void StudioViewport::wheelEvent(QWheelEvent* event) {
  const QPoint angle = event->angleDelta();
  const int steps = angle.y() != 0 ? angle.y() : angle.x();  // Alt turns the wheel sideways on X11
  if (steps == 0) return;
  const double notches = steps / 120.0;
  const Qt::KeyboardModifiers mods = event->modifiers();
  if (brush_.radius > 0 && (tool_ == Tool::PaintRegion || tool_ == Tool::PaintTexture)
      && (mods & Qt::ControlModifier)) {
    brush_.radius = std::clamp(float(brush_.radius * std::pow(1.15, notches)), 2.f, 400.f);
    overlay_state_.brush_radius = brush_.radius;
    Q_EMIT brush_changed();
    overlay_->set_state(overlay_state_);
    return;
  }
  const bool scale_both = mods & Qt::ShiftModifier, scale_u = mods & Qt::ControlModifier,
             scale_v = mods & Qt::AltModifier;
  if ((scale_both || scale_u || scale_v) && current_projected_layer(nullptr)) {
    const float factor = float(std::pow(1.1, notches));
    const int layer = document_.current_layer();
    document_.edit_layer(layer, tr("Scale Highlight"), [&](HighlightLayer& l) {
      if (scale_both || scale_u)
        l.offsets.scale_u = std::clamp(l.offsets.scale_u * factor, 0.05f, 20.f);
      if (scale_both || scale_v)
        l.offsets.scale_v = std::clamp(l.offsets.scale_v * factor, 0.05f, 20.f);
    });
    return;
  }
  zoom_camera(camera(), std::pow(1.1, notches));
  camera_moved();
}

}  // namespace glint::ui
