#include "compare/coverage.hpp"

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "glint/render/offscreen_window.hpp"

#include "document/scene_controller.hpp"
#include "document/studio_document.hpp"

namespace glint::ui {

namespace {
bool covered(const Image& mask, int x, int y) {
  return mask.pixel(x, y)[0] > 127;
}
}  // namespace

MaskComparison compare_masks(Image projected, Image halfway) {
  MaskComparison out;
  if (projected.width == halfway.width && projected.height == halfway.height) {
    for (int y = 0; y < projected.height; ++y)
      for (int x = 0; x < projected.width; ++x) {
        const bool a = covered(projected, x, y), b = covered(halfway, x, y);
        out.projected_pixels += a;
        out.halfway_pixels += b;
        out.both_pixels += a && b;
      }
    const std::size_t either = out.projected_pixels + out.halfway_pixels - out.both_pixels;
    out.iou = either == 0 ? 1.0 : double(out.both_pixels) / double(either);
  }
  out.projected = std::move(projected);
  out.halfway = std::move(halfway);
  return out;
}

QImage mask_outline(const Image& mask, const QColor& color) {
  QImage out(mask.width, mask.height, QImage::Format_ARGB32_Premultiplied);
  out.fill(Qt::transparent);
  const QRgb c = color.rgba();
  for (int y = 0; y < mask.height; ++y) {
    auto* row = reinterpret_cast<QRgb*>(out.scanLine(y));
    for (int x = 0; x < mask.width; ++x) {
      if (!covered(mask, x, y)) continue;
      const bool edge = x == 0 || y == 0 || x + 1 == mask.width || y + 1 == mask.height
                        || !covered(mask, x - 1, y) || !covered(mask, x + 1, y)
                        || !covered(mask, x, y - 1) || !covered(mask, x, y + 1);
      if (edge) row[x] = c;
    }
  }
  return out;
}

CoverageMeter::CoverageMeter(StudioDocument& document, QObject* parent)
    : QObject(parent), document_(document) {}
CoverageMeter::~CoverageMeter() {
  scene_.reset();
  window_.reset();
}

std::optional<MaskComparison> CoverageMeter::measure(int layer, vtkCamera* camera, int width,
                                                     int height) {
  if (!document_.has_model() || !document_.layer(layer) || width < 8 || height < 8)
    return std::nullopt;
  try {
    if (!window_) {
      window_ = std::make_unique<OffscreenWindow>(width, height, "glint-studio");
      scene_ = std::make_unique<SceneController>(document_);
      window_->add_renderer(scene_->renderer().renderer());
    }
  } catch (const std::exception&) {
    window_.reset();
    return std::nullopt;
  }
  window_->window()->SetSize(width, height);
  scene_->renderer().renderer()->SetActiveCamera(camera);
  Image masks[2];
  for (int i = 0; i < 2; ++i) {
    ViewFilter filter;
    filter.only_layer = layer;
    filter.method_override =
        i == 0 ? HighlightMethod::ProjectedTexture : HighlightMethod::HalfwayVector;
    filter.mask = true;
    scene_->set_filter(filter);
    scene_->prepare_frame();
    masks[i] = window_->render();
  }
  return compare_masks(std::move(masks[0]), std::move(masks[1]));
}

}  // namespace glint::ui
