#include "panels/properties_panel.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "glint/highlights/builtin_id.hpp"
#include "glint/io/document_check.hpp"
#include "glint/render/highlight_textures.hpp"
#include "glint/shot/document_channels.hpp"

#include "document/studio_document.hpp"
#include "panels/widgets.hpp"
#include "timeline/key_context.hpp"

namespace glint::ui {

namespace {
constexpr double kDegrees = 180.0 / M_PI;

// The keyable channel a field edits, by the sidecar's name; empty for one that is not keyable.
QString channel_mark(const QString& key) {
  static const std::map<QString, QString> names = {
      {"translate_u", "offsets.translate_u"},   {"translate_v", "offsets.translate_v"},
      {"rotation", "offsets.rotation_degrees"}, {"scale_u", "offsets.scale_u"},
      {"scale_v", "offsets.scale_v"},           {"anjyo.rotation", "anjyo.rotation_degrees"}};
  const auto at = names.find(key);
  const QString name = at == names.end() ? key : at->second;
  return parse_layer_channel(name.toStdString()) ? name : QString();
}
}  // namespace

PropertiesPanel::PropertiesPanel(StudioDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(6, 6, 6, 6);
  empty_ = new QLabel(tr("No layer selected.\nAdd one in the Layers panel (Shift+A)."), this);
  empty_->setAlignment(Qt::AlignCenter);
  empty_->setWordWrap(true);
  column->addWidget(empty_);
  body_ = new QWidget(this);
  column->addWidget(body_);
  column->addStretch(1);
  auto* body = new QVBoxLayout(body_);
  body->setContentsMargins(0, 0, 0, 0);

  auto* look = new QGroupBox(tr("Highlight"), body_);
  auto* form = new QFormLayout(look);
  method_ = new QComboBox(look);
  method_->addItem(tr("Projected texture"));
  method_->addItem(tr("Halfway vector"));
  form->addRow(tr("Method"), method_);
  auto* texture_row = new QHBoxLayout;
  texture_ = new QComboBox(look);
  for (const std::string& name : builtin_texture_names())
    texture_->addItem(QString::fromStdString(name), QString::fromStdString(builtin_id(name)));
  auto* paint = new QPushButton(tr("Paint…"), look);
  paint->setToolTip(tr("Open the texture in the painter"));
  texture_row->addWidget(texture_, 1);
  texture_row->addWidget(paint);
  form->addRow(tr("Texture"), texture_row);
  color_ = new ColorButton(look);
  mark_channel(color_, "color");
  form->addRow(tr("Colour"), color_);
  blend_ = new QComboBox(look);
  blend_->addItems({tr("Normal"), tr("Add"), tr("Screen")});
  form->addRow(tr("Blend"), blend_);
  add_field(
      look, "intensity", tr("Intensity"), 0, 2, 0.05, 2, tr("Change Intensity"),
      [](const HighlightLayer& l) { return l.intensity; },
      [](HighlightLayer& l, double v) { l.intensity = float(v); });
  body->addWidget(look);

  auto* region_box = new QGroupBox(tr("Region"), body_);
  auto* region_column = new QVBoxLayout(region_box);
  region_ = new QLabel(region_box);
  region_column->addWidget(region_);
  auto* region_row = new QHBoxLayout;
  auto* whole = new QPushButton(tr("Whole"), region_box);
  auto* part = new QPushButton(tr("Pick Part"), region_box);
  auto* faces = new QPushButton(tr("Paint Faces"), region_box);
  whole->setToolTip(tr("Search the whole model for this highlight"));
  part->setToolTip(tr("Click a part of the model: its connected piece becomes the region (G)"));
  faces->setToolTip(tr("Paint the region with a brush; Ctrl erases (B)"));
  region_row->addWidget(whole);
  region_row->addWidget(part);
  region_row->addWidget(faces);
  region_column->addLayout(region_row);
  // A character's parts by name (materials, meshes, nodes of its file): shown only for models
  // that have them.
  part_ = new QComboBox(region_box);
  part_->setObjectName("region_part");
  part_->setToolTip(
      tr("Search only the faces of one part of the character, chosen by its "
         "material, mesh or node name; saved by name"));
  region_column->addWidget(part_);
  body->addWidget(region_box);

  projector_ = new QGroupBox(tr("Projector"), body_);
  new QFormLayout(projector_);
  anchor_mode_ = new QComboBox(projector_);
  anchor_mode_->setObjectName("anchor_mode");
  anchor_mode_->addItem(tr("Follows the light"));
  anchor_mode_->addItem(tr("Pinned to the surface"));
  anchor_mode_->setToolTip(
      tr("Follows the light: the highlight sits at the brightest point nearest its anchor and "
         "moves with the light. Pinned: it stays on the surface point where it is now; dragging "
         "moves the point (keyed with I or auto-key)."));
  static_cast<QFormLayout*>(projector_->layout())->addRow(tr("Anchor"), anchor_mode_);
  mark_channel(anchor_mode_, "pin");
  add_field(
      projector_, "translate_u", tr("Move U"), -4, 4, 0.01, 3, tr("Move Highlight"),
      [](const HighlightLayer& l) { return l.offsets.translate_u; },
      [](HighlightLayer& l, double v) { l.offsets.translate_u = float(v); });
  add_field(
      projector_, "translate_v", tr("Move V"), -4, 4, 0.01, 3, tr("Move Highlight"),
      [](const HighlightLayer& l) { return l.offsets.translate_v; },
      [](HighlightLayer& l, double v) { l.offsets.translate_v = float(v); });
  add_field(
      projector_, "rotation", tr("Rotate"), -180, 180, 1, 1, tr("Rotate Highlight"),
      [](const HighlightLayer& l) { return l.offsets.rotation * kDegrees; },
      [](HighlightLayer& l, double v) { l.offsets.rotation = float(v / kDegrees); })
      ->set_suffix("°");
  add_field(
      projector_, "scale_u", tr("Scale U"), 0.05, 8, 0.05, 2, tr("Scale Highlight"),
      [](const HighlightLayer& l) { return l.offsets.scale_u; },
      [](HighlightLayer& l, double v) { l.offsets.scale_u = float(v); });
  add_field(
      projector_, "scale_v", tr("Scale V"), 0.05, 8, 0.05, 2, tr("Scale Highlight"),
      [](const HighlightLayer& l) { return l.offsets.scale_v; },
      [](HighlightLayer& l, double v) { l.offsets.scale_v = float(v); });
  auto* reset = new QPushButton(tr("Reset Projector"), projector_);
  static_cast<QFormLayout*>(projector_->layout())->addRow(reset);
  body->addWidget(projector_);

  halfway_ = new QGroupBox(tr("Halfway Vector"), body_);
  new QFormLayout(halfway_);
  const auto anjyo = [&](const QString& key, const QString& label, double lo, double hi,
                         auto member, double unit = 1.0) {
    return add_field(
        halfway_, key, label, lo, hi, (hi - lo) / 200, 3, tr("Edit %1").arg(label),
        [member, unit](const HighlightLayer& l) { return double(l.anjyo.*member) * unit; },
        [member, unit](HighlightLayer& l, double v) { l.anjyo.*member = float(v / unit); });
  };
  anjyo("anjyo.translate_u", tr("Translate U"), -1, 1, &AnjyoParams::translate_u);
  anjyo("anjyo.translate_v", tr("Translate V"), -1, 1, &AnjyoParams::translate_v);
  anjyo("anjyo.rotation", tr("Rotate"), -180, 180, &AnjyoParams::rotation, kDegrees)
      ->set_suffix("°");
  anjyo("anjyo.scale_u", tr("Scale U"), -0.9, 0.9, &AnjyoParams::scale_u);
  anjyo("anjyo.scale_v", tr("Scale V"), -0.9, 0.9, &AnjyoParams::scale_v);
  anjyo("anjyo.split_u", tr("Split U"), 0, 0.8, &AnjyoParams::split_u);
  anjyo("anjyo.split_v", tr("Split V"), 0, 0.8, &AnjyoParams::split_v);
  anjyo("anjyo.square_sigma", tr("Square"), 0, 1, &AnjyoParams::square_sigma);
  add_field(
      halfway_, "anjyo.square_n", tr("Square n"), 1, 8, 1, 0, tr("Edit Square n"),
      [](const HighlightLayer& l) { return l.anjyo.square_n; },
      [](HighlightLayer& l, double v) { l.anjyo.square_n = int(std::lround(v)); });
  add_field(
      halfway_, "threshold", tr("Threshold"), 0.5, 0.999, 0.005, 3, tr("Edit Threshold"),
      [](const HighlightLayer& l) { return l.threshold; },
      [](HighlightLayer& l, double v) { l.threshold = float(v); });
  add_field(
      halfway_, "softness", tr("Softness"), 0, 0.1, 0.002, 3, tr("Edit Softness"),
      [](const HighlightLayer& l) { return l.softness; },
      [](HighlightLayer& l, double v) { l.softness = float(v); });
  body->addWidget(halfway_);

  connect(method_, &QComboBox::activated, this, [this](int index) {
    const auto m = index == 0 ? HighlightMethod::ProjectedTexture : HighlightMethod::HalfwayVector;
    document_.edit_layer(document_.current_layer(), tr("Change Method"),
                         [m](HighlightLayer& l) { l.method = m; });
  });
  connect(anchor_mode_, &QComboBox::activated, this, [this](int index) {
    const int layer = document_.current_layer();
    const AnchorMode mode = index == 1 ? AnchorMode::Surface : AnchorMode::Maximum;
    // Pinned where it shows now (the maximum it follows), so that nothing jumps.
    const std::optional<SurfacePoint> here = document_.shown_maximum(layer);
    const HighlightLayer* current = document_.layer(layer);
    if (mode == AnchorMode::Surface && !here && !(current && current->anchor)) {
      refresh();  // nothing shown to pin: the layer keeps following the light
      return;
    }
    document_.edit_layer(layer, index == 1 ? tr("Pin Highlight") : tr("Follow the Light"),
                         [&](HighlightLayer& l) {
                           l.anchor_mode = mode;
                           if (mode == AnchorMode::Surface && here) l.anchor = here;
                         });
  });
  connect(texture_, &QComboBox::activated, this,
          [this](int index) { set_texture(texture_->itemData(index).toString().toStdString()); });
  connect(blend_, &QComboBox::activated, this, [this](int index) {
    document_.edit_layer(document_.current_layer(), tr("Change Blend"),
                         [index](HighlightLayer& l) { l.blend = BlendMode(index); });
  });
  connect(color_, &ColorButton::color_changed, this, [this](const glm::vec3& c) {
    document_.edit_layer(document_.current_layer(), tr("Change Colour"),
                         [c](HighlightLayer& l) { l.color = c; });
  });
  connect(whole, &QPushButton::clicked, this, [this] {
    document_.edit_layer(document_.current_layer(), tr("Set Region to Whole Model"),
                         [](HighlightLayer& l) { l.region = {}; });
  });
  connect(part, &QPushButton::clicked, this, [this] { Q_EMIT tool_requested(Tool::PickRegion); });
  connect(part_, &QComboBox::activated, this, [this](int index) {
    if (index <= 0 || !document_.has_model()) return;
    const std::string name = part_->itemData(index).toString().toStdString();
    const SceneContents& scene = document_.model().scene;
    document_.edit_layer(document_.current_layer(), tr("Set Region to Part"),
                         [&](HighlightLayer& l) {
                           l.region = part_region(scene, name);
                           l.anchor.reset();  // the broadest maximum of the part
                         });
  });
  connect(faces, &QPushButton::clicked, this, [this] { Q_EMIT tool_requested(Tool::PaintRegion); });
  connect(paint, &QPushButton::clicked, this, &PropertiesPanel::paint_texture_requested);
  connect(reset, &QPushButton::clicked, this, [this] {
    document_.edit_layer(document_.current_layer(), tr("Reset Projector"),
                         [](HighlightLayer& l) { l.offsets = {}; });
  });
  connect(&document_, &StudioDocument::changed, this, &PropertiesPanel::refresh);
  connect(&document_, &StudioDocument::current_layer_changed, this, &PropertiesPanel::refresh);
  connect(&document_, &StudioDocument::model_replaced, this, [this] {
    listed_scene_ = nullptr;  // another model's parts, even at the same address
    refresh();
  });
  refresh();
}

SliderField* PropertiesPanel::add_field(QWidget* group, const QString& key, const QString& label,
                                        double lo, double hi, double step, int decimals,
                                        const QString& undo_name,
                                        std::function<double(const HighlightLayer&)> get,
                                        std::function<void(HighlightLayer&, double)> set) {
  auto* f = new SliderField(lo, hi, step, decimals, group);
  f->setObjectName(key);
  if (const QString mark = channel_mark(key); !mark.isEmpty()) mark_channel(f, mark);
  static_cast<QFormLayout*>(group->layout())->addRow(label, f);
  connect(f, &SliderField::drag_started, this, [this] { document_.begin_interaction(); });
  connect(f, &SliderField::drag_finished, this, [this] { document_.end_interaction(); });
  connect(f, &SliderField::value_changed, this, [this, set, undo_name](double v) {
    document_.edit_layer(document_.current_layer(), undo_name,
                         [&](HighlightLayer& l) { set(l, v); });
  });
  bindings_.push_back({key, f, std::move(get), std::move(set)});
  return f;
}

SliderField* PropertiesPanel::field(const QString& key) const {
  for (const Binding& b : bindings_)
    if (b.key == key) return b.field;
  return nullptr;
}

void PropertiesPanel::set_texture(const std::string& id) {
  document_.edit_layer(document_.current_layer(), tr("Change Texture"),
                       [&](HighlightLayer& l) { l.texture = id; });
}

void PropertiesPanel::refresh() {
  const HighlightLayer* l = document_.layer(document_.current_layer());
  // The group to hide goes first and the body shows last: a moment with both method groups
  // shown asks the window for their sum, and a window grown for it stays grown.
  const bool projected = l && l->method == HighlightMethod::ProjectedTexture;
  const bool halfway = l && l->method == HighlightMethod::HalfwayVector;
  if (!projected) projector_->setVisible(false);
  if (!halfway) halfway_->setVisible(false);
  projector_->setVisible(projected);
  halfway_->setVisible(halfway);
  empty_->setVisible(!l);
  body_->setVisible(l != nullptr);
  if (!l) return;
  for (const Binding& b : bindings_) {
    b.field->set_value(b.get(*l));
    const auto channel = channel_of_mark(document_, marked_channel(b.field));
    b.field->spin_box()->setStyleSheet(channel ? key_state_style(key_state(document_, *channel))
                                               : QString());
  }
  color_->setStyleSheet(key_state_style(key_state(document_, ChannelId::color(l->id)))
                            .replace("QAbstractSpinBox", "QToolButton"));
  const QSignalBlocker a(method_), b(texture_), c(blend_), e(anchor_mode_);
  anchor_mode_->setCurrentIndex(l->anchor_mode == AnchorMode::Surface ? 1 : 0);
  anchor_mode_->setStyleSheet(l->anchor_mode == AnchorMode::Surface
                                  ? key_state_style(key_state(document_, ChannelId::pin(l->id)))
                                        .replace("QAbstractSpinBox", "QComboBox")
                                  : QString());
  method_->setCurrentIndex(l->method == HighlightMethod::ProjectedTexture ? 0 : 1);
  int index = texture_->findData(QString::fromStdString(l->texture));
  if (index < 0) {
    // A painted or imported texture: listed after the built-ins while a layer uses it.
    texture_->addItem(QString::fromStdString(std::filesystem::path(l->texture).filename().string()),
                      QString::fromStdString(l->texture));
    index = texture_->count() - 1;
  }
  texture_->setCurrentIndex(index);
  blend_->setCurrentIndex(int(l->blend));
  color_->set_color(l->color);
  QString region;
  switch (l->region.kind) {
    case LayerRegion::Kind::Whole:
      region = tr("Whole model");
      break;
    case LayerRegion::Kind::Component:
      region = tr("Part %1").arg(l->region.component + 1);
      break;
    case LayerRegion::Kind::Faces:
      region = tr("%n painted face(s)", nullptr, int(l->region.faces.size()));
      break;
    case LayerRegion::Kind::Part:
      region = tr("Part '%1' (%n face(s))", nullptr, int(l->region.faces.size()))
                   .arg(QString::fromStdString(l->region.part));
      break;
  }
  region_->setText(region);
  list_parts(*l);
}

void PropertiesPanel::list_parts(const HighlightLayer& layer) {
  const SceneContents* scene = document_.has_model() ? &document_.model().scene : nullptr;
  const QSignalBlocker block(part_);
  if (scene != listed_scene_) {
    listed_scene_ = scene;
    part_->clear();
    part_->addItem(tr("Part by name…"));
    if (scene) {
      std::vector<std::string> seen;
      const auto add = [&](const std::string& name, const QString& what) {
        if (std::find(seen.begin(), seen.end(), name) != seen.end()) return;
        seen.push_back(name);
        part_->addItem(tr("%1 (%2)").arg(QString::fromStdString(name), what),
                       QString::fromStdString(name));
      };
      for (const ScenePart& p : scene->parts)
        add(p.material, tr("material"));
      for (const ScenePart& p : scene->parts)
        add(p.mesh, tr("mesh"));
      for (const ScenePart& p : scene->parts)
        add(p.node, tr("node"));
    }
  }
  part_->setVisible(scene && !scene->empty());
  const int index = layer.region.kind == LayerRegion::Kind::Part
                        ? part_->findData(QString::fromStdString(layer.region.part))
                        : 0;
  part_->setCurrentIndex(std::max(index, 0));
}

}  // namespace glint::ui
