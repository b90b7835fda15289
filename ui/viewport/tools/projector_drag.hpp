#pragma once
// Dragging a highlight's projector: move it over the surface (a pinned layer's point moves over
// the surface instead), turn it about its axis (Shift: 15° steps), scale it along one axis or
// both. Measured against the projector as it was at the press; one undo step; Esc puts it back.

#include "glint/highlights/projector.hpp"

#include "viewport/projector_gizmo.hpp"
#include "viewport/tools/interaction.hpp"

namespace glint::ui {

class StudioViewport;

class ProjectorDrag : public DocumentEdit {
 public:
  enum class Kind { Translate, Rotate, ScaleU, ScaleV, ScaleUniform };
  // Needs the current layer's solved projector (StudioViewport::current_projected_layer).
  ProjectorDrag(StudioViewport& view, Kind kind, GizmoPart part, const QPointF& press);
  void move(const QPointF& p, Qt::KeyboardModifiers modifiers) override;
  void overlay(OverlayState& state) const override;
  QString name() const override;

 private:
  void translate(const QPointF& p);
  void rotate(const glm::vec2& q, Qt::KeyboardModifiers modifiers);
  void scale(const glm::vec2& q);

  StudioViewport& view_;
  Kind kind_;
  GizmoPart part_;
  int layer_;
  QPointF press_;
  ProjectorFrame automatic_, frame_;  // at the press
  ProjectorOffsets offsets_;
  glm::vec3 grabbed_{0.f};  // the surface point under the cursor at the press
  float angle_ = 0.f;
};

}  // namespace glint::ui
