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
    : QObject(parent), document_(document) {
  // Another model: the renderer is made again for it at the next measure.
  connect(&document_, &StudioDocument::model_replaced, this, [this] {
    window_.reset();
    renderer_.reset();
  });
}

CoverageMeter::~CoverageMeter() {
  window_.reset();
  renderer_.reset();
}

std::optional<MaskComparison> CoverageMeter::measure(const SceneController& projected,
                                                     const SceneController& halfway,
                                                     vtkCamera* camera, int width, int height) {
  waiting_ = false;
  if (!document_.has_model() || width < 8 || height < 8) return std::nullopt;
  // Both views on one complete frame of the pose the surface is in now.
  const std::uint64_t pose = document_.surface().pose_id();
  if (projected.stats().pending || halfway.stats().pending || projected.pose_shown() != pose
      || halfway.pose_shown() != pose) {
    waiting_ = true;
    return std::nullopt;
  }
  try {
    if (!window_) {
      window_ = std::make_unique<OffscreenWindow>(width, height, "glint-studio");
      renderer_ = std::make_unique<ToonRenderer>();
      renderer_->set_mask_mode(true);
      renderer_->set_surface(document_.surface(), document_.curvature());
      window_->add_renderer(renderer_->renderer());
    }
  } catch (const std::exception&) {
    window_.reset();
    renderer_.reset();
    return std::nullopt;
  }
  window_->window()->SetSize(width, height);
  renderer_->renderer()->SetActiveCamera(camera);
  renderer_->update_pose();  // the pose the views drew
  renderer_->set_light(document_.shown().light);
  Image masks[2];
  const SceneController* views[2] = {&projected, &halfway};
  for (int i = 0; i < 2; ++i) {
    renderer_->set_layers(views[i]->layers_shown());
    masks[i] = window_->render();
  }
  return compare_masks(std::move(masks[0]), std::move(masks[1]));
}

}  // namespace glint::ui
