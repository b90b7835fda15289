#pragma once
// How much two highlight methods agree: renders the coverage masks of one layer drawn as a
// projected texture and as a halfway-vector highlight (same camera, same light, same frame)
// offscreen, and gives their intersection-over-union and each mask's outline.

#include <memory>
#include <optional>

#include <QImage>
#include <QObject>

#include "glint/render/image.hpp"
#include "glint/render/toon_renderer.hpp"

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

// Renders the masks of what two views show, offscreen, with a renderer of its own on the
// document's surface: the layers each view's last complete frame drew, on the pose it drew them
// on. It solves nothing itself, so the masks are those of the very frame on show.
class CoverageMeter : public QObject {
  Q_OBJECT

 public:
  explicit CoverageMeter(StudioDocument& document, QObject* parent = nullptr);
  ~CoverageMeter() override;
  // Both views' masks at width × height through `camera`. Nothing when there is no model or no
  // display, or while the views do not show one complete frame of the surface's current pose (a
  // character's frame still being posed): then waiting() is true until the next measure.
  std::optional<MaskComparison> measure(const SceneController& projected,
                                        const SceneController& halfway, vtkCamera* camera,
                                        int width, int height);
  bool waiting() const { return waiting_; }

 private:
  StudioDocument& document_;
  std::unique_ptr<OffscreenWindow> window_;
  std::unique_ptr<ToonRenderer> renderer_;
  bool waiting_ = false;
};

}  // namespace glint::ui
