#include "compare/compare_view.hpp"

#include <QHBoxLayout>
#include <QSplitter>

#include "document/studio_document.hpp"
#include "viewport/studio_viewport.hpp"

namespace glint::ui {

CompareView::CompareView(StudioDocument& document, BrushSettings& brush, vtkCamera* camera,
                         QWidget* parent)
    : QWidget(parent), document_(document), meter_(document) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->setChildrenCollapsible(false);
  split->setHandleWidth(3);
  left_ = new StudioViewport(document, brush, split, camera);
  right_ = new StudioViewport(document, brush, split, camera);
  split->addWidget(left_);
  split->addWidget(right_);
  row->addWidget(split);
  left_->set_caption(tr("Projected texture"));
  right_->set_caption(tr("Halfway vector"));
  right_->set_gizmos_visible(false);

  debounce_.setSingleShot(true);
  debounce_.setInterval(250);
  connect(&debounce_, &QTimer::timeout, this, &CompareView::measure);
  connect(left_, &StudioViewport::camera_changed, this, [this] {
    right_->update();
    schedule();
  });
  connect(right_, &StudioViewport::camera_changed, this, [this] {
    left_->update();
    schedule();
  });
  connect(&document_, &StudioDocument::changed, this, &CompareView::schedule);
  // A character's frame posed after the view stopped: measured once both panes have it.
  for (StudioViewport* pane : {left_, right_})
    connect(&pane->scene(), &SceneController::needs_render, this, [this] {
      if (meter_.waiting()) debounce_.start();
    });
  connect(&document_, &StudioDocument::texture_changed, this, &CompareView::schedule);
  connect(&document_, &StudioDocument::current_layer_changed, this, &CompareView::layer_changed);
  connect(&document_, &StudioDocument::model_replaced, this, &CompareView::layer_changed);
  layer_changed();
}

void CompareView::layer_changed() {
  const int layer = std::max(0, document_.current_layer());
  ViewFilter a, b;
  a.only_layer = b.only_layer = layer;
  a.method_override = HighlightMethod::ProjectedTexture;
  b.method_override = HighlightMethod::HalfwayVector;
  left_->scene().set_filter(a);
  right_->scene().set_filter(b);
  schedule();
}

void CompareView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  schedule();
}

void CompareView::schedule() {
  // The outlines drawn are the last measure's: gone as soon as the view changes, back once it
  // has been measured again.
  if (outlines_) {
    left_->set_outline({});
    right_->set_outline({});
  }
  if (isVisible()) debounce_.start();
}

void CompareView::set_outlines(bool on) {
  outlines_ = on;
  if (!on) {
    left_->set_outline({});
    right_->set_outline({});
  } else {
    schedule();
  }
}

void CompareView::measure() {
  // The frames the panes show now (an edit not drawn yet is drawn with these).
  left_->scene().prepare_frame();
  right_->scene().prepare_frame();
  last_ = meter_.measure(left_->scene(), right_->scene(), left_->camera(), left_->width(),
                         left_->height());
  if (!last_) {
    left_->set_outline({});
    right_->set_outline({});
    return;
  }
  if (outlines_) {
    left_->set_outline(mask_outline(last_->halfway, QColor(90, 200, 255)));
    right_->set_outline(mask_outline(last_->projected, QColor(255, 170, 40)));
  }
  Q_EMIT coverage_measured(last_->iou);
}

}  // namespace glint::ui
