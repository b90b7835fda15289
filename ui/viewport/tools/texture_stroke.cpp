#include "viewport/tools/texture_stroke.hpp"

#include <QObject>

#include "glint/highlights/projector.hpp"

#include "document/studio_document.hpp"
#include "viewport/studio_viewport.hpp"

namespace glint::ui {

TextureStroke::TextureStroke(StudioViewport& view, const QPointF& press)
    : DocumentEdit(view.document()), view_(view), layer_(view.document().current_layer()) {
  move(press, {});
}

void TextureStroke::move(const QPointF& p, Qt::KeyboardModifiers) {
  StudioDocument& doc = view_.document();
  const std::optional<SurfaceHit> hit = view_.pick(p);
  const SolvedLayer* solved = nullptr;
  if (!hit || !view_.current_projected_layer(&solved)) return;
  if (!stroke_) {
    texture_ = doc.make_layer_texture_editable(layer_);
    Image* image = doc.textures().editable(texture_);
    if (!image) return;
    stroke_ = std::make_unique<BrushStroke>(*image, view_.brush());
  }
  Image* image = doc.textures().editable(texture_);
  if (!image) return;
  const ProjectorFrame& f = solved->frame;
  const glm::vec2 uv = projective_texcoord(f, hit->position);
  const float radius_world = view_.brush().radius * view_.world_per_pixel(hit->position);
  const glm::vec2 pixel(uv.x * float(image->width), (1.f - uv.y) * float(image->height));
  const glm::vec2 radius(radius_world / f.size.x * float(image->width),
                         radius_world / f.size.y * float(image->height));
  stroke_->to(pixel, radius);
  doc.textures().touched(texture_);
  doc.notify_texture_changed(texture_);
}

void TextureStroke::release() {
  if (stroke_ && stroke_->changed())
    view_.document().record_texture_edit(texture_, stroke_->before(),
                                         QObject::tr("Paint on Model"));
  stroke_.reset();
  DocumentEdit::release();
}

void TextureStroke::cancel() {
  if (!stroke_) {
    DocumentEdit::cancel();
    return;
  }
  StudioDocument& doc = view_.document();
  if (Image* image = doc.textures().editable(texture_)) {
    *image = stroke_->before();
    doc.textures().touched(texture_);
    doc.notify_texture_changed(texture_);
  }
  stroke_.reset();
  DocumentEdit::cancel();  // a built-in made paintable for the stroke goes back too
}

QString TextureStroke::name() const {
  return QObject::tr("Paint on Model");
}

}  // namespace glint::ui
