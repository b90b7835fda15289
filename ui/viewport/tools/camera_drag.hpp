#pragma once
// Orbit, pan and zoom with a mouse button held; Esc puts the camera back where it was.

#include "glint/highlights/highlight_document.hpp"

#include "viewport/tools/interaction.hpp"

namespace glint::ui {

class StudioViewport;

class CameraDrag : public Interaction {
 public:
  enum class Kind { Orbit, Pan, Zoom };
  CameraDrag(StudioViewport& view, Kind kind, const QPointF& press);
  void move(const QPointF& p, Qt::KeyboardModifiers modifiers) override;
  void cancel() override;
  QString name() const override;

 private:
  StudioViewport& view_;
  Kind kind_;
  QPointF last_;
  CameraState start_;
};

}  // namespace glint::ui
