#include "timeline/dope_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>

#include "document/studio_document.hpp"

namespace glint::ui {

namespace {

constexpr int kDiamond = 5;  // half the diamond's size, pixels
constexpr int kMargin = 12;  // right of the last frame

// A ruler step (in frames) that keeps labels about 60 pixels apart.
int label_step(double pixels_per_frame) {
  for (int step : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 100000})
    if (step * pixels_per_frame >= 60) return step;
  return 1000000;
}

}  // namespace

DopeSheet::DopeSheet(StudioDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumHeight(kRulerHeight + 3 * kRowHeight);
  connect(&document_, &StudioDocument::changed, this, &DopeSheet::rebuild);
  connect(&document_, &StudioDocument::model_replaced, this, [this] {
    selection_.clear();
    expanded_.clear();
    fitted_first_ = fitted_last_ = 0;
    rebuild();
  });
  rebuild();
}

void DopeSheet::fit_if_needed() {
  const Timeline& t = document_.highlights().timeline;
  if (t.first == fitted_first_ && t.last == fitted_last_) return;
  fitted_first_ = t.first;
  fitted_last_ = t.last;
  view_first_ = t.first;
  view_last_ = std::max(t.last, t.first + 1);
}

void DopeSheet::rebuild() {
  fit_if_needed();
  const HighlightDocument& d = document_.highlights();
  rows_.clear();
  rows_.push_back({tr("Light"), {ChannelId::light()}, 0, 0, false});
  rows_.push_back({tr("Camera"), {ChannelId::camera()}, 0, 0, false});
  for (const HighlightLayer& l : d.layers) {
    Row layer{QString::fromStdString(l.name), {}, 0, l.id, false};
    std::vector<Row> children;
    for (const ChannelId& c : layer_channel_ids(l)) {
      if (!has_keys(d, c)) continue;
      layer.channels.push_back(c);
      QString label = QString::fromStdString(channel_label(d, c));
      label = label.mid(label.indexOf(QString::fromUtf8(" · ")) + 3);
      children.push_back({label, {c}, 1, 0, false});
    }
    layer.expandable = !children.empty();
    rows_.push_back(layer);
    if (std::find(expanded_.begin(), expanded_.end(), l.id) != expanded_.end())
      rows_.insert(rows_.end(), children.begin(), children.end());
  }
  // Keys that no longer exist leave the selection.
  const std::size_t before = selection_.size();
  std::erase_if(selection_, [&](const KeyRef& k) { return !key_interpolation(d, k).has_value(); });
  if (selection_.size() != before) Q_EMIT selection_changed();
  setMinimumHeight(kRulerHeight + int(std::min<std::size_t>(rows_.size(), 6)) * kRowHeight);
  update();
}

double DopeSheet::x_of(double frame) const {
  const double span = std::max(1e-6, view_last_ - view_first_);
  const double ppf = double(width() - kLabelWidth - 2 * kMargin) / span;
  return kLabelWidth + kMargin + (frame - view_first_) * ppf;
}

int DopeSheet::frame_at(double x) const {
  const double span = std::max(1e-6, view_last_ - view_first_);
  const double ppf = double(width() - kLabelWidth - 2 * kMargin) / span;
  return int(std::lround(view_first_ + (x - kLabelWidth - kMargin) / std::max(1e-6, ppf)));
}

int DopeSheet::row_top(int row) const {
  return kRulerHeight + row * kRowHeight;
}

int DopeSheet::row_at(int y) const {
  if (y < kRulerHeight) return -1;
  const int row = (y - kRulerHeight) / kRowHeight;
  return row < int(rows_.size()) ? row : -1;
}

std::vector<KeyRef> DopeSheet::keys_of(const Row& row, int frame) const {
  std::vector<KeyRef> out;
  for (const ChannelId& c : row.channels)
    if (key_interpolation(document_.highlights(), {c, frame})) out.push_back({c, frame});
  return out;
}

std::vector<int> DopeSheet::frames_of(const Row& row) const {
  std::set<int> frames;
  for (const ChannelId& c : row.channels)
    for (int f : key_frames(document_.highlights(), c))
      frames.insert(f);
  return {frames.begin(), frames.end()};
}

bool DopeSheet::selected(const KeyRef& key) const {
  return std::find(selection_.begin(), selection_.end(), key) != selection_.end();
}

std::optional<std::pair<int, int>> DopeSheet::key_at(const QPoint& p) const {
  const int row = row_at(p.y());
  if (row < 0) return std::nullopt;
  for (int f : frames_of(rows_[std::size_t(row)]))
    if (std::abs(x_of(f) - p.x()) <= kDiamond + 1) return std::make_pair(row, f);
  return std::nullopt;
}

void DopeSheet::set_selection(std::vector<KeyRef> keys) {
  selection_ = std::move(keys);
  update();
  Q_EMIT selection_changed();
}

void DopeSheet::select_all() {
  std::vector<KeyRef> all;
  const HighlightDocument& d = document_.highlights();
  for (const ChannelId& c : all_channels(d))
    for (int f : key_frames(d, c))
      all.push_back({c, f});
  set_selection(std::move(all));
}

void DopeSheet::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPalette& pal = palette();
  p.fillRect(rect(), pal.base());
  const Timeline& t = document_.highlights().timeline;
  // Outside the shot's range: darker.
  const double x0 = x_of(t.first), x1 = x_of(t.last);
  p.fillRect(QRectF(kLabelWidth, 0, std::max(0.0, x0 - kLabelWidth), height()),
             pal.alternateBase());
  p.fillRect(QRectF(x1, 0, std::max(0.0, width() - x1), height()), pal.alternateBase());
  // Rows.
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const QRect band(0, row_top(int(r)), width(), kRowHeight);
    if (r % 2) p.fillRect(band, pal.alternateBase().color().lighter(104));
    QString label = row.label;
    if (row.expandable) {
      const bool open = std::find(expanded_.begin(), expanded_.end(), row.layer) != expanded_.end();
      label = (open ? QString::fromUtf8("▾ ") : QString::fromUtf8("▸ ")) + label;
    } else if (row.layer) {
      label = "   " + label;
    }
    p.setPen(pal.text().color());
    p.drawText(QRect(6 + 14 * row.depth, band.top(), kLabelWidth - 8, kRowHeight),
               Qt::AlignVCenter | Qt::AlignLeft, label);
  }
  p.setPen(pal.mid().color());
  p.drawLine(kLabelWidth, 0, kLabelWidth, height());
  // Ruler.
  const QRect ruler(kLabelWidth, 0, width() - kLabelWidth, kRulerHeight);
  p.fillRect(ruler, pal.window());
  const double ppf = (x_of(view_first_ + 1) - x_of(view_first_));
  const int step = label_step(ppf);
  const int start = int(std::floor(view_first_ / step)) * step;
  for (int f = start; f <= view_last_ + step; f += step) {
    const double x = x_of(f);
    if (x < kLabelWidth) continue;
    p.setPen(pal.mid().color());
    p.drawLine(QPointF(x, kRulerHeight - 6), QPointF(x, height()));
    p.setPen(pal.text().color());
    p.drawText(QRectF(x - 30, 2, 60, kRulerHeight - 6), Qt::AlignCenter, QString::number(f));
  }
  // Keys.
  const int delta = drag_ == Drag::Move ? frame_at(now_.x()) - frame_at(press_.x()) : 0;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const double y = row_top(int(r)) + kRowHeight / 2.0;
    for (int f : frames_of(rows_[r])) {
      const std::vector<KeyRef> keys = keys_of(rows_[r], f);
      const bool on =
          std::any_of(keys.begin(), keys.end(), [&](const KeyRef& k) { return selected(k); });
      const double x = x_of(f + (on ? delta : 0));
      if (x < kLabelWidth) continue;
      QPainterPath diamond;
      diamond.moveTo(x, y - kDiamond);
      diamond.lineTo(x + kDiamond, y);
      diamond.lineTo(x, y + kDiamond);
      diamond.lineTo(x - kDiamond, y);
      diamond.closeSubpath();
      p.fillPath(diamond, on ? QColor(255, 170, 40)
                             : (rows_[r].depth ? QColor(200, 200, 200) : QColor(235, 235, 235)));
      p.setPen(QPen(QColor(30, 30, 30), 1));
      p.drawPath(diamond);
    }
  }
  // The current frame.
  const double xc = x_of(document_.frame());
  p.setPen(QPen(QColor(70, 140, 255), 2));
  p.drawLine(QPointF(xc, 0), QPointF(xc, height()));
  const QRectF tag(xc - 18, 2, 36, kRulerHeight - 6);
  p.fillRect(tag, QColor(70, 140, 255));
  p.setPen(Qt::white);
  p.drawText(tag, Qt::AlignCenter, QString::number(document_.frame()));
  // The selection box.
  if (drag_ == Drag::Box) {
    p.setPen(QPen(QColor(255, 170, 40), 1, Qt::DashLine));
    p.setBrush(QColor(255, 170, 40, 40));
    p.drawRect(QRect(press_, now_).normalized());
  }
}

void DopeSheet::mousePressEvent(QMouseEvent* event) {
  press_ = now_ = event->pos();
  if (event->button() != Qt::LeftButton) return;
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  if (event->pos().x() >= kLabelWidth && event->pos().y() < kRulerHeight) {
    drag_ = Drag::Scrub;
    document_.set_frame(frame_at(event->pos().x()));
    return;
  }
  const int row = row_at(event->pos().y());
  if (event->pos().x() < kLabelWidth) {
    // A layer's label: expand or collapse its channels.
    if (row >= 0 && rows_[std::size_t(row)].expandable) {
      const std::uint32_t id = rows_[std::size_t(row)].layer;
      const auto at = std::find(expanded_.begin(), expanded_.end(), id);
      if (at == expanded_.end())
        expanded_.push_back(id);
      else
        expanded_.erase(at);
      rebuild();
    }
    return;
  }
  if (const auto hit = key_at(event->pos())) {
    const std::vector<KeyRef> keys = keys_of(rows_[std::size_t(hit->first)], hit->second);
    const bool was = std::any_of(keys.begin(), keys.end(), [&](auto& k) { return selected(k); });
    std::vector<KeyRef> next = shift || was ? selection_ : std::vector<KeyRef>{};
    if (shift && was) {
      std::erase_if(next, [&](const KeyRef& k) {
        return std::find(keys.begin(), keys.end(), k) != keys.end();
      });
    } else {
      for (const KeyRef& k : keys)
        if (std::find(next.begin(), next.end(), k) == next.end()) next.push_back(k);
    }
    set_selection(std::move(next));
    if (!(shift && was)) drag_ = Drag::Move;
    return;
  }
  drag_ = Drag::Box;
  box_base_ = shift ? selection_ : std::vector<KeyRef>{};
  set_selection(box_base_);
}

void DopeSheet::mouseMoveEvent(QMouseEvent* event) {
  now_ = event->pos();
  if (drag_ == Drag::Scrub) {
    document_.set_frame(frame_at(event->pos().x()));
  } else if (drag_ == Drag::Box) {
    const QRect box = QRect(press_, now_).normalized();
    std::vector<KeyRef> next = box_base_;
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const int y = row_top(int(r)) + kRowHeight / 2;
      if (y < box.top() || y > box.bottom()) continue;
      for (int f : frames_of(rows_[r])) {
        const double x = x_of(f);
        if (x < box.left() || x > box.right()) continue;
        for (const KeyRef& k : keys_of(rows_[r], f))
          if (std::find(next.begin(), next.end(), k) == next.end()) next.push_back(k);
      }
    }
    selection_ = std::move(next);
    Q_EMIT selection_changed();
  }
  update();
}

void DopeSheet::mouseReleaseEvent(QMouseEvent* event) {
  now_ = event->pos();
  const Drag drag = drag_;
  drag_ = Drag::None;
  if (drag == Drag::Move) {
    const int delta = frame_at(now_.x()) - frame_at(press_.x());
    if (delta != 0 && !selection_.empty()) {
      std::vector<KeyRef> moved;
      const std::vector<KeyRef> keys = selection_;
      document_.edit_keys(tr("Move Keys"),
                          [&](HighlightDocument& d) { moved = move_keys(d, keys, delta); });
      set_selection(std::move(moved));
    }
  }
  update();
}

bool DopeSheet::event(QEvent* event) {
  // The sheet's own keys win over the window's shortcuts (Delete removes a layer elsewhere).
  if (event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->matches(QKeySequence::Copy) || key->matches(QKeySequence::Paste)
        || key->matches(QKeySequence::SelectAll)
        || ((key->key() == Qt::Key_Delete || key->key() == Qt::Key_Backspace
             || key->key() == Qt::Key_X || key->key() == Qt::Key_Escape)
            && key->modifiers() == Qt::NoModifier)) {
      event->accept();
      return true;
    }
  }
  return QWidget::event(event);
}

void DopeSheet::keyPressEvent(QKeyEvent* event) {
  if (event->matches(QKeySequence::Copy)) {
    copy_selected();
  } else if (event->matches(QKeySequence::Paste)) {
    paste();
  } else if (event->matches(QKeySequence::SelectAll)) {
    select_all();
  } else if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace
             || event->key() == Qt::Key_X) {
    delete_selected();
  } else if (event->key() == Qt::Key_Escape) {
    if (drag_ == Drag::Move || drag_ == Drag::Box) {
      if (drag_ == Drag::Box) selection_ = box_base_;
      drag_ = Drag::None;  // the keys stay where they were
      update();
    } else {
      set_selection({});
    }
  } else {
    QWidget::keyPressEvent(event);
  }
}

void DopeSheet::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  const double span = view_last_ - view_first_;
  if (event->modifiers() & Qt::ControlModifier) {
    const double at = view_first_
                      + (event->position().x() - x_of(view_first_))
                            / std::max(1e-6, x_of(view_first_ + 1) - x_of(view_first_));
    const double scale = std::pow(0.85, steps);
    const double next = std::clamp(span * scale, 4.0, 2.0e6);
    view_first_ = at - (at - view_first_) * next / span;
    view_last_ = view_first_ + next;
  } else if (event->modifiers() & Qt::ShiftModifier) {
    view_first_ -= steps * span * 0.1;
    view_last_ -= steps * span * 0.1;
  } else {
    event->ignore();
    return;
  }
  update();
  event->accept();
}

void DopeSheet::contextMenuEvent(QContextMenuEvent* event) {
  if (const auto hit = key_at(event->pos())) {
    const std::vector<KeyRef> keys = keys_of(rows_[std::size_t(hit->first)], hit->second);
    if (!std::any_of(keys.begin(), keys.end(), [&](auto& k) { return selected(k); }))
      set_selection(keys);
  }
  QMenu menu(this);
  QMenu* interpolation = menu.addMenu(tr("Interpolation"));
  for (Interpolation i : {Interpolation::Constant, Interpolation::Linear, Interpolation::Smooth,
                          Interpolation::Ease}) {
    static const char* names[] = {"Constant", "Linear", "Smooth (clamped)", "Ease In and Out"};
    QAction* a = interpolation->addAction(tr(names[int(i)]), this,
                                          [this, i] { set_selected_interpolation(i); });
    a->setEnabled(!selection_.empty());
  }
  menu.addSeparator();
  menu.addAction(tr("Copy Keys"), QKeySequence::Copy, this, &DopeSheet::copy_selected)
      ->setEnabled(!selection_.empty());
  menu.addAction(tr("Paste Keys at Frame %1").arg(document_.frame()), QKeySequence::Paste, this,
                 &DopeSheet::paste)
      ->setEnabled(!clipboard_.empty());
  menu.addAction(tr("Delete Keys"), QKeySequence::Delete, this, &DopeSheet::delete_selected)
      ->setEnabled(!selection_.empty());
  menu.addAction(tr("Select All Keys"), QKeySequence::SelectAll, this, &DopeSheet::select_all);
  menu.exec(event->globalPos());
}

void DopeSheet::delete_selected() {
  if (selection_.empty()) return;
  const std::vector<KeyRef> keys = selection_;
  document_.edit_keys(tr("Delete Keys"), [&](HighlightDocument& d) {
    for (const KeyRef& k : keys)
      remove_key(d, k);
  });
  set_selection({});
}

void DopeSheet::copy_selected() {
  if (selection_.empty()) return;
  clipboard_ = selection_;
  clipboard_source_ = std::make_unique<HighlightDocument>(document_.highlights());
}

void DopeSheet::paste() {
  if (clipboard_.empty() || !clipboard_source_) return;
  int earliest = clipboard_.front().frame;
  for (const KeyRef& k : clipboard_)
    earliest = std::min(earliest, k.frame);
  const int delta = document_.frame() - earliest;
  std::vector<KeyRef> pasted;
  document_.edit_keys(tr("Paste Keys"), [&](HighlightDocument& d) {
    pasted = paste_keys(d, *clipboard_source_, clipboard_, delta);
  });
  set_selection(std::move(pasted));
}

void DopeSheet::set_selected_interpolation(Interpolation interpolation) {
  if (selection_.empty()) return;
  const std::vector<KeyRef> keys = selection_;
  document_.edit_keys(tr("Set Interpolation"),
                      [&](HighlightDocument& d) { set_interpolation(d, keys, interpolation); });
}

}  // namespace glint::ui
