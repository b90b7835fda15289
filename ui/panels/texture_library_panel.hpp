#pragma once
// The highlight textures to pick from: the built-in shapes as thumbnails, the document's painted
// and imported textures, and PNG import. Clicking a thumbnail gives it to the current layer.

#include <set>
#include <string>

#include <QImage>
#include <QWidget>

#include "glint/render/image.hpp"

class QListWidget;

namespace glint::ui {

class StudioDocument;

QImage to_qimage(const Image& image);
Image from_qimage(const QImage& image);
// The texture over a dark checkerboard, as the thumbnails and the painter show it.
QImage texture_preview(const Image& image, int size);

class TextureLibraryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit TextureLibraryPanel(StudioDocument& document, QWidget* parent = nullptr);
  // Reads a PNG and gives it to the current layer; on failure shows why and changes nothing.
  bool import_file(const QString& file);
  void import_dialog();
  QListWidget* list() const { return list_; }

 private:
  void refresh_document_textures();
  void refresh_thumbnail(const QString& id);
  void assign(const QString& id);
  // The current layer's texture is the selected item (none without a layer), so a new document
  // never shows the previous one's choice.
  void select_current();

  StudioDocument& document_;
  QListWidget* list_;
  int builtin_count_ = 0;
  std::set<std::string> shown_ids_;
};

}  // namespace glint::ui
