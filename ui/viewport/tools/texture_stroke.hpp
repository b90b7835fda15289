#pragma once
// Painting into the current layer's texture on the model, through its projector (a built-in
// texture becomes a painted copy first, in the same interaction). The stroke is one undo step at
// the release; Esc puts the texture's pixels back and the layer's texture with them.

#include <memory>
#include <string>

#include "painter/brush.hpp"
#include "viewport/tools/interaction.hpp"

namespace glint::ui {

class StudioViewport;

class TextureStroke : public DocumentEdit {
 public:
  TextureStroke(StudioViewport& view, const QPointF& press);
  void move(const QPointF& p, Qt::KeyboardModifiers modifiers) override;
  void release() override;
  void cancel() override;
  QString name() const override;

 private:
  StudioViewport& view_;
  int layer_;
  std::string texture_;
  std::unique_ptr<BrushStroke> stroke_;
};

}  // namespace glint::ui
