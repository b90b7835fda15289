#include "panels/texture_library_panel.hpp"

#include <filesystem>
#include <set>

#include <QFileDialog>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "glint/highlights/builtin_id.hpp"
#include "glint/mesh/error.hpp"
#include "glint/render/highlight_textures.hpp"

#include "document/studio_document.hpp"

namespace glint::ui {

QImage to_qimage(const Image& image) {
  if (image.width <= 0 || image.height <= 0) return {};
  return QImage(image.rgba.data(), image.width, image.height, image.width * 4,
                QImage::Format_RGBA8888)
      .copy();
}

Image from_qimage(const QImage& source) {
  const QImage rgba = source.convertToFormat(QImage::Format_RGBA8888);
  Image out = make_image(rgba.width(), rgba.height());
  for (int y = 0; y < rgba.height(); ++y)
    std::memcpy(out.pixel(0, y), rgba.constScanLine(y), std::size_t(rgba.width()) * 4);
  return out;
}

QImage texture_preview(const Image& image, int size) {
  QImage out(size, size, QImage::Format_ARGB32_Premultiplied);
  QPainter painter(&out);
  const int cell = std::max(4, size / 8);
  for (int y = 0; y < size; y += cell)
    for (int x = 0; x < size; x += cell)
      painter.fillRect(x, y, cell, cell,
                       ((x / cell + y / cell) % 2) ? QColor(58, 60, 66) : QColor(44, 46, 51));
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  // Drawn straight from the image's pixels: a copy of an 8192² import is 256 MB.
  if (image.width > 0 && image.height > 0)
    painter.drawImage(QRect(0, 0, size, size), QImage(image.rgba.data(), image.width, image.height,
                                                      image.width * 4, QImage::Format_RGBA8888));
  return out;
}

TextureLibraryPanel::TextureLibraryPanel(StudioDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 4, 4, 4);
  list_ = new QListWidget(this);
  list_->setViewMode(QListView::IconMode);
  list_->setIconSize({56, 56});
  list_->setGridSize({86, 84});
  list_->setResizeMode(QListView::Adjust);
  list_->setMovement(QListView::Static);
  list_->setWordWrap(true);
  list_->setToolTip(tr("Click a texture to use it on the current layer"));
  for (const std::string& name : builtin_texture_names()) {
    auto* item = new QListWidgetItem(
        QPixmap::fromImage(texture_preview(make_builtin_texture(name, 128), 56)),
        QString::fromStdString(name), list_);
    item->setData(Qt::UserRole, QString::fromStdString(builtin_id(name)));
  }
  builtin_count_ = list_->count();
  column->addWidget(list_, 1);
  auto* import = new QPushButton(tr("Import PNG…"), this);
  column->addWidget(import);
  connect(import, &QPushButton::clicked, this, &TextureLibraryPanel::import_dialog);
  connect(list_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { assign(item->data(Qt::UserRole).toString()); });
  connect(&document_, &StudioDocument::changed, this,
          &TextureLibraryPanel::refresh_document_textures);
  connect(&document_, &StudioDocument::texture_changed, this,
          &TextureLibraryPanel::refresh_thumbnail);
  connect(&document_, &StudioDocument::model_replaced, this, [this] {
    shown_ids_.clear();
    while (list_->count() > builtin_count_)
      delete list_->takeItem(builtin_count_);
    refresh_document_textures();
  });
  connect(&document_, &StudioDocument::changed, this, &TextureLibraryPanel::select_current);
  connect(&document_, &StudioDocument::current_layer_changed, this,
          &TextureLibraryPanel::select_current);
}

void TextureLibraryPanel::select_current() {
  const HighlightLayer* l = document_.layer(document_.current_layer());
  const QString id = l && l->method == HighlightMethod::ProjectedTexture
                         ? QString::fromStdString(l->texture)
                         : QString();
  const QSignalBlocker block(list_);
  for (int i = 0; i < list_->count(); ++i)
    if (!id.isEmpty() && list_->item(i)->data(Qt::UserRole).toString() == id) {
      list_->setCurrentItem(list_->item(i));
      return;
    }
  list_->clearSelection();
  list_->setCurrentItem(nullptr);
}

void TextureLibraryPanel::refresh_document_textures() {
  // The textures the document's layers use that are not built in, after the built-ins.
  std::set<std::string> ids;
  for (const HighlightLayer& l : document_.shown().layers)
    if (!TextureStore::is_builtin(l.texture)) ids.insert(l.texture);
  // Most edits (a drag, a slider) change no texture: nothing to redraw then.
  if (ids == shown_ids_ && list_->count() == builtin_count_ + int(ids.size())) return;
  shown_ids_ = ids;
  while (list_->count() > builtin_count_)
    delete list_->takeItem(builtin_count_);
  for (const std::string& id : ids) {
    const Image* image = document_.textures().find(id);
    QPixmap icon = image ? QPixmap::fromImage(texture_preview(*image, 56)) : QPixmap(56, 56);
    if (!image) icon.fill(QColor(120, 40, 40));
    auto* item = new QListWidgetItem(
        icon, QString::fromStdString(std::filesystem::path(id).stem().string()), list_);
    item->setData(Qt::UserRole, QString::fromStdString(id));
    item->setToolTip(image ? QString::fromStdString(id)
                           : QString::fromStdString(document_.textures().error(id)));
  }
}

void TextureLibraryPanel::refresh_thumbnail(const QString& id) {
  refresh_document_textures();
  for (int i = builtin_count_; i < list_->count(); ++i) {
    QListWidgetItem* item = list_->item(i);
    if (item->data(Qt::UserRole).toString() != id) continue;
    if (const Image* image = document_.textures().find(id.toStdString()))
      item->setIcon(QPixmap::fromImage(texture_preview(*image, 56)));
  }
}

void TextureLibraryPanel::assign(const QString& id) {
  const int layer = document_.current_layer();
  if (!document_.layer(layer)) return;
  const std::string texture = id.toStdString();
  document_.edit_layer(layer, tr("Change Texture"), [&](HighlightLayer& l) {
    l.texture = texture;
    l.method = HighlightMethod::ProjectedTexture;
  });
}

void TextureLibraryPanel::import_dialog() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Import Highlight Texture"), QString(),
                                                    tr("PNG images (*.png)"));
  if (!file.isEmpty()) import_file(file);
}

bool TextureLibraryPanel::import_file(const QString& file) {
  try {
    Image image = read_highlight_texture(std::filesystem::path(file.toStdString()));
    const std::string id =
        document_.textures().id_for_file(std::filesystem::path(file.toStdString()));
    document_.textures().put(id, std::move(image), false);
    assign(QString::fromStdString(id));
    document_.notify_texture_changed(id);  // the renderer and the thumbnail pick up a re-import
    return true;
  } catch (const InputError& error) {
    QMessageBox::warning(
        this, tr("Cannot import texture"),
        tr("%1\n\n%2")
            .arg(QString::fromStdString(error.file()), QString::fromStdString(error.detail())));
    return false;
  }
}

}  // namespace glint::ui
