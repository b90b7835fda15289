#pragma once
// The current layer's settings: method, texture, colour, intensity, blend, region, the
// projector's offsets (the same values the viewport handles edit) and the halfway-vector
// operators. Every change is an undoable edit; a slider drag is one step.

#include <functional>
#include <vector>

#include <QWidget>

#include "glint/highlights/highlight_document.hpp"

#include "viewport/studio_viewport.hpp"

class QComboBox;
class QGroupBox;
class QLabel;
class QPushButton;

namespace glint::ui {

class ColorButton;
class SliderField;
class StudioDocument;

class PropertiesPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PropertiesPanel(StudioDocument& document, QWidget* parent = nullptr);

  // The fields, by what they edit (tests drive them).
  SliderField* field(const QString& key) const;

 Q_SIGNALS:
  void tool_requested(glint::ui::Tool tool);
  void paint_texture_requested();

 private:
  struct Binding {
    QString key;
    SliderField* field;
    std::function<double(const HighlightLayer&)> get;
    std::function<void(HighlightLayer&, double)> set;
  };
  SliderField* add_field(QWidget* group, const QString& key, const QString& label, double lo,
                         double hi, double step, int decimals, const QString& undo_name,
                         std::function<double(const HighlightLayer&)> get,
                         std::function<void(HighlightLayer&, double)> set);
  void refresh();
  void set_texture(const std::string& id);
  void list_parts(const HighlightLayer& layer);

  StudioDocument& document_;
  std::vector<Binding> bindings_;
  QLabel* empty_;
  QWidget* body_;
  QComboBox *method_, *texture_, *blend_, *anchor_mode_;
  ColorButton* color_;
  QLabel* region_;
  QComboBox* part_;
  const SceneContents* listed_scene_ = nullptr;  // whose parts part_ lists
  QGroupBox *projector_, *halfway_;
};

}  // namespace glint::ui
