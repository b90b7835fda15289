#include "viewport/tools/camera_drag.hpp"

#include <algorithm>
#include <cmath>

#include <QObject>

#include "glint/render/camera_navigation.hpp"

#include "viewport/studio_viewport.hpp"

namespace glint::ui {

CameraDrag::CameraDrag(StudioViewport& view, Kind kind, const QPointF& press)
    : view_(view), kind_(kind), last_(press), start_(camera_state(view.camera())) {}

void CameraDrag::move(const QPointF& p, Qt::KeyboardModifiers) {
  const QPointF d = p - last_;
  last_ = p;
  switch (kind_) {
    case Kind::Orbit:
      orbit_camera(view_.camera(), -d.x() * 0.4, d.y() * 0.4, {0.f, 1.f, 0.f});
      break;
    case Kind::Pan:
      pan_camera(view_.camera(), d.x(), -d.y(), std::max(1, view_.height()));
      break;
    case Kind::Zoom:
      zoom_camera(view_.camera(), std::pow(1.005, -d.y() + d.x()));
      break;
  }
  view_.camera_moved();
}

void CameraDrag::cancel() {
  apply_camera_state(view_.camera(), start_);
  view_.camera_moved();
}

QString CameraDrag::name() const {
  switch (kind_) {
    case Kind::Orbit:
      return QObject::tr("Orbit");
    case Kind::Pan:
      return QObject::tr("Pan");
    case Kind::Zoom:
      return QObject::tr("Zoom");
  }
  return {};
}

}  // namespace glint::ui
