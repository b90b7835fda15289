#pragma once
// What the viewport draws over the rendered picture: the projector gizmo of the current layer,
// the light gizmo, the brush circle, a compare outline and a line of text. A child widget that
// lets every mouse event through; the OpenGL framebuffer (grabFramebuffer()) never contains it.

#include <optional>

#include <QImage>
#include <QString>
#include <QWidget>

#include "viewport/light_gizmo.hpp"
#include "viewport/projector_gizmo.hpp"

namespace glint::ui {

struct OverlayState {
  std::optional<ProjectorGizmo> projector;
  GizmoPart hot = GizmoPart::None;  // under the cursor or being dragged
  bool show_light = true;
  LightGizmo light;
  glm::vec2 light_dot{0.f};
  bool light_in_front = true;
  bool light_hot = false;
  std::optional<glm::vec2> brush;
  float brush_radius = 0.f;
  bool brush_erase = false;
  QImage outline;  // premultiplied ARGB, the widget's logical size, drawn as is
  QString caption;
};

class ViewportOverlay : public QWidget {
  Q_OBJECT

 public:
  explicit ViewportOverlay(QWidget* parent);
  void set_state(const OverlayState& state);
  const OverlayState& state() const { return state_; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  OverlayState state_;
};

}  // namespace glint::ui
