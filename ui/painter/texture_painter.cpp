#include "painter/texture_painter.hpp"

#include <filesystem>

#include <QAction>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "glint/mesh/error.hpp"

#include "commands/document_commands.hpp"
#include "document/studio_document.hpp"
#include "painter/texture_canvas.hpp"
#include "panels/widgets.hpp"

namespace glint::ui {

namespace {

QToolButton* toggle(const QString& text, const QString& tip, QWidget* parent) {
  auto* b = new QToolButton(parent);
  b->setText(text);
  b->setToolTip(tip);
  b->setCheckable(true);
  return b;
}

}  // namespace

TexturePainter::TexturePainter(StudioDocument& document, BrushSettings& brush, QWidget* parent)
    : QWidget(parent), document_(document), brush_(brush) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 4, 4, 4);
  auto* bar = new QToolBar(this);
  bar->setIconSize({16, 16});
  QAction* new_action = bar->addAction(tr("New…"), this, &TexturePainter::new_texture_dialog);
  new_action->setToolTip(tr("A new blank texture for the current layer"));
  bar->addAction(tr("Export PNG…"), this, &TexturePainter::export_dialog);
  bar->addSeparator();
  // Short, fixed labels: the step's name ("Undo Brush Stroke") goes in the tooltip, so the
  // toolbar keeps its width and Fill and Clear stay on it.
  auto* undo = new QAction(tr("Undo"), this);
  auto* redo = new QAction(tr("Redo"), this);
  undo->setEnabled(false);
  redo->setEnabled(false);
  connect(undo, &QAction::triggered, &undo_, &QUndoStack::undo);
  connect(redo, &QAction::triggered, &undo_, &QUndoStack::redo);
  connect(&undo_, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(&undo_, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  connect(&undo_, &QUndoStack::undoTextChanged, undo, [undo](const QString& text) {
    undo->setToolTip(text.isEmpty() ? QObject::tr("Undo the last stroke in the painter")
                                    : QObject::tr("Undo %1").arg(text));
  });
  connect(&undo_, &QUndoStack::redoTextChanged, redo, [redo](const QString& text) {
    redo->setToolTip(text.isEmpty() ? QObject::tr("Redo the stroke in the painter")
                                    : QObject::tr("Redo %1").arg(text));
  });
  undo->setToolTip(tr("Undo the last stroke in the painter"));
  redo->setToolTip(tr("Redo the stroke in the painter"));
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  bar->addAction(tr("Fill"), this, &TexturePainter::fill)
      ->setToolTip(tr("Fill the texture with the brush"));
  bar->addAction(tr("Clear"), this, &TexturePainter::clear)
      ->setToolTip(tr("Clear the texture to transparent"));
  column->addWidget(bar);

  title_ = new QLabel(this);
  title_->setStyleSheet("color: #a9abb3;");
  column->addWidget(title_);
  canvas_ = new TextureCanvas(brush_, this);
  column->addWidget(canvas_, 1);

  auto* form = new QFormLayout;
  size_ = new SliderField(2, 400, 1, 0, this);  // screen pixels, as on the model
  size_->setObjectName("BrushSize");
  size_->set_suffix(tr(" px"));
  size_->set_suffix(" px");
  hardness_ = new SliderField(0, 1, 0.05, 2, this);
  opacity_ = new SliderField(0, 1, 0.05, 2, this);
  form->addRow(tr("Size"), size_);
  form->addRow(tr("Hardness"), hardness_);
  form->addRow(tr("Opacity"), opacity_);
  auto* row = new QHBoxLayout;
  color_ = new ColorButton(this);
  eraser_ = toggle(tr("Eraser"), tr("Erase instead of painting (E in the painter)"), this);
  mirror_x_ = toggle(tr("Mirror X"), tr("Repeat strokes across the vertical centre line"), this);
  mirror_y_ = toggle(tr("Mirror Y"), tr("Repeat strokes across the horizontal centre line"), this);
  row->addWidget(color_);
  row->addWidget(eraser_);
  row->addWidget(mirror_x_);
  row->addWidget(mirror_y_);
  row->addStretch(1);
  form->addRow(tr("Brush"), row);
  column->addLayout(form);
  sync_brush_controls();

  connect(size_, &SliderField::value_changed, this, [this](double v) {
    brush_.radius = float(v);
    canvas_->update();
  });
  connect(hardness_, &SliderField::value_changed, this,
          [this](double v) { brush_.hardness = float(v); });
  connect(opacity_, &SliderField::value_changed, this,
          [this](double v) { brush_.opacity = float(v); });
  connect(color_, &ColorButton::color_changed, this,
          [this](const glm::vec3& c) { brush_.color = c; });
  connect(eraser_, &QToolButton::toggled, this, [this](bool on) { brush_.erase = on; });
  connect(mirror_x_, &QToolButton::toggled, this, [this](bool on) {
    brush_.mirror_x = on;
    canvas_->update();
  });
  connect(mirror_y_, &QToolButton::toggled, this, [this](bool on) {
    brush_.mirror_y = on;
    canvas_->update();
  });

  canvas_->set_prepare([this] { return paintable(); });
  connect(canvas_, &TextureCanvas::stroke_changed, this, [this] {
    document_.textures().touched(texture_);
    document_.notify_texture_changed(texture_);
  });
  connect(canvas_, &TextureCanvas::stroke_finished, this,
          [this](const Image& before) { record(before, tr("Brush Stroke")); });
  connect(&document_, &StudioDocument::current_layer_changed, this, &TexturePainter::show_current);
  connect(&document_, &StudioDocument::changed, this, &TexturePainter::show_current);
  connect(&document_, &StudioDocument::texture_changed, canvas_, qOverload<>(&QWidget::update));
  connect(&document_, &StudioDocument::model_replaced, this, [this] { undo_.clear(); });
  show_current();
}

void TexturePainter::sync_brush_controls() {
  size_->set_value(brush_.radius);
  hardness_->set_value(brush_.hardness);
  opacity_->set_value(brush_.opacity);
  color_->set_color(brush_.color);
}

void TexturePainter::show_current() {
  const HighlightLayer* l = document_.layer(document_.current_layer());
  if (!l || l->method != HighlightMethod::ProjectedTexture) {
    texture_.clear();
    canvas_->set_image(nullptr);
    title_->setText(l ? tr("%1 uses the halfway-vector method").arg(QString::fromStdString(l->name))
                      : tr("No layer"));
    return;
  }
  texture_ = l->texture;
  const Image* image = document_.textures().find(texture_);
  // Built-in textures are shown as they are; the first stroke copies them.
  canvas_->set_image(const_cast<Image*>(image));
  QString what = TextureStore::is_builtin(texture_)
                     ? tr("%1 (built in: the first stroke makes a paintable copy)")
                           .arg(QString::fromStdString(texture_.substr(8)))
                     : QString::fromStdString(texture_);
  if (!image)
    what = QString::fromStdString(document_.textures().error(texture_));
  else if (document_.textures().unsaved(texture_))
    what += tr(" · unsaved");
  title_->setText(tr("%1 — %2").arg(QString::fromStdString(l->name), what));
}

Image* TexturePainter::paintable() {
  const int layer = document_.current_layer();
  const HighlightLayer* l = document_.layer(layer);
  if (!l || l->method != HighlightMethod::ProjectedTexture) return nullptr;
  texture_ = document_.make_layer_texture_editable(layer);
  return document_.textures().editable(texture_);
}

void TexturePainter::record(const Image& before, const QString& name) {
  const Image* now = document_.textures().find(texture_);
  if (!now) return;
  undo_.push(new TextureEditCommand(document_, name, texture_, before, *now));
  show_current();
}

void TexturePainter::fill() {
  Image* image = paintable();
  if (!image) return;
  const Image before = *image;
  fill_image(*image, brush_);
  document_.textures().touched(texture_);
  document_.notify_texture_changed(texture_);
  record(before, brush_.erase ? tr("Clear") : tr("Fill"));
}

void TexturePainter::clear() {
  Image* image = paintable();
  if (!image) return;
  const Image before = *image;
  clear_image(*image);
  document_.textures().touched(texture_);
  document_.notify_texture_changed(texture_);
  record(before, tr("Clear"));
}

void TexturePainter::new_texture(int size) {
  const int layer = document_.current_layer();
  if (!document_.layer(layer)) return;
  const std::string id = document_.textures().new_painted_id(document_.model_stem(), "painted");
  document_.textures().put(id, make_image(size, size, 255, 255, 255, 0), true);
  document_.edit_layer(layer, tr("New Texture"), [&](HighlightLayer& l) {
    l.texture = id;
    l.method = HighlightMethod::ProjectedTexture;
  });
  show_current();
}

void TexturePainter::new_texture_dialog() {
  if (!document_.layer(document_.current_layer())) return;
  bool ok = false;
  const QStringList sizes{"64", "128", "256", "512", "1024", "2048", "4096"};
  const QString chosen = QInputDialog::getItem(this, tr("New Texture"),
                                               tr("Size (pixels, square):"), sizes, 2, false, &ok);
  if (ok) new_texture(chosen.toInt());
}

bool TexturePainter::export_png(const QString& file) {
  const Image* image = document_.textures().find(texture_);
  if (!image) return false;
  try {
    write_png(*image, std::filesystem::path(file.toStdString()));
    return true;
  } catch (const InputError& error) {
    QMessageBox::warning(
        this, tr("Cannot export texture"),
        tr("%1\n\n%2")
            .arg(QString::fromStdString(error.file()), QString::fromStdString(error.detail())));
    return false;
  }
}

void TexturePainter::export_dialog() {
  if (texture_.empty()) return;
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Export Texture"), QString(), tr("PNG images (*.png)"));
  if (!file.isEmpty())
    export_png(file.endsWith(".png", Qt::CaseInsensitive) ? file : file + ".png");
}

}  // namespace glint::ui
