#pragma once
// The highlight layers of the document: add, remove, rename (double-click), reorder, hide
// (the check box) and solo. Selecting a layer makes it the one the tools and panels edit.

#include <vector>

#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QToolButton;

namespace glint::ui {

class StudioDocument;

class LayersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LayersPanel(StudioDocument& document, QWidget* parent = nullptr);
  static constexpr int kMaxLayers = 4;  // what the renderer draws at once

  void add_layer();
  void remove_layer();
  void move_layer(int by);
  void toggle_solo();
  QListWidget* list() const { return list_; }
  // Layers whose region holds no lit, visible maximum for the current light and view: they
  // stay in the list, selectable, marked "no lit point".
  void set_unlit(std::vector<bool> unlit);
  bool unlit(int index) const {
    return index >= 0 && index < int(unlit_.size()) && unlit_[std::size_t(index)];
  }

 private:
  void refresh();
  void item_changed(QListWidgetItem* item);

  StudioDocument& document_;
  QListWidget* list_;
  QToolButton *add_, *remove_, *up_, *down_, *solo_;
  bool refreshing_ = false;
  std::vector<bool> unlit_;
};

}  // namespace glint::ui
