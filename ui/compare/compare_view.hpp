#pragma once
// Side by side: the current layer as a projected texture (left) and as a halfway-vector
// highlight (right), through one camera and under the same light. Optionally each side shows the
// other method's outline; the coverage masks' intersection-over-union is measured a moment after
// the view stops changing.

#include <optional>

#include <QTimer>
#include <QWidget>

#include "compare/coverage.hpp"
#include "painter/brush.hpp"

class vtkCamera;

namespace glint::ui {

class StudioDocument;
class StudioViewport;

class CompareView : public QWidget {
  Q_OBJECT

 public:
  CompareView(StudioDocument& document, BrushSettings& brush, vtkCamera* camera,
              QWidget* parent = nullptr);
  StudioViewport* projected() const { return left_; }
  StudioViewport* halfway() const { return right_; }
  void set_outlines(bool on);
  bool outlines() const { return outlines_; }
  // Measures now (tests); the view also measures by itself after changes.
  void measure();
  const std::optional<MaskComparison>& last() const { return last_; }

 Q_SIGNALS:
  void coverage_measured(double iou);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void layer_changed();
  void schedule();

  StudioDocument& document_;
  StudioViewport *left_, *right_;
  CoverageMeter meter_;
  QTimer debounce_;
  bool outlines_ = true;
  std::optional<MaskComparison> last_;
};

}  // namespace glint::ui
