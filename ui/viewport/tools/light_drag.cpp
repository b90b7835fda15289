#include "viewport/tools/light_drag.hpp"

#include <QObject>

#include "document/studio_document.hpp"
#include "viewport/studio_viewport.hpp"

namespace glint::ui {

LightDrag::LightDrag(StudioViewport& view, const QPointF& press, Qt::KeyboardModifiers modifiers)
    : DocumentEdit(view.document()), view_(view) {
  move(press, modifiers);
}

void LightDrag::move(const QPointF& p, Qt::KeyboardModifiers modifiers) {
  const glm::vec3 l =
      light_from_cursor(view_.light_gizmo(), view_.camera_axes(), {float(p.x()), float(p.y())},
                        modifiers & Qt::ControlModifier);
  view_.document().edit(QObject::tr("Move Light"),
                        [&](HighlightDocument& d) { d.light.vector = l; });
}

void LightDrag::overlay(OverlayState& state) const {
  state.light_hot = true;
}

QString LightDrag::name() const {
  return QObject::tr("Move Light");
}

}  // namespace glint::ui
