#include "panels/widgets.hpp"

#include <algorithm>
#include <cmath>

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QPainter>
#include <QPixmap>
#include <QSignalBlocker>
#include <QSlider>

namespace glint::ui {

namespace {
constexpr int kSliderSteps = 1000;
}

SliderField::SliderField(double minimum, double maximum, double step, int decimals, QWidget* parent)
    : QWidget(parent), minimum_(minimum), maximum_(maximum) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  spin_ = new QDoubleSpinBox(this);
  spin_->setRange(minimum, maximum);
  spin_->setSingleStep(step);
  spin_->setDecimals(decimals);
  spin_->setKeyboardTracking(false);  // one edit when the number is entered, not per key
  spin_->setMinimumWidth(72);
  row->addWidget(slider_, 1);
  row->addWidget(spin_);
  connect(slider_, &QSlider::sliderPressed, this, &SliderField::drag_started);
  connect(slider_, &QSlider::sliderReleased, this, &SliderField::drag_finished);
  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    const double v = from_slider(position);
    {
      const QSignalBlocker block(spin_);
      spin_->setValue(v);
    }
    Q_EMIT value_changed(spin_->value());
  });
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    {
      const QSignalBlocker block(slider_);
      slider_->setValue(to_slider(v));
    }
    Q_EMIT value_changed(v);
  });
}

int SliderField::to_slider(double v) const {
  return int(std::lround((std::clamp(v, minimum_, maximum_) - minimum_) / (maximum_ - minimum_)
                         * kSliderSteps));
}

double SliderField::from_slider(int position) const {
  return minimum_ + (maximum_ - minimum_) * double(position) / kSliderSteps;
}

double SliderField::value() const {
  return spin_->value();
}

void SliderField::set_value(double v) {
  const QSignalBlocker a(slider_), b(spin_);
  spin_->setValue(v);
  slider_->setValue(to_slider(v));
}

void SliderField::set_suffix(const QString& suffix) {
  spin_->setSuffix(suffix);
}

QColor to_qcolor(const glm::vec3& c) {
  return QColor::fromRgbF(std::clamp(c.x, 0.f, 1.f), std::clamp(c.y, 0.f, 1.f),
                          std::clamp(c.z, 0.f, 1.f));
}
glm::vec3 from_qcolor(const QColor& c) {
  return {float(c.redF()), float(c.greenF()), float(c.blueF())};
}

ColorButton::ColorButton(QWidget* parent) : QToolButton(parent) {
  setIconSize({36, 16});
  setToolTip(tr("Choose a colour"));
  connect(this, &QToolButton::clicked, this, &ColorButton::choose);
  set_color(color_);
}

void ColorButton::set_color(const glm::vec3& color) {
  color_ = color;
  QPixmap swatch(iconSize());
  swatch.fill(to_qcolor(color));
  QPainter painter(&swatch);
  painter.setPen(QColor(0, 0, 0, 140));
  painter.drawRect(swatch.rect().adjusted(0, 0, -1, -1));
  setIcon(swatch);
}

void ColorButton::choose() {
  const QColor chosen = QColorDialog::getColor(to_qcolor(color_), this, tr("Colour"));
  if (!chosen.isValid()) return;
  set_color(from_qcolor(chosen));
  Q_EMIT color_changed(color_);
}

}  // namespace glint::ui
