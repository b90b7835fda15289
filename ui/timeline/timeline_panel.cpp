#include "timeline/timeline_panel.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "glint/character/clip_poses.hpp"

#include "document/studio_document.hpp"
#include "timeline/curve_view.hpp"
#include "timeline/dope_sheet.hpp"

namespace glint::ui {

TimelinePanel::TimelinePanel(StudioDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 2, 4, 2);
  column->setSpacing(2);
  auto* bar = new QHBoxLayout;
  bar->setSpacing(2);
  column->addLayout(bar);
  views_ = new QStackedWidget(this);
  sheet_ = new DopeSheet(document_, views_);
  curves_ = new CurveView(document_, *sheet_, views_);
  views_->addWidget(sheet_);
  views_->addWidget(curves_);
  column->addWidget(views_, 1);

  const auto action = [&](const QString& text, const QString& tip, const QKeySequence& key) {
    auto* a = new QAction(text, this);
    a->setToolTip(key.isEmpty() ? tip : QString("%1 (%2)").arg(tip, key.toString()));
    a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    auto* button = new QToolButton(this);
    button->setDefaultAction(a);
    button->setAutoRaise(true);
    button->setFocusPolicy(Qt::NoFocus);
    bar->addWidget(button);
    return a;
  };
  start_ = action(QString::fromUtf8("⇤"), tr("Jump to start"), QKeySequence(Qt::Key_Home));
  previous_key_ = action(QString::fromUtf8("◆◀"), tr("Previous key"), QKeySequence(Qt::Key_Down));
  previous_frame_ =
      action(QString::fromUtf8("◁"), tr("Previous frame"), QKeySequence(Qt::Key_Left));
  play_ = action(QString::fromUtf8("▶"), tr("Play / pause"), QKeySequence(Qt::Key_Space));
  // As wide playing as paused: the bar does not shift when the glyph changes.
  if (auto* button = qobject_cast<QToolButton*>(bar->itemAt(bar->count() - 1)->widget()))
    button->setFixedWidth(button->fontMetrics().horizontalAdvance(QString::fromUtf8("❚❚")) + 16);
  play_->setCheckable(true);
  next_frame_ = action(QString::fromUtf8("▷"), tr("Next frame"), QKeySequence(Qt::Key_Right));
  next_key_ = action(QString::fromUtf8("▶◆"), tr("Next key"), QKeySequence(Qt::Key_Up));
  end_ = action(QString::fromUtf8("⇥"), tr("Jump to end"), QKeySequence(Qt::Key_End));
  loop_ = action(QString::fromUtf8("⟳"), tr("Loop playback"), QKeySequence());
  loop_->setCheckable(true);
  loop_->setChecked(true);
  bar->addSpacing(8);
  auto_key_ = action(QString::fromUtf8("●"), tr("Auto-key: every edit keys what it changes"),
                     QKeySequence());
  auto_key_->setCheckable(true);
  auto_key_->setObjectName("AutoKey");
  // Red while recording, as in every animation package.
  if (auto* button = qobject_cast<QToolButton*>(bar->itemAt(bar->count() - 1)->widget()))
    button->setStyleSheet("QToolButton:checked { color: #ff4040; background: #4a2020; }");
  bar->addSpacing(8);

  const auto spin = [&](const QString& label, int lo, int hi) {
    bar->addWidget(new QLabel(label, this));
    auto* s = new QSpinBox(this);
    s->setRange(lo, hi);
    s->setKeyboardTracking(false);
    bar->addWidget(s);
    return s;
  };
  frame_ = spin(tr("Frame"), kTimelineMinFrame, kTimelineMaxFrame);
  frame_->setObjectName("CurrentFrame");
  bar->addSpacing(8);
  first_ = spin(tr("Start"), kTimelineMinFrame, kTimelineMaxFrame);
  first_->setObjectName("FirstFrame");
  last_ = spin(tr("End"), kTimelineMinFrame, kTimelineMaxFrame);
  last_->setObjectName("LastFrame");
  bar->addWidget(new QLabel(tr("fps"), this));
  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName("FrameRate");
  fps_->setRange(kTimelineMinFps, kTimelineMaxFps);
  fps_->setDecimals(3);
  fps_->setKeyboardTracking(false);
  bar->addWidget(fps_);
  bar->addSpacing(8);
  clip_label_ = new QLabel(tr("Clip"), this);
  bar->addWidget(clip_label_);
  clip_ = new QComboBox(this);
  clip_->setObjectName("Clip");
  clip_->setToolTip(
      tr("The character's animation clip: it plays from the first frame, and the "
         "shot's range becomes the clip's"));
  clip_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  bar->addWidget(clip_);
  bar->addStretch(1);
  curves_action_ =
      action(tr("Curves"), tr("Show the curves of the selected channels"), QKeySequence());
  curves_action_->setCheckable(true);
  connect(curves_action_, &QAction::toggled, this, &TimelinePanel::show_curves);

  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &TimelinePanel::tick);

  connect(start_, &QAction::triggered, this,
          [this] { document_.set_frame(document_.highlights().timeline.first); });
  connect(end_, &QAction::triggered, this,
          [this] { document_.set_frame(document_.highlights().timeline.last); });
  connect(previous_frame_, &QAction::triggered, this, [this] { step(-1); });
  connect(next_frame_, &QAction::triggered, this, [this] { step(1); });
  connect(previous_key_, &QAction::triggered, this, [this] { jump_to_key(-1); });
  connect(next_key_, &QAction::triggered, this, [this] { jump_to_key(1); });
  connect(play_, &QAction::triggered, this, [this](bool on) { on ? play() : pause(); });
  connect(auto_key_, &QAction::toggled, this, [this](bool on) {
    document_.set_auto_key(on);
    Q_EMIT status_message(on ? tr("Auto-key on: edits key what they change on this frame")
                             : tr("Auto-key off"));
  });
  connect(frame_, &QSpinBox::valueChanged, this, [this](int f) { document_.set_frame(f); });
  const auto set_range = [this] {
    const int first = first_->value();
    const int last = std::max(first, last_->value());
    const double fps = fps_->value();
    document_.edit_keys(tr("Change Frame Range"), [&](HighlightDocument& d) {
      d.timeline.first = first;
      d.timeline.last = last;
      d.timeline.fps = fps;
    });
    refresh();
  };
  connect(first_, &QSpinBox::valueChanged, this, set_range);
  connect(last_, &QSpinBox::valueChanged, this, set_range);
  connect(fps_, &QDoubleSpinBox::valueChanged, this, set_range);
  connect(clip_, &QComboBox::activated, this, [this](int index) {
    const std::string name = clip_->itemData(index).toString().toStdString();
    if (name == document_.highlights().timeline.clip) return;
    const SceneContents& scene = document_.model().scene;
    const std::optional<std::size_t> clip = find_clip(scene, name);
    document_.edit_keys(clip ? tr("Play Clip %1").arg(clip_->itemText(index)) : tr("Rest Pose"),
                        [&](HighlightDocument& d) {
                          if (clip)
                            d.timeline = timeline_for_clip(scene.clips[*clip], d.timeline);
                          else
                            d.timeline.clip.clear();
                        });
    refresh();
  });
  connect(&document_, &StudioDocument::changed, this, &TimelinePanel::refresh);
  connect(&document_, &StudioDocument::model_replaced, this, [this] {
    pause();
    refresh_clips();
  });
  refresh_clips();
  refresh();
}

void TimelinePanel::show_curves(bool on) {
  views_->setCurrentIndex(on ? 1 : 0);
  const QSignalBlocker block(curves_action_);
  curves_action_->setChecked(on);
}

QList<QAction*> TimelinePanel::transport_actions() const {
  return {play_, previous_frame_, next_frame_, previous_key_, next_key_, start_, end_, loop_};
}

void TimelinePanel::refresh() {
  const Timeline& t = document_.highlights().timeline;
  const QSignalBlocker a(frame_), b(first_), c(last_), d(fps_);
  frame_->setRange(t.first, t.last);
  frame_->setValue(t.current);
  first_->setValue(t.first);
  last_->setValue(t.last);
  fps_->setValue(t.fps);
  const QSignalBlocker e(clip_);
  const int at = clip_->findData(QString::fromStdString(t.clip));
  clip_->setCurrentIndex(at >= 0 ? at : 0);
  setEnabled(document_.has_model());
}

void TimelinePanel::refresh_clips() {
  const QSignalBlocker block(clip_);
  clip_->clear();
  const bool clips = document_.has_model() && !document_.model().scene.clips.empty();
  clip_label_->setVisible(clips);
  clip_->setVisible(clips);
  if (!clips) return;
  clip_->addItem(tr("Rest pose"), QString());
  for (const AnimationClip& c : document_.model().scene.clips)
    clip_->addItem(
        tr("%1 (%2 s)").arg(QString::fromStdString(c.name)).arg(c.duration_seconds(), 0, 'f', 2),
        QString::fromStdString(c.name));
}

void TimelinePanel::step(int frames) {
  const Timeline& t = document_.highlights().timeline;
  int next = t.current + frames;
  if (next > t.last) next = loop_->isChecked() ? t.first : t.last;
  if (next < t.first) next = loop_->isChecked() ? t.last : t.first;
  document_.set_frame(next);
}

void TimelinePanel::jump_to_key(int direction) {
  const HighlightDocument& d = document_.highlights();
  std::set<int> frames;
  for (const ChannelId& c : all_channels(d))
    for (int f : key_frames(d, c))
      frames.insert(f);
  const int now = d.timeline.current;
  if (direction > 0) {
    const auto next = frames.upper_bound(now);
    if (next != frames.end()) document_.set_frame(*next);
  } else {
    const auto at = frames.lower_bound(now);
    if (at != frames.begin()) document_.set_frame(*std::prev(at));
  }
}

bool TimelinePanel::playing() const {
  return timer_->isActive();
}

void TimelinePanel::play() {
  if (!document_.has_model()) return;
  const Timeline& t = document_.highlights().timeline;
  // From the start when at the end, as players do.
  if (t.current >= t.last) document_.set_frame(t.first);
  play_from_ = document_.frame();
  drawn_.clear();
  last_report_ = 0;
  clock_.start();
  timer_->start(std::max(1, int(500.0 / t.fps)));  // twice per frame: frames land on time
  play_->setChecked(true);
  play_->setText(QString::fromUtf8("❚❚"));
}

void TimelinePanel::pause() {
  timer_->stop();
  play_->setChecked(false);
  play_->setText(QString::fromUtf8("▶"));
}

void TimelinePanel::tick() {
  const Timeline& t = document_.highlights().timeline;
  // The frame the wall clock is at: frames the machine could not draw in time are skipped.
  const double elapsed = double(clock_.nsecsElapsed()) * 1e-9;
  long long frame = play_from_ + (long long)std::floor(elapsed * t.fps);
  if (frame > t.last) {
    if (!loop_->isChecked()) {
      document_.set_frame(t.last);
      pause();
      return;
    }
    const long long span = t.last - t.first + 1;
    frame = t.first + (frame - t.first) % span;
  }
  if (frame != document_.frame()) document_.set_frame(int(frame));
  const qint64 now = clock_.elapsed();
  if (now - last_report_ >= 500) {
    last_report_ = now;
    Q_EMIT playback_rate(t.fps, rate_shown());
  }
}

void TimelinePanel::frame_drawn() {
  if (!playing()) return;
  const qint64 now = clock_.elapsed();
  drawn_.push_back(now);
  while (!drawn_.empty() && drawn_.front() < now - 1000)
    drawn_.pop_front();
}

double TimelinePanel::rate_shown() const {
  if (drawn_.size() < 2) return 0;
  const double span = double(drawn_.back() - drawn_.front()) / 1000.0;
  return span > 0 ? double(drawn_.size() - 1) / span : 0;
}

}  // namespace glint::ui
