#include "viewport/tools/region_stroke.hpp"

#include <algorithm>
#include <iterator>

#include <QObject>

#include "glint/mesh/surface_pick.hpp"

#include "document/studio_document.hpp"
#include "viewport/studio_viewport.hpp"

namespace glint::ui {

RegionStroke::RegionStroke(StudioViewport& view, const QPointF& press,
                           Qt::KeyboardModifiers modifiers)
    : DocumentEdit(view.document()), view_(view), layer_(view.document().current_layer()) {
  move(press, modifiers);
}

void RegionStroke::move(const QPointF& p, Qt::KeyboardModifiers modifiers) {
  StudioDocument& doc = view_.document();
  const bool erase = view_.brush().erase || (modifiers & Qt::ControlModifier);
  const std::optional<SurfaceHit> hit = view_.pick(p);
  if (!hit || !doc.layer(layer_)) return;
  const float radius = view_.brush().radius * view_.world_per_pixel(hit->position);
  const std::vector<Index> faces =
      faces_under_brush(doc.surface(), hit->face, hit->position, radius);
  doc.edit_layer(layer_, erase ? QObject::tr("Erase Region") : QObject::tr("Paint Region"),
                 [&](HighlightLayer& l) {
                   // A named part's faces are where painting on it starts from.
                   std::vector<std::uint32_t> current =
                       l.region.kind == LayerRegion::Kind::Faces
                               || l.region.kind == LayerRegion::Kind::Part
                           ? l.region.faces
                           : std::vector<std::uint32_t>{};
                   std::vector<std::uint32_t> out;
                   if (erase)
                     std::set_difference(current.begin(), current.end(), faces.begin(), faces.end(),
                                         std::back_inserter(out));
                   else
                     std::set_union(current.begin(), current.end(), faces.begin(), faces.end(),
                                    std::back_inserter(out));
                   l.region = LayerRegion{};
                   if (!out.empty()) {
                     l.region.kind = LayerRegion::Kind::Faces;
                     l.region.faces = std::move(out);
                   }
                   if (!erase) l.anchor = SurfacePoint{hit->face, hit->alpha, hit->beta};
                 });
}

QString RegionStroke::name() const {
  return QObject::tr("Paint Region");
}

}  // namespace glint::ui
