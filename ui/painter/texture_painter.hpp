#pragma once
// The texture painter: paints the current layer's highlight texture with a round brush (size,
// hardness, opacity, colour), eraser, mirror-X/Y, fill and clear, with its own undo history.
// A built-in texture is copied into a new paintable one on the first stroke. New blank textures
// at a chosen size; painted textures are saved as PNG beside the document when it is saved, and
// can be exported anywhere.

#include <string>

#include <QUndoStack>
#include <QWidget>

#include "painter/brush.hpp"

class QCheckBox;
class QLabel;
class QToolButton;

namespace glint::ui {

class ColorButton;
class SliderField;
class StudioDocument;
class TextureCanvas;

class TexturePainter : public QWidget {
  Q_OBJECT

 public:
  TexturePainter(StudioDocument& document, BrushSettings& brush, QWidget* parent = nullptr);
  QUndoStack* undo_stack() { return &undo_; }
  TextureCanvas* canvas() const { return canvas_; }
  BrushSettings& brush() { return brush_; }
  // Shows the brush's values again after they changed elsewhere (keys, the wheel on the model).
  void sync_brush_controls();

  void fill();
  void clear();
  // A blank (transparent) texture of side `size` for the current layer.
  void new_texture(int size);
  void new_texture_dialog();
  bool export_png(const QString& file);
  void export_dialog();

 private:
  void show_current();
  Image* paintable();  // the current layer's texture, made paintable
  void record(const Image& before, const QString& name);

  StudioDocument& document_;
  BrushSettings& brush_;  // shared with painting on the model
  QUndoStack undo_;
  TextureCanvas* canvas_;
  QLabel* title_;
  SliderField *size_, *hardness_, *opacity_;
  ColorButton* color_;
  QToolButton *eraser_, *mirror_x_, *mirror_y_;
  std::string texture_;
};

}  // namespace glint::ui
