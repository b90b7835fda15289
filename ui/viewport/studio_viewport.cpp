#include "viewport/studio_viewport.hpp"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QWheelEvent>
#include <glm/geometric.hpp>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "glint/geometry/mesh_report.hpp"

#include "document/studio_document.hpp"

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
  connect(this, &VtkViewport::about_to_render, this, [this] { scene_->prepare_frame(); });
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
  if (drag_ == Drag::None) overlay_state_.hot = GizmoPart::None;
  overlay_->set_state(overlay_state_);
}

void StudioViewport::mousePressEvent(QMouseEvent* event) {
  const QPointF p = event->position();
  press_pos_ = last_pos_ = p;
  if (drag_ != Drag::None || !document_.has_model()) return;
  const Qt::KeyboardModifiers mods = event->modifiers();
  const bool alt = mods & Qt::AltModifier;
  const glm::vec2 q(p.x(), p.y());

  if (event->button() == Qt::MiddleButton) {
    drag_ = (mods & (Qt::ShiftModifier | Qt::AltModifier)) ? Drag::Pan
            : (mods & Qt::ControlModifier)                 ? Drag::Zoom
                                                           : Drag::Orbit;
    return;
  }
  if (event->button() == Qt::RightButton) {
    drag_ = Drag::Zoom;
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  if (alt) {
    drag_ = Drag::Orbit;
    return;
  }
  if (overlay_state_.show_light && over_gizmo(overlay_state_.light, q)) {
    start_edit_drag(Drag::Light, p);
    continue_edit_drag(p, mods);
    return;
  }
  switch (tool_) {
    case Tool::PickRegion:
      pick_region_at(p);
      return;
    case Tool::PaintRegion:
      if (pick(p)) {
        start_edit_drag(Drag::PaintRegion, p);
        paint_region_at(p, brush_.erase || (mods & Qt::ControlModifier));
        return;
      }
      break;
    case Tool::PaintTexture:
      if (pick(p) && current_projected_layer(nullptr)) {
        start_edit_drag(Drag::PaintTexture, p);
        paint_texture_at(p);
        return;
      }
      break;
    default: {
      const GizmoPart part =
          overlay_state_.projector ? hit_test(*overlay_state_.projector, q) : GizmoPart::None;
      Drag drag = Drag::None;
      switch (part) {
        case GizmoPart::Body:
          drag = (mods & Qt::ControlModifier) || tool_ == Tool::Rotate ? Drag::Rotate
                 : tool_ == Tool::Scale                                ? Drag::ScaleUniform
                                                                       : Drag::Translate;
          break;
        case GizmoPart::Ring:
          drag = Drag::Rotate;
          break;
        case GizmoPart::ScaleU:
          drag = Drag::ScaleU;
          break;
        case GizmoPart::ScaleV:
          drag = Drag::ScaleV;
          break;
        case GizmoPart::ScaleUniform:
          drag = Drag::ScaleUniform;
          break;
        case GizmoPart::None:
          break;
      }
      if (drag != Drag::None) {
        overlay_state_.hot = part;
        start_edit_drag(drag, p);
        return;
      }
    }
  }
  drag_ = Drag::Orbit;
}

void StudioViewport::start_edit_drag(Drag drag, const QPointF& p) {
  drag_ = drag;
  drag_layer_ = document_.current_layer();
  document_.begin_interaction();
  const SolvedLayer* solved = nullptr;
  if (current_projected_layer(&solved)) {
    drag_automatic_ = solved->automatic;
    drag_frame_ = solved->frame;
    drag_offsets_ = document_.layer(drag_layer_)->offsets;
    const std::optional<SurfaceHit> hit = pick(p);
    const Ray ray = cursor_ray(p);
    const float denom = glm::dot(ray.direction, drag_frame_.look);
    drag_point_ =
        hit ? hit->position
            : (std::abs(denom) > 1e-8f
                   ? ray.origin
                         + ray.direction
                               * (glm::dot(drag_frame_.center - ray.origin, drag_frame_.look)
                                  / denom)
                   : drag_frame_.center);
    const ProjectorGizmo& g =
        overlay_state_.projector ? *overlay_state_.projector : ProjectorGizmo{};
    drag_angle_ = screen_angle(g.center, {float(p.x()), float(p.y())});
  }
  if (drag == Drag::PaintRegion) stroke_faces_.clear();
}

void StudioViewport::continue_edit_drag(const QPointF& p, Qt::KeyboardModifiers mods) {
  const glm::vec2 q(p.x(), p.y());
  const int layer = drag_layer_;
  switch (drag_) {
    case Drag::Light: {
      const glm::vec3 l =
          light_from_cursor(overlay_state_.light, camera_axes(), q, mods & Qt::ControlModifier);
      document_.edit(tr("Move Light"), [&](HighlightDocument& d) { d.light.vector = l; });
      overlay_state_.light_hot = true;
      return;
    }
    case Drag::Translate: {
      // Where the cursor's ray meets the surface (or, off the model, the projector's plane).
      glm::vec3 target;
      if (const std::optional<SurfaceHit> hit = pick(p)) {
        target = hit->position;
      } else {
        const Ray ray = cursor_ray(p);
        const float denom = glm::dot(ray.direction, drag_frame_.look);
        if (std::abs(denom) < 1e-8f) return;
        target =
            ray.origin
            + ray.direction * (glm::dot(drag_frame_.center - ray.origin, drag_frame_.look) / denom);
      }
      const glm::vec3 delta = target - drag_point_;
      ProjectorOffsets o = drag_offsets_;
      o.translate_u += glm::dot(delta, drag_automatic_.right) / drag_automatic_.size.x;
      o.translate_v += glm::dot(delta, drag_automatic_.up) / drag_automatic_.size.y;
      document_.edit_layer(layer, tr("Move Highlight"), [&](HighlightLayer& l) {
        l.offsets.translate_u = o.translate_u;
        l.offsets.translate_v = o.translate_v;
      });
      return;
    }
    case Drag::Rotate: {
      if (!overlay_state_.projector) return;
      const ProjectorGizmo& g = *overlay_state_.projector;
      float turn = screen_angle(g.center, q) - drag_angle_;
      turn = std::remainder(turn, 2.f * float(M_PI));
      float rotation = drag_offsets_.rotation + g.orientation * turn;
      if (mods & Qt::ShiftModifier) {  // 15° steps
        const float step = float(M_PI) / 12.f;
        rotation = std::round(rotation / step) * step;
      }
      rotation = std::remainder(rotation, 2.f * float(M_PI));
      document_.edit_layer(layer, tr("Rotate Highlight"),
                           [&](HighlightLayer& l) { l.offsets.rotation = rotation; });
      return;
    }
    case Drag::ScaleU:
    case Drag::ScaleV:
    case Drag::ScaleUniform: {
      // The same handles as at the press: measure along the axis as it was drawn then.
      const ProjectorGizmo g =
          make_projector_gizmo(drag_frame_, [this](const glm::vec3& w) { return to_screen(w); });
      const glm::vec2 p0(press_pos_.x(), press_pos_.y());
      const auto ratio_along = [&](const glm::vec2& handle) {
        const glm::vec2 axis = handle - g.center;
        const float len2 = glm::dot(axis, axis);
        if (len2 < 1e-6f) return 1.f;
        const float now = glm::dot(q - g.center, axis) / len2;
        const float then = glm::dot(p0 - g.center, axis) / len2;
        return std::abs(then) < 1e-4f ? 1.f : now / then;
      };
      ProjectorOffsets o = drag_offsets_;
      const float lo = 0.05f, hi = 20.f;
      if (drag_ == Drag::ScaleU)
        o.scale_u = std::clamp(o.scale_u * ratio_along(g.handle_u), lo, hi);
      if (drag_ == Drag::ScaleV)
        o.scale_v = std::clamp(o.scale_v * ratio_along(g.handle_v), lo, hi);
      if (drag_ == Drag::ScaleUniform) {
        const float then = glm::length(p0 - g.center), now = glm::length(q - g.center);
        const float r = then < 1.f ? 1.f : now / then;
        o.scale_u = std::clamp(o.scale_u * r, lo, hi);
        o.scale_v = std::clamp(o.scale_v * r, lo, hi);
      }
      document_.edit_layer(layer, tr("Scale Highlight"), [&](HighlightLayer& l) {
        l.offsets.scale_u = o.scale_u;
        l.offsets.scale_v = o.scale_v;
      });
      return;
    }
    case Drag::PaintRegion:
      paint_region_at(p, brush_.erase || (mods & Qt::ControlModifier));
      return;
    case Drag::PaintTexture:
      paint_texture_at(p);
      return;
    default:
      return;
  }
}

void StudioViewport::pick_region_at(const QPointF& p) {
  const std::optional<SurfaceHit> hit = pick(p);
  const int layer = document_.current_layer();
  if (!hit || !document_.layer(layer)) {
    Q_EMIT status_message(hit ? tr("Add a layer first") : tr("Nothing under the cursor"));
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

void StudioViewport::paint_region_at(const QPointF& p, bool erase) {
  const std::optional<SurfaceHit> hit = pick(p);
  if (!hit || !document_.layer(drag_layer_)) return;
  const float radius = brush_.radius * world_per_pixel(hit->position);
  const std::vector<Index> faces =
      faces_under_brush(document_.surface(), hit->face, hit->position, radius);
  document_.edit_layer(
      drag_layer_, erase ? tr("Erase Region") : tr("Paint Region"), [&](HighlightLayer& l) {
        std::vector<std::uint32_t> current = l.region.kind == LayerRegion::Kind::Faces
                                                 ? l.region.faces
                                                 : std::vector<std::uint32_t>{};
        std::vector<std::uint32_t> out;
        if (erase)
          std::set_difference(current.begin(), current.end(), faces.begin(), faces.end(),
                              std::back_inserter(out));
        else
          std::set_union(current.begin(), current.end(), faces.begin(), faces.end(),
                         std::back_inserter(out));
        l.region = LayerRegion{};
        if (!out.empty()) {
          l.region.kind = LayerRegion::Kind::Faces;
          l.region.faces = std::move(out);
        }
        if (!erase) l.anchor = SurfacePoint{hit->face, hit->alpha, hit->beta};
      });
}

void StudioViewport::paint_texture_at(const QPointF& p) {
  const std::optional<SurfaceHit> hit = pick(p);
  const SolvedLayer* solved = nullptr;
  if (!hit || !current_projected_layer(&solved)) return;
  if (!stroke_) {
    stroke_texture_ = document_.make_layer_texture_editable(drag_layer_);
    Image* image = document_.textures().editable(stroke_texture_);
    if (!image) return;
    stroke_ = std::make_unique<BrushStroke>(*image, brush_);
  }
  Image* image = document_.textures().editable(stroke_texture_);
  if (!image) return;
  const ProjectorFrame& f = solved->frame;
  const glm::vec2 uv = projective_texcoord(f, hit->position);
  const float radius_world = brush_.radius * world_per_pixel(hit->position);
  const glm::vec2 pixel(uv.x * float(image->width), (1.f - uv.y) * float(image->height));
  const glm::vec2 radius(radius_world / f.size.x * float(image->width),
                         radius_world / f.size.y * float(image->height));
  stroke_->to(pixel, radius);
  document_.textures().touched(stroke_texture_);
  document_.notify_texture_changed(stroke_texture_);
}

void StudioViewport::finish_drag() {
  if (drag_ == Drag::PaintTexture && stroke_) {
    if (stroke_->changed())
      document_.record_texture_edit(stroke_texture_, stroke_->before(), tr("Paint on Model"));
    stroke_.reset();
  }
  if (drag_ != Drag::Orbit && drag_ != Drag::Pan && drag_ != Drag::Zoom && drag_ != Drag::None)
    document_.end_interaction();
  drag_ = Drag::None;
  overlay_state_.light_hot = false;
  overlay_state_.hot = GizmoPart::None;
  update_overlay();
}

void StudioViewport::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p = event->position();
  const QPointF d = p - last_pos_;
  last_pos_ = p;
  const glm::vec2 q(p.x(), p.y());
  const bool brush_tool = tool_ == Tool::PaintRegion || tool_ == Tool::PaintTexture;
  if (brush_tool) {
    overlay_state_.brush = q;
    overlay_state_.brush_radius = brush_.radius;
    overlay_state_.brush_erase =
        tool_ == Tool::PaintRegion && (brush_.erase || (event->modifiers() & Qt::ControlModifier));
  }
  switch (drag_) {
    case Drag::None: {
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
      return;
    }
    case Drag::Orbit:
      orbit_camera(camera(), -d.x() * 0.4, d.y() * 0.4, {0.f, 1.f, 0.f});
      camera_moved();
      return;
    case Drag::Pan:
      pan_camera(camera(), d.x(), -d.y(), std::max(1, height()));
      camera_moved();
      return;
    case Drag::Zoom:
      zoom_camera(camera(), std::pow(1.005, -d.y() + d.x()));
      camera_moved();
      return;
    default:
      if (brush_tool) overlay_->set_state(overlay_state_);
      continue_edit_drag(p, event->modifiers());
  }
}

void StudioViewport::mouseReleaseEvent(QMouseEvent*) {
  finish_drag();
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
