#include "viewport/viewport_overlay.hpp"

#include <QPainter>
#include <QPainterPath>

namespace glint::ui {

namespace {

QPointF qt(const glm::vec2& p) {
  return {p.x, p.y};
}

const QColor kAccent(255, 170, 40);
const QColor kHot(255, 236, 120);
const QColor kShadow(0, 0, 0, 120);

void handle(QPainter& painter, const glm::vec2& p, bool hot, bool square) {
  painter.setPen(QPen(kShadow, 3));
  painter.setBrush(hot ? kHot : QColor(250, 250, 250));
  const QRectF r(p.x - 5, p.y - 5, 10, 10);
  if (square)
    painter.drawRect(r);
  else
    painter.drawEllipse(r);
  painter.setPen(QPen(hot ? kHot : kAccent, 1.5));
  painter.setBrush(Qt::NoBrush);
  if (square)
    painter.drawRect(r);
  else
    painter.drawEllipse(r);
}

}  // namespace

ViewportOverlay::ViewportOverlay(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  setAttribute(Qt::WA_TranslucentBackground);
  setFocusPolicy(Qt::NoFocus);
}

void ViewportOverlay::set_state(const OverlayState& state) {
  state_ = state;
  update();
}

void ViewportOverlay::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  if (!state_.outline.isNull()) painter.drawImage(rect(), state_.outline);

  if (state_.projector && state_.projector->valid) {
    const ProjectorGizmo& g = *state_.projector;
    QPolygonF quad;
    for (const glm::vec2& c : g.corners)
      quad << qt(c);
    const bool body_hot = state_.hot == GizmoPart::Body;
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(kShadow, 3.5));
    painter.drawPolygon(quad);
    QPen frame(body_hot ? kHot : kAccent, 1.5, Qt::DashLine);
    frame.setDashPattern({5, 3});
    painter.setPen(frame);
    painter.drawPolygon(quad);
    // The rotation ring.
    const bool ring_hot = state_.hot == GizmoPart::Ring;
    painter.setPen(QPen(kShadow, 3.5));
    painter.drawEllipse(qt(g.center), g.ring_radius, g.ring_radius);
    painter.setPen(QPen(ring_hot ? kHot : QColor(120, 200, 255, 220), ring_hot ? 2.5 : 1.5));
    painter.drawEllipse(qt(g.center), g.ring_radius, g.ring_radius);
    // Axis lines to the scale handles.
    painter.setPen(QPen(QColor(255, 90, 90), 1.5));
    painter.drawLine(qt(g.center), qt(g.handle_u));
    painter.setPen(QPen(QColor(110, 230, 110), 1.5));
    painter.drawLine(qt(g.center), qt(g.handle_v));
    handle(painter, g.handle_u, state_.hot == GizmoPart::ScaleU, false);
    handle(painter, g.handle_v, state_.hot == GizmoPart::ScaleV, false);
    handle(painter, g.handle_uniform, state_.hot == GizmoPart::ScaleUniform, true);
    painter.setPen(QPen(body_hot ? kHot : kAccent, 2));
    painter.drawLine(qt(g.center) - QPointF(4, 0), qt(g.center) + QPointF(4, 0));
    painter.drawLine(qt(g.center) - QPointF(0, 4), qt(g.center) + QPointF(0, 4));
  }

  if (state_.show_light) {
    const LightGizmo& l = state_.light;
    const QPointF c = qt(l.center);
    QRadialGradient shade(c + QPointF(-l.radius * 0.3, -l.radius * 0.3), l.radius * 1.3);
    shade.setColorAt(0, QColor(90, 92, 100, 170));
    shade.setColorAt(1, QColor(30, 31, 36, 170));
    painter.setBrush(shade);
    painter.setPen(QPen(state_.light_hot ? kHot : QColor(200, 200, 210, 200), 1.2));
    painter.drawEllipse(c, l.radius, l.radius);
    painter.setPen(QPen(QColor(200, 200, 210, 90), 1));
    painter.drawLine(c - QPointF(l.radius, 0), c + QPointF(l.radius, 0));
    painter.drawLine(c - QPointF(0, l.radius), c + QPointF(0, l.radius));
    const QPointF dot = qt(state_.light_dot);
    painter.setPen(QPen(QColor(255, 220, 120, 200), 1.5));
    painter.drawLine(c, dot);
    painter.setPen(QPen(QColor(40, 30, 10), 1.5));
    painter.setBrush(state_.light_in_front ? QBrush(QColor(255, 214, 90)) : QBrush(Qt::NoBrush));
    painter.drawEllipse(dot, 6.5, 6.5);
    painter.setPen(QColor(220, 220, 228));
    painter.drawText(QRectF(c.x() - l.radius, c.y() + l.radius + 2, 2 * l.radius, 16),
                     Qt::AlignCenter, tr("Light"));
  }

  if (state_.brush) {
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(kShadow, 3));
    painter.drawEllipse(qt(*state_.brush), state_.brush_radius, state_.brush_radius);
    painter.setPen(QPen(state_.brush_erase ? QColor(255, 110, 110) : QColor(255, 255, 255), 1.3));
    painter.drawEllipse(qt(*state_.brush), state_.brush_radius, state_.brush_radius);
  }

  if (!state_.caption.isEmpty()) {
    painter.setPen(QColor(225, 225, 232));
    painter.drawText(rect().adjusted(10, 8, -10, -8), Qt::AlignLeft | Qt::AlignTop, state_.caption);
  }
}

}  // namespace glint::ui
