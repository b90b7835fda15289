#include "painter/texture_canvas.hpp"

#include <algorithm>

#include <QMouseEvent>
#include <QPainter>

#include "panels/texture_library_panel.hpp"

namespace glint::ui {

TextureCanvas::TextureCanvas(BrushSettings& brush, QWidget* parent)
    : QWidget(parent), brush_(brush) {
  setMouseTracking(true);
  setMinimumSize(200, 200);
  setCursor(Qt::CrossCursor);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void TextureCanvas::set_image(Image* image) {
  if (stroke_) return;  // never swap the image under a stroke
  image_ = image;
  update();
}

QRectF TextureCanvas::image_rect() const {
  if (!image_ || image_->width <= 0) return {};
  const double side = std::max(1, std::min(width(), height()) - 16);
  const double aspect = double(image_->width) / image_->height;
  const double w = aspect >= 1 ? side : side * aspect, h = aspect >= 1 ? side / aspect : side;
  return {(width() - w) / 2, (height() - h) / 2, w, h};
}

QPointF TextureCanvas::to_widget(const glm::vec2& pixel) const {
  const QRectF r = image_rect();
  return {r.left() + double(pixel.x) / image_->width * r.width(),
          r.top() + double(pixel.y) / image_->height * r.height()};
}

glm::vec2 TextureCanvas::to_pixel(const QPointF& p) const {
  const QRectF r = image_rect();
  return {float((p.x() - r.left()) / r.width() * image_->width),
          float((p.y() - r.top()) / r.height() * image_->height)};
}

void TextureCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(34, 35, 39));
  if (!image_) {
    painter.setPen(QColor(170, 170, 178));
    painter.drawText(rect(), Qt::AlignCenter,
                     tr("Select a projected-texture layer to paint its texture"));
    return;
  }
  const QRectF r = image_rect();
  painter.drawImage(r, texture_preview(*image_, int(std::max(r.width(), r.height()))));
  painter.setPen(QPen(QColor(90, 92, 100), 1));
  painter.drawRect(r);
  // Centre lines help with mirrored strokes.
  painter.setPen(QPen(QColor(255, 255, 255, 40), 1, Qt::DashLine));
  if (brush_.mirror_x)
    painter.drawLine(QPointF(r.center().x(), r.top()), QPointF(r.center().x(), r.bottom()));
  if (brush_.mirror_y)
    painter.drawLine(QPointF(r.left(), r.center().y()), QPointF(r.right(), r.center().y()));
  if (cursor_inside_) {
    const double radius = brush_.radius;
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(0, 0, 0, 140), 3));
    painter.drawEllipse(cursor_, radius, radius);
    painter.setPen(QPen(brush_.erase ? QColor(255, 120, 120) : QColor(255, 255, 255), 1.2));
    painter.drawEllipse(cursor_, radius, radius);
    if (brush_.hardness < 1.f) {
      painter.setPen(QPen(QColor(255, 255, 255, 80), 1, Qt::DotLine));
      painter.drawEllipse(cursor_, radius * brush_.hardness, radius * brush_.hardness);
    }
  }
}

float TextureCanvas::texture_radius() const {
  const QRectF r = image_rect();
  return r.width() > 0 && image_ ? brush_.radius * float(double(image_->width) / r.width())
                                 : brush_.radius;
}

void TextureCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (prepare_) image_ = prepare_();
  if (!image_) return;
  stroke_ = std::make_unique<BrushStroke>(*image_, brush_);
  stroke_->to(to_pixel(event->position()), glm::vec2(texture_radius()));
  update();
  Q_EMIT stroke_changed();
}

void TextureCanvas::mouseMoveEvent(QMouseEvent* event) {
  cursor_ = event->position();
  cursor_inside_ = true;
  if (stroke_) {
    stroke_->to(to_pixel(event->position()), glm::vec2(texture_radius()));
    Q_EMIT stroke_changed();
  }
  update();
}

void TextureCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !stroke_) return;
  std::unique_ptr<BrushStroke> done = std::move(stroke_);
  if (done->changed()) Q_EMIT stroke_finished(done->before());
  update();
}

void TextureCanvas::leaveEvent(QEvent*) {
  cursor_inside_ = false;
  update();
}

}  // namespace glint::ui
