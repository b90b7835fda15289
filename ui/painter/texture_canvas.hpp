#pragma once
// The painter's canvas: the texture over a checkerboard, fitted to the widget, with the brush
// outline under the cursor. Strokes go into the image it is given; the owner records them.

#include <functional>
#include <memory>

#include <QWidget>

#include "painter/brush.hpp"

namespace glint::ui {

class TextureCanvas : public QWidget {
  Q_OBJECT

 public:
  TextureCanvas(BrushSettings& brush, QWidget* parent = nullptr);
  // The image painted into (null: nothing to paint). `prepare` runs before a stroke starts and
  // may swap the image (a built-in texture is copied into a paintable one).
  void set_image(Image* image);
  void set_prepare(std::function<Image*()> prepare) { prepare_ = std::move(prepare); }
  // Where a texture pixel lands in the widget, and back.
  QRectF image_rect() const;
  QPointF to_widget(const glm::vec2& pixel) const;

 Q_SIGNALS:
  void stroke_changed();                             // the image changed during a stroke
  void stroke_finished(const glint::Image& before);  // a stroke that changed something ended

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  glm::vec2 to_pixel(const QPointF& p) const;

  // The brush's screen radius in texture pixels at the canvas' current zoom.
  float texture_radius() const;
  BrushSettings& brush_;
  Image* image_ = nullptr;
  std::function<Image*()> prepare_;
  std::unique_ptr<BrushStroke> stroke_;
  QPointF cursor_{-1, -1};
  bool cursor_inside_ = false;
};

}  // namespace glint::ui
