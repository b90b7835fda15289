#pragma once
// Painting the current layer's region on the model with the brush (Ctrl or the painter's erase
// switch erases); the faces under the first dab also anchor the layer there. One undo step; Esc
// puts the region back.

#include <vector>

#include "viewport/tools/interaction.hpp"

namespace glint::ui {

class StudioViewport;

class RegionStroke : public DocumentEdit {
 public:
  RegionStroke(StudioViewport& view, const QPointF& press, Qt::KeyboardModifiers modifiers);
  void move(const QPointF& p, Qt::KeyboardModifiers modifiers) override;
  QString name() const override;

 private:
  StudioViewport& view_;
  int layer_;
};

}  // namespace glint::ui
