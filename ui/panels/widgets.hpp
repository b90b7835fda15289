#pragma once
// Small editing widgets the panels share: a slider with a numeric field, and a colour swatch.
// Both report the start and end of a drag so a whole slider move becomes one undo step.

#include <QColor>
#include <QToolButton>
#include <QWidget>
#include <glm/vec3.hpp>

class QDoubleSpinBox;
class QSlider;

namespace glint::ui {

class SliderField : public QWidget {
  Q_OBJECT

 public:
  SliderField(double minimum, double maximum, double step, int decimals, QWidget* parent = nullptr);
  double value() const;
  // Without emitting value_changed.
  void set_value(double value);
  void set_suffix(const QString& suffix);
  QDoubleSpinBox* spin_box() const { return spin_; }
  QSlider* slider() const { return slider_; }

 Q_SIGNALS:
  void value_changed(double value);
  void drag_started();
  void drag_finished();

 private:
  int to_slider(double value) const;
  double from_slider(int position) const;

  QSlider* slider_;
  QDoubleSpinBox* spin_;
  double minimum_, maximum_;
};

class ColorButton : public QToolButton {
  Q_OBJECT

 public:
  explicit ColorButton(QWidget* parent = nullptr);
  glm::vec3 color() const { return color_; }
  void set_color(const glm::vec3& color);

 Q_SIGNALS:
  void color_changed(const glm::vec3& color);

 private:
  void choose();
  glm::vec3 color_{1.f};
};

QColor to_qcolor(const glm::vec3& c);
glm::vec3 from_qcolor(const QColor& c);

}  // namespace glint::ui
