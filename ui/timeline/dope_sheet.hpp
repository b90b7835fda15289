#pragma once
// The timeline's dope sheet: a frame ruler with the current-frame cursor (click or drag to scrub)
// over one row per keyed thing — the light, the camera, each layer (a triangle expands it into
// its keyed channels) — with a diamond per key. Click a key to select it (Shift adds), drag on
// empty space to box-select, drag selected keys to move them (Esc cancels), Delete removes them,
// Ctrl+C / Ctrl+V copy them and paste them at the current frame, the context menu sets their
// interpolation. Ctrl+wheel zooms the frames, Shift+wheel pans them. Every change is one undo step.

#include <optional>
#include <vector>

#include <QPoint>
#include <QWidget>

#include "glint/shot/document_keys.hpp"

namespace glint::ui {

class StudioDocument;

class DopeSheet : public QWidget {
  Q_OBJECT

 public:
  explicit DopeSheet(StudioDocument& document, QWidget* parent = nullptr);

  struct Row {
    QString label;
    std::vector<ChannelId> channels;
    int depth = 0;
    std::uint32_t layer = 0;  // a layer's summary row: its id
    bool expandable = false;
  };
  const std::vector<Row>& rows() const { return rows_; }
  const std::vector<KeyRef>& selection() const { return selection_; }
  void set_selection(std::vector<KeyRef> keys);
  void select_all();

  // Geometry, in widget pixels: the x of a frame, the frame under an x, a row's top.
  double x_of(double frame) const;
  int frame_at(double x) const;
  int row_top(int row) const;
  static constexpr int kRulerHeight = 22;
  static constexpr int kRowHeight = 18;
  static constexpr int kLabelWidth = 150;

  void delete_selected();
  void copy_selected();
  void paste();
  void set_selected_interpolation(Interpolation interpolation);

  QSize sizeHint() const override { return {800, 160}; }

 Q_SIGNALS:
  void selection_changed();

 protected:
  bool event(QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  enum class Drag { None, Scrub, Box, Move };
  void rebuild();
  std::vector<KeyRef> keys_of(const Row& row, int frame) const;
  std::vector<int> frames_of(const Row& row) const;
  bool selected(const KeyRef& key) const;
  // The keys drawn under a point (a diamond of a row), or none.
  std::optional<std::pair<int, int>> key_at(const QPoint& p) const;  // row, frame
  int row_at(int y) const;
  void fit_if_needed();

  StudioDocument& document_;
  std::vector<Row> rows_;
  std::vector<std::uint32_t> expanded_;  // layer ids
  std::vector<KeyRef> selection_;
  // Copied keys and the document they were copied from.
  std::vector<KeyRef> clipboard_;
  std::unique_ptr<HighlightDocument> clipboard_source_;
  double view_first_ = 1, view_last_ = 120;
  int fitted_first_ = 0, fitted_last_ = 0;
  Drag drag_ = Drag::None;
  QPoint press_, now_;
  std::vector<KeyRef> box_base_;
};

}  // namespace glint::ui
