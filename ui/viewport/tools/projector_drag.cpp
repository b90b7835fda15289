#include "viewport/tools/projector_drag.hpp"

#include <algorithm>
#include <cmath>

#include <QObject>
#include <glm/geometric.hpp>

#include "glint/mesh/closest_point.hpp"

#include "document/studio_document.hpp"
#include "viewport/studio_viewport.hpp"

namespace glint::ui {

namespace {

// Where the cursor's ray meets the surface or, off the model, the projector's plane.
std::optional<glm::vec3> target_under(const StudioViewport& view, const QPointF& p,
                                      const ProjectorFrame& frame) {
  if (const std::optional<SurfaceHit> hit = view.pick(p)) return hit->position;
  const Ray ray = view.cursor_ray(p);
  const float denom = glm::dot(ray.direction, frame.look);
  if (std::abs(denom) < 1e-8f) return std::nullopt;
  return ray.origin + ray.direction * (glm::dot(frame.center - ray.origin, frame.look) / denom);
}

}  // namespace

ProjectorDrag::ProjectorDrag(StudioViewport& view, Kind kind, GizmoPart part, const QPointF& press)
    : DocumentEdit(view.document()),
      view_(view),
      kind_(kind),
      part_(part),
      layer_(view.document().current_layer()),
      press_(press) {
  const SolvedLayer* solved = nullptr;
  if (view_.current_projected_layer(&solved)) {
    automatic_ = solved->automatic;
    frame_ = solved->frame;
    offsets_ = view_.document().layer(layer_)->offsets;
    grabbed_ = target_under(view_, press, frame_).value_or(frame_.center);
    const ProjectorGizmo g = view_.projector_gizmo() ? *view_.projector_gizmo() : ProjectorGizmo{};
    angle_ = screen_angle(g.center, {float(press.x()), float(press.y())});
  }
}

void ProjectorDrag::move(const QPointF& p, Qt::KeyboardModifiers modifiers) {
  const glm::vec2 q(p.x(), p.y());
  switch (kind_) {
    case Kind::Translate:
      translate(p);
      break;
    case Kind::Rotate:
      rotate(q, modifiers);
      break;
    default:
      scale(q);
      break;
  }
}

void ProjectorDrag::translate(const QPointF& p) {
  const std::optional<glm::vec3> target = target_under(view_, p, frame_);
  if (!target) return;
  StudioDocument& doc = view_.document();
  const HighlightLayer* moving = doc.layer(layer_);
  if (moving && moving->anchor_mode == AnchorMode::Surface) {
    // Pinned: the point moves over the surface, keeping where it was grabbed.
    const glm::dvec3 wanted =
        glm::dvec3(*target) + glm::dvec3(automatic_.center) - glm::dvec3(grabbed_);
    const SurfacePoint pin = closest_surface_point(doc.surface().mesh(), wanted);
    doc.edit_layer(layer_, QObject::tr("Move Highlight"),
                   [&](HighlightLayer& l) { l.anchor = pin; });
    return;
  }
  const glm::vec3 delta = *target - grabbed_;
  ProjectorOffsets o = offsets_;
  o.translate_u += glm::dot(delta, automatic_.right) / automatic_.size.x;
  o.translate_v += glm::dot(delta, automatic_.up) / automatic_.size.y;
  doc.edit_layer(layer_, QObject::tr("Move Highlight"), [&](HighlightLayer& l) {
    l.offsets.translate_u = o.translate_u;
    l.offsets.translate_v = o.translate_v;
  });
}

void ProjectorDrag::rotate(const glm::vec2& q, Qt::KeyboardModifiers modifiers) {
  if (!view_.projector_gizmo()) return;
  const ProjectorGizmo& g = *view_.projector_gizmo();
  const float turn = std::remainder(screen_angle(g.center, q) - angle_, 2.f * float(M_PI));
  float rotation = offsets_.rotation + g.orientation * turn;
  if (modifiers & Qt::ShiftModifier) {  // 15° steps
    const float step = float(M_PI) / 12.f;
    rotation = std::round(rotation / step) * step;
  }
  rotation = std::remainder(rotation, 2.f * float(M_PI));
  view_.document().edit_layer(layer_, QObject::tr("Rotate Highlight"),
                              [&](HighlightLayer& l) { l.offsets.rotation = rotation; });
}

void ProjectorDrag::scale(const glm::vec2& q) {
  // The same handles as at the press: measured along the axis as it was drawn then.
  const ProjectorGizmo g =
      make_projector_gizmo(frame_, [this](const glm::vec3& w) { return view_.to_screen(w); });
  const glm::vec2 p0(press_.x(), press_.y());
  const auto ratio_along = [&](const glm::vec2& handle) {
    const glm::vec2 axis = handle - g.center;
    const float len2 = glm::dot(axis, axis);
    if (len2 < 1e-6f) return 1.f;
    const float now = glm::dot(q - g.center, axis) / len2;
    const float then = glm::dot(p0 - g.center, axis) / len2;
    return std::abs(then) < 1e-4f ? 1.f : now / then;
  };
  ProjectorOffsets o = offsets_;
  const float lo = 0.05f, hi = 20.f;
  if (kind_ == Kind::ScaleU) o.scale_u = std::clamp(o.scale_u * ratio_along(g.handle_u), lo, hi);
  if (kind_ == Kind::ScaleV) o.scale_v = std::clamp(o.scale_v * ratio_along(g.handle_v), lo, hi);
  if (kind_ == Kind::ScaleUniform) {
    const float then = glm::length(p0 - g.center), now = glm::length(q - g.center);
    const float r = then < 1.f ? 1.f : now / then;
    o.scale_u = std::clamp(o.scale_u * r, lo, hi);
    o.scale_v = std::clamp(o.scale_v * r, lo, hi);
  }
  view_.document().edit_layer(layer_, QObject::tr("Scale Highlight"), [&](HighlightLayer& l) {
    l.offsets.scale_u = o.scale_u;
    l.offsets.scale_v = o.scale_v;
  });
}

void ProjectorDrag::overlay(OverlayState& state) const {
  state.hot = part_;
}

QString ProjectorDrag::name() const {
  switch (kind_) {
    case Kind::Translate:
      return QObject::tr("Move Highlight");
    case Kind::Rotate:
      return QObject::tr("Rotate Highlight");
    default:
      return QObject::tr("Scale Highlight");
  }
}

}  // namespace glint::ui
