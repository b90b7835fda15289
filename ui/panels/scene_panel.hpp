#pragma once
// The scene's settings: the key light (azimuth and elevation, or the direction's numbers), the
// toon ramp and base colour, projector sizing (σ and radius), and the silhouette lines (a view
// setting, not saved in the document).

#include <QWidget>

#include "glint/render/toon_renderer.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace glint::ui {

class ColorButton;
class SliderField;
class StudioDocument;

class ScenePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ScenePanel(StudioDocument& document, QWidget* parent = nullptr);
  const SilhouetteStyle& silhouettes() const { return silhouettes_; }

 Q_SIGNALS:
  void silhouettes_changed(const glint::SilhouetteStyle& style);

 private:
  void refresh();
  void set_light(const glm::vec3& towards_light);

  StudioDocument& document_;
  SilhouetteStyle silhouettes_;
  SliderField *azimuth_, *elevation_, *sigma_, *radius_, *line_width_;
  QDoubleSpinBox* xyz_[3];
  QComboBox* ramp_;
  ColorButton *base_, *line_color_;
  QCheckBox* lines_;
};

}  // namespace glint::ui
