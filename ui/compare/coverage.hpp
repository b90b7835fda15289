#pragma once
// How much two highlight methods agree: renders the coverage masks of one layer drawn as a
// projected texture and as a halfway-vector highlight (same camera, same light) offscreen, and
// gives their intersection-over-union and each mask's outline.

#include <memory>
#include <optional>

#include <QImage>
#include <QObject>

#include "glint/render/image.hpp"

class vtkCamera;

namespace glint {
class OffscreenWindow;
}

namespace glint::ui {

class SceneController;
class StudioDocument;

struct MaskComparison {
  double iou = 0;  // |A ∩ B| / |A ∪ B|; 1 when both are empty
  std::size_t projected_pixels = 0, halfway_pixels = 0, both_pixels = 0;
  Image projected, halfway;  // white where covered
};

// Intersection-over-union of two masks of the same size (a pixel counts when its red > 127).
MaskComparison compare_masks(Image projected, Image halfway);
// The mask's boundary pixels in `color`, transparent elsewhere.
QImage mask_outline(const Image& mask, const QColor& color);

class CoverageMeter : public QObject {
  Q_OBJECT

 public:
  explicit CoverageMeter(StudioDocument& document, QObject* parent = nullptr);
  ~CoverageMeter() override;
  // Renders both masks of `layer` at width × height through `camera`; nothing when there is no
  // layer or no display.
  std::optional<MaskComparison> measure(int layer, vtkCamera* camera, int width, int height);

 private:
  StudioDocument& document_;
  std::unique_ptr<OffscreenWindow> window_;
  std::unique_ptr<SceneController> scene_;
};

}  // namespace glint::ui
