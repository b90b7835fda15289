#pragma once
// Dragging the light disc at the view's corner: the light turns to the point under the cursor
// (Ctrl: from behind). One undo step; Esc puts the light back.

#include "viewport/tools/interaction.hpp"

namespace glint::ui {

class StudioViewport;

class LightDrag : public DocumentEdit {
 public:
  LightDrag(StudioViewport& view, const QPointF& press, Qt::KeyboardModifiers modifiers);
  void move(const QPointF& p, Qt::KeyboardModifiers modifiers) override;
  void overlay(OverlayState& state) const override;
  QString name() const override;

 private:
  StudioViewport& view_;
};

}  // namespace glint::ui
