#include "panels/scene_panel.hpp"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <glm/geometric.hpp>

#include "glint/highlights/builtin_id.hpp"
#include "glint/highlights/toon_ramp.hpp"

#include "document/studio_document.hpp"
#include "panels/widgets.hpp"
#include "timeline/key_context.hpp"

namespace glint::ui {

namespace {
constexpr double kDegrees = 180.0 / M_PI;
}

ScenePanel::ScenePanel(StudioDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(6, 6, 6, 6);

  auto* light = new QGroupBox(tr("Key Light"), this);
  auto* light_form = new QFormLayout(light);
  azimuth_ = new SliderField(-180, 180, 1, 1, light);
  azimuth_->set_suffix("°");
  elevation_ = new SliderField(-90, 90, 1, 1, light);
  elevation_->set_suffix("°");
  light_form->addRow(tr("Azimuth"), azimuth_);
  light_form->addRow(tr("Elevation"), elevation_);
  auto* xyz_row = new QHBoxLayout;
  for (auto*& box : xyz_) {
    box = new QDoubleSpinBox(light);
    box->setRange(-1, 1);
    box->setDecimals(3);
    box->setSingleStep(0.05);
    box->setKeyboardTracking(false);
    xyz_row->addWidget(box);
  }
  light_form->addRow(tr("Direction"), xyz_row);
  mark_channel(light, "light");  // I over the light's fields keys the light
  column->addWidget(light);

  auto* shading = new QGroupBox(tr("Toon Shading"), this);
  auto* shading_form = new QFormLayout(shading);
  ramp_ = new QComboBox(shading);
  for (const std::string& name : builtin_ramp_names())
    ramp_->addItem(QString::fromStdString(name), QString::fromStdString(builtin_id(name)));
  shading_form->addRow(tr("Ramp"), ramp_);
  base_ = new ColorButton(shading);
  shading_form->addRow(tr("Base colour"), base_);
  column->addWidget(shading);

  auto* sizing = new QGroupBox(tr("Projector Sizing"), this);
  auto* sizing_form = new QFormLayout(sizing);
  sigma_ = new SliderField(0.5, 0.995, 0.005, 3, sizing);
  sigma_->setToolTip(tr("Cosine at the highlight's edge: larger values make smaller highlights"));
  radius_ = new SliderField(0, 0.5, 0.005, 3, sizing);
  radius_->setToolTip(tr("Curvature scale as a fraction of the model's diagonal (0: 5 %)"));
  sizing_form->addRow(tr("σ"), sigma_);
  sizing_form->addRow(tr("Radius"), radius_);
  column->addWidget(sizing);

  auto* lines = new QGroupBox(tr("Silhouettes"), this);
  auto* lines_form = new QFormLayout(lines);
  lines_ = new QCheckBox(tr("Draw outlines"), lines);
  lines_->setChecked(silhouettes_.enabled);
  line_width_ = new SliderField(0.5, 8, 0.5, 1, lines);
  line_width_->set_value(silhouettes_.width);
  line_color_ = new ColorButton(lines);
  line_color_->set_color(silhouettes_.color);
  lines_form->addRow(lines_);
  lines_form->addRow(tr("Width"), line_width_);
  lines_form->addRow(tr("Colour"), line_color_);
  column->addWidget(lines);
  column->addStretch(1);

  const auto angles_changed = [this] {
    const double az = azimuth_->value() / kDegrees, el = elevation_->value() / kDegrees;
    set_light({float(std::cos(el) * std::sin(az)), float(std::sin(el)),
               float(std::cos(el) * std::cos(az))});
  };
  for (SliderField* f : {azimuth_, elevation_, sigma_, radius_}) {
    connect(f, &SliderField::drag_started, this, [this] { document_.begin_interaction(); });
    connect(f, &SliderField::drag_finished, this, [this] { document_.end_interaction(); });
  }
  connect(azimuth_, &SliderField::value_changed, this, angles_changed);
  connect(elevation_, &SliderField::value_changed, this, angles_changed);
  for (QDoubleSpinBox* box : xyz_)
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
      const glm::vec3 l(xyz_[0]->value(), xyz_[1]->value(), xyz_[2]->value());
      if (glm::length(l) > 1e-6f) set_light(l);
    });
  connect(ramp_, &QComboBox::activated, this, [this](int index) {
    const std::string ramp = ramp_->itemData(index).toString().toStdString();
    document_.edit(tr("Change Ramp"), [&](HighlightDocument& d) { d.ramp = ramp; });
  });
  connect(base_, &ColorButton::color_changed, this, [this](const glm::vec3& c) {
    document_.edit(tr("Change Base Colour"), [&](HighlightDocument& d) { d.base_color = c; });
  });
  connect(sigma_, &SliderField::value_changed, this, [this](double v) {
    document_.edit(tr("Change Projector σ"), [&](HighlightDocument& d) { d.sigma = v; });
  });
  connect(radius_, &SliderField::value_changed, this, [this](double v) {
    // Stored in model units; shown as a fraction of the diagonal.
    if (!document_.has_model()) return;
    const BoundingBox& box = document_.model().bounds;
    const double diagonal = glm::length(box.max - box.min);
    document_.edit(tr("Change Projector Radius"),
                   [&](HighlightDocument& d) { d.projector_radius = v * diagonal; });
  });
  const auto lines_changed = [this] {
    silhouettes_.enabled = lines_->isChecked();
    silhouettes_.width = float(line_width_->value());
    silhouettes_.color = line_color_->color();
    Q_EMIT silhouettes_changed(silhouettes_);
  };
  connect(lines_, &QCheckBox::toggled, this, lines_changed);
  connect(line_width_, &SliderField::value_changed, this, lines_changed);
  connect(line_color_, &ColorButton::color_changed, this, lines_changed);
  connect(&document_, &StudioDocument::changed, this, &ScenePanel::refresh);
  refresh();
}

void ScenePanel::set_light(const glm::vec3& towards_light) {
  const glm::vec3 l = glm::normalize(towards_light);
  document_.edit(tr("Move Light"), [&](HighlightDocument& d) { d.light.vector = l; });
}

void ScenePanel::refresh() {
  const HighlightDocument& d = document_.shown();
  const glm::vec3 l =
      glm::length(d.light.vector) > 0 ? glm::normalize(d.light.vector) : glm::vec3(0, 0, 1);
  // While the angles are dragged they are the truth (the azimuth is undefined at the poles).
  if (!azimuth_->slider()->isSliderDown() && !elevation_->slider()->isSliderDown()) {
    azimuth_->set_value(std::atan2(l.x, l.z) * kDegrees);
    elevation_->set_value(std::asin(std::clamp(l.y, -1.f, 1.f)) * kDegrees);
  }
  const QString style = key_state_style(key_state(document_, ChannelId::light()));
  azimuth_->spin_box()->setStyleSheet(style);
  elevation_->spin_box()->setStyleSheet(style);
  for (int i = 0; i < 3; ++i) {
    const QSignalBlocker block(xyz_[i]);
    xyz_[i]->setValue(l[i]);
    xyz_[i]->setStyleSheet(style);
  }
  const QSignalBlocker block(ramp_);
  ramp_->setCurrentIndex(std::max(0, ramp_->findData(QString::fromStdString(d.ramp))));
  base_->set_color(d.base_color);
  sigma_->set_value(d.sigma);
  if (document_.has_model()) {
    const BoundingBox& box = document_.model().bounds;
    const double diagonal = glm::length(box.max - box.min);
    radius_->set_value(diagonal > 0 ? d.projector_radius / diagonal : 0);
  }
}

}  // namespace glint::ui
