#pragma once
// The timeline's curve view: the value of number channels against the frame — the channels of
// the keys selected in the dope sheet, else every keyed number channel of the current layer —
// with the keys as points and, for smooth keys, their automatic tangents. Drag a key to change
// its value and frame (one undo step; Esc cancels); the curves show where the interpolation goes.

#include <optional>
#include <vector>

#include <QWidget>

#include "glint/shot/document_keys.hpp"

namespace glint::ui {

class DopeSheet;
class StudioDocument;

class CurveView : public QWidget {
  Q_OBJECT

 public:
  CurveView(StudioDocument& document, DopeSheet& sheet, QWidget* parent = nullptr);

  // The channels drawn, in drawing order.
  const std::vector<ChannelId>& channels() const { return channels_; }
  // Pixel mapping of the last paint (frame, value) ↔ (x, y).
  QPointF to_screen(double frame, double value) const;
  double value_at(double y) const;
  double frame_at(double x) const;

  QSize sizeHint() const override { return {800, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void refresh();
  void fit_values();
  const Track<double>* track(const ChannelId& channel) const;

  StudioDocument& document_;
  DopeSheet& sheet_;
  std::vector<ChannelId> channels_;
  double low_ = -1, high_ = 1;  // the values shown
  struct Grab {
    KeyRef key;
    double value = 0;  // while dragged
    int frame = 0;
  };
  std::optional<Grab> grab_;
};

}  // namespace glint::ui
