#include "panels/layers_panel.hpp"

#include <QHBoxLayout>
#include <QListWidget>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include "document/studio_document.hpp"

namespace glint::ui {

namespace {

QToolButton* tool_button(const QString& text, const QString& tip, QWidget* parent) {
  auto* b = new QToolButton(parent);
  b->setText(text);
  b->setToolTip(tip);
  b->setAutoRaise(true);
  b->setMinimumWidth(28);
  return b;
}

}  // namespace

LayersPanel::LayersPanel(StudioDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 4, 4, 4);
  list_ = new QListWidget(this);
  list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  column->addWidget(list_, 1);
  auto* row = new QHBoxLayout;
  add_ = tool_button(tr("+"), tr("Add a highlight layer"), this);
  remove_ = tool_button(tr("−"), tr("Remove the selected layer"), this);
  up_ = tool_button(tr("▲"), tr("Move the layer up"), this);
  down_ = tool_button(tr("▼"), tr("Move the layer down"), this);
  solo_ = tool_button(tr("Solo"), tr("Show this layer alone"), this);
  solo_->setCheckable(true);
  for (QToolButton* b : {add_, remove_, up_, down_})
    row->addWidget(b);
  row->addStretch(1);
  row->addWidget(solo_);
  column->addLayout(row);

  connect(add_, &QToolButton::clicked, this, &LayersPanel::add_layer);
  connect(remove_, &QToolButton::clicked, this, &LayersPanel::remove_layer);
  connect(up_, &QToolButton::clicked, this, [this] { move_layer(-1); });
  connect(down_, &QToolButton::clicked, this, [this] { move_layer(1); });
  connect(solo_, &QToolButton::clicked, this, &LayersPanel::toggle_solo);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int index) {
    if (!refreshing_) document_.set_current_layer(index);
  });
  connect(list_, &QListWidget::itemChanged, this, &LayersPanel::item_changed);
  connect(&document_, &StudioDocument::changed, this, &LayersPanel::refresh);
  connect(&document_, &StudioDocument::current_layer_changed, this, &LayersPanel::refresh);
  refresh();
}

void LayersPanel::refresh() {
  refreshing_ = true;
  const QSignalBlocker block(list_);
  const auto& layers = document_.shown().layers;
  while (list_->count() > int(layers.size()))
    delete list_->takeItem(list_->count() - 1);
  while (list_->count() < int(layers.size())) {
    auto* item = new QListWidgetItem(list_);
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
  }
  for (int i = 0; i < int(layers.size()); ++i) {
    const HighlightLayer& l = layers[std::size_t(i)];
    QListWidgetItem* item = list_->item(i);
    const bool no_point = unlit(i);
    item->setText(QString::fromStdString(l.name) + (no_point ? tr("  — no lit point") : QString()));
    item->setCheckState(l.visible ? Qt::Checked : Qt::Unchecked);
    QString tip = l.method == HighlightMethod::ProjectedTexture ? tr("Projected texture")
                                                                : tr("Halfway vector");
    if (l.solo) tip += tr(" · solo");
    if (no_point)
      tip +=
          tr(" · no point of its region is lit and seen for this light and view: move the "
             "light or the camera, or widen the region");
    item->setToolTip(tip);
    QFont font = item->font();
    font.setBold(l.solo);
    item->setFont(font);
    item->setForeground(l.visible ? palette().text() : palette().placeholderText());
  }
  list_->setCurrentRow(document_.current_layer());
  const int current = document_.current_layer();
  const bool has = document_.layer(current) != nullptr;
  add_->setEnabled(document_.has_model() && int(layers.size()) < kMaxLayers);
  add_->setToolTip(int(layers.size()) < kMaxLayers
                       ? tr("Add a highlight layer (Shift+A)")
                       : tr("Studio draws up to %1 layers at once").arg(kMaxLayers));
  remove_->setEnabled(has);
  up_->setEnabled(has && current > 0);
  down_->setEnabled(has && current + 1 < int(layers.size()));
  solo_->setEnabled(has);
  solo_->setChecked(has && document_.layer(current)->solo);
  refreshing_ = false;
}

void LayersPanel::set_unlit(std::vector<bool> unlit) {
  if (unlit == unlit_) return;
  unlit_ = std::move(unlit);
  refresh();
}

void LayersPanel::item_changed(QListWidgetItem* item) {
  if (refreshing_) return;
  const int row = list_->row(item);
  const HighlightLayer* l = document_.layer(row);
  if (!l) return;
  QString text = item->text().trimmed();
  const QString marker = tr("— no lit point");
  if (text.endsWith(marker)) text = text.left(text.size() - marker.size()).trimmed();
  const std::string name = text.toStdString();
  const bool visible = item->checkState() == Qt::Checked;
  if (!name.empty() && name != l->name) {
    document_.edit_layer(row, tr("Rename Layer"),
                         [&](HighlightLayer& layer) { layer.name = name; });
  } else if (visible != l->visible) {
    document_.edit_layer(row, visible ? tr("Show Layer") : tr("Hide Layer"),
                         [&](HighlightLayer& layer) { layer.visible = visible; });
  } else {
    refresh();
  }
}

void LayersPanel::add_layer() {
  if (!document_.has_model() || int(document_.highlights().layers.size()) >= kMaxLayers) return;
  const int index = int(document_.highlights().layers.size());
  HighlightLayer layer;
  layer.id = next_layer_id(document_.highlights());
  layer.name = tr("Highlight %1").arg(index + 1).toStdString();
  static const char* const kTextures[] = {"builtin:star", "builtin:soft-disc", "builtin:sparkle",
                                          "builtin:streak"};
  layer.texture = kTextures[index % 4];
  document_.edit(tr("Add Layer"), [&](HighlightDocument& d) { d.layers.push_back(layer); });
  document_.set_current_layer(index);
}

void LayersPanel::remove_layer() {
  const int index = document_.current_layer();
  if (!document_.layer(index)) return;
  document_.edit(tr("Remove Layer"),
                 [&](HighlightDocument& d) { d.layers.erase(d.layers.begin() + index); });
  const int count = int(document_.highlights().layers.size());
  document_.set_current_layer(std::min(index, count - 1));
}

void LayersPanel::move_layer(int by) {
  const int index = document_.current_layer(), to = index + by;
  const int count = int(document_.highlights().layers.size());
  if (!document_.layer(index) || to < 0 || to >= count) return;
  document_.edit(by < 0 ? tr("Move Layer Up") : tr("Move Layer Down"), [&](HighlightDocument& d) {
    std::swap(d.layers[std::size_t(index)], d.layers[std::size_t(to)]);
  });
  document_.set_current_layer(to);
}

void LayersPanel::toggle_solo() {
  const int index = document_.current_layer();
  const HighlightLayer* l = document_.layer(index);
  if (!l) return;
  const bool solo = !l->solo;
  document_.edit(solo ? tr("Solo Layer") : tr("Unsolo Layer"), [&](HighlightDocument& d) {
    for (std::size_t i = 0; i < d.layers.size(); ++i)
      d.layers[i].solo = solo && int(i) == index;
  });
}

}  // namespace glint::ui
