#pragma once
// The Timeline dock: transport (start, previous key, previous frame, play/pause, next frame,
// next key, end, loop), the auto-key record button, the current frame and the shot's start, end
// and rate, the clip a character plays (its range becomes the shot's), and the dope sheet (or the
// curve view) under them. Playback runs at the document's rate on the wall clock and drops frames
// the machine cannot draw in time; rate_shown() is what it really managed. The actions carry the
// shortcuts (Space, ←/→, ↑/↓, Home/End) for the main window's menu.

#include <deque>

#include <QElapsedTimer>
#include <QWidget>

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QStackedWidget;
class QTimer;
class QToolButton;

namespace glint::ui {

class CurveView;
class DopeSheet;
class StudioDocument;

class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TimelinePanel(StudioDocument& document, QWidget* parent = nullptr);

  DopeSheet* dope_sheet() const { return sheet_; }
  CurveView* curve_view() const { return curves_; }
  // Shows the curve view instead of the dope sheet.
  void show_curves(bool on);
  QList<QAction*> transport_actions() const;
  QAction* auto_key_action() const { return auto_key_; }
  QAction* play_action() const { return play_; }

  bool playing() const;
  void play();
  void pause();
  // Frames per second actually drawn during playback over the last second.
  double rate_shown() const;
  // The viewport drew a frame (playback counts them).
  void frame_drawn();

  void step(int frames);
  void jump_to_key(int direction);  // +1 next, −1 previous

 Q_SIGNALS:
  void playback_rate(double target, double shown);  // while playing, about every half second
  void status_message(const QString& message);

 private:
  void refresh();
  void refresh_clips();
  void tick();

  StudioDocument& document_;
  DopeSheet* sheet_;
  CurveView* curves_;
  QStackedWidget* views_;
  QSpinBox *frame_, *first_, *last_;
  QDoubleSpinBox* fps_;
  QLabel* clip_label_;
  QComboBox* clip_;
  QAction *play_, *loop_, *auto_key_, *start_, *end_, *previous_frame_, *next_frame_,
      *previous_key_, *next_key_, *curves_action_;
  QTimer* timer_;
  QElapsedTimer clock_;
  int play_from_ = 1;
  std::deque<qint64> drawn_;
  qint64 last_report_ = 0;
};

}  // namespace glint::ui
