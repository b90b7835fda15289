#include "timeline/curve_view.hpp"

#include <algorithm>
#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include "glint/shot/document_channels.hpp"

#include "document/studio_document.hpp"
#include "timeline/dope_sheet.hpp"

namespace glint::ui {

namespace {

constexpr int kLeft = DopeSheet::kLabelWidth;  // frames line up with the dope sheet's
constexpr int kMargin = 12;
constexpr int kTop = 10, kBottom = 10;
constexpr double kPick = 6;

const QColor kColors[] = {QColor(230, 90, 80),  QColor(100, 200, 90),  QColor(90, 150, 240),
                          QColor(230, 190, 70), QColor(190, 110, 220), QColor(80, 200, 200)};

double period_of(const ChannelId& c) {
  return c.kind == ChannelId::Kind::Layer && channel_info(c.channel).angle ? 360 : 0;
}

// The automatic slope (value per frame) a key leaves with, as the evaluation uses it.
double key_slope(const Track<double>& t, std::size_t i) {
  if (t[i].interpolation == Interpolation::Constant || t[i].interpolation == Interpolation::Ease)
    return 0;
  if (t[i].interpolation == Interpolation::Linear) {
    if (i + 1 >= t.size()) return 0;
    return (t[i + 1].value - t[i].value) / double(t[i + 1].frame - t[i].frame);
  }
  if (i == 0 || i + 1 >= t.size()) return 0;
  return clamped_slope(t[i - 1].frame, t[i - 1].value, t[i].frame, t[i].value, t[i + 1].frame,
                       t[i + 1].value);
}

}  // namespace

CurveView::CurveView(StudioDocument& document, DopeSheet& sheet, QWidget* parent)
    : QWidget(parent), document_(document), sheet_(sheet) {
  setFocusPolicy(Qt::StrongFocus);
  connect(&document_, &StudioDocument::changed, this, &CurveView::refresh);
  connect(&document_, &StudioDocument::current_layer_changed, this, &CurveView::refresh);
  connect(&sheet_, &DopeSheet::selection_changed, this, &CurveView::refresh);
  refresh();
}

const Track<double>* CurveView::track(const ChannelId& c) const {
  const HighlightLayer* l = find_layer(document_.highlights(), c.layer);
  return l && c.kind == ChannelId::Kind::Layer ? &l->keys[c.channel] : nullptr;
}

void CurveView::refresh() {
  channels_.clear();
  const auto add = [&](const ChannelId& c) {
    const Track<double>* t = track(c);
    if (t && !t->empty() && std::find(channels_.begin(), channels_.end(), c) == channels_.end())
      channels_.push_back(c);
  };
  for (const KeyRef& k : sheet_.selection())
    add(k.channel);
  if (channels_.empty())
    if (const HighlightLayer* l = document_.layer(document_.current_layer()))
      for (const ChannelId& c : layer_channel_ids(*l))
        add(c);
  if (!grab_) fit_values();
  update();
}

void CurveView::fit_values() {
  double lo = 1e300, hi = -1e300;
  const Timeline& tl = document_.highlights().timeline;
  for (const ChannelId& c : channels_) {
    const Track<double>& t = *track(c);
    for (int f = tl.first; f <= tl.last; f += std::max(1, tl.frame_count() / 400)) {
      const double v = evaluate_scalar(t, f, 0, period_of(c));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    for (const auto& k : t) {
      lo = std::min(lo, k.value);
      hi = std::max(hi, k.value);
    }
  }
  if (lo > hi) lo = -1, hi = 1;
  const double pad = std::max(1e-3, (hi - lo) * 0.1);
  low_ = lo - pad;
  high_ = hi + pad;
}

QPointF CurveView::to_screen(double frame, double value) const {
  const double y =
      kTop + (high_ - value) / std::max(1e-12, high_ - low_) * double(height() - kTop - kBottom);
  return {sheet_.x_of(frame), y};
}

double CurveView::value_at(double y) const {
  return high_ - (y - kTop) / std::max(1.0, double(height() - kTop - kBottom)) * (high_ - low_);
}

double CurveView::frame_at(double x) const {
  return sheet_.frame_at(x);
}

void CurveView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPalette& pal = palette();
  p.fillRect(rect(), pal.base());
  // Value grid with labels.
  const double span = high_ - low_;
  const double raw = span / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
  for (double v = std::ceil(low_ / step) * step; v <= high_; v += step) {
    const double y = to_screen(0, v).y();
    p.setPen(pal.mid().color());
    p.drawLine(QPointF(kLeft, y), QPointF(width(), y));
    p.setPen(pal.text().color());
    p.drawText(QRectF(kLeft - 60, y - 8, 56, 16), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(v, 'g', 4));
  }
  const Timeline& tl = document_.highlights().timeline;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const ChannelId& c = channels_[i];
    Track<double> t = *track(c);
    if (grab_ && grab_->key.channel == c) {
      // The dragged key where the mouse has it.
      std::erase_if(t, [&](const auto& k) { return k.frame == grab_->key.frame; });
      const auto old = key_interpolation(document_.highlights(), grab_->key);
      set_key(t, {grab_->frame, grab_->value, old.value_or(Interpolation::Smooth)});
    }
    const QColor color = kColors[i % std::size(kColors)];
    QPainterPath curve;
    const double x0 = std::max<double>(kLeft, sheet_.x_of(tl.first));
    const double x1 = std::min<double>(width() - kMargin, sheet_.x_of(tl.last));
    for (double x = x0; x <= x1; x += 2) {
      const double f = tl.first
                       + (x - sheet_.x_of(tl.first))
                             / std::max(1e-9, sheet_.x_of(tl.first + 1) - sheet_.x_of(tl.first));
      const QPointF q = to_screen(f, evaluate_scalar(t, f, 0, period_of(c)));
      if (x == x0)
        curve.moveTo(q);
      else
        curve.lineTo(q);
    }
    p.setPen(QPen(color, 1.6));
    p.setBrush(Qt::NoBrush);
    p.drawPath(curve);
    for (std::size_t k = 0; k < t.size(); ++k) {
      const QPointF q = to_screen(t[k].frame, t[k].value);
      if (t[k].interpolation == Interpolation::Smooth) {
        // The automatic tangent, three frames either side.
        const double m = key_slope(t, k);
        p.setPen(QPen(color.lighter(130), 1, Qt::DashLine));
        p.drawLine(to_screen(t[k].frame - 3, t[k].value - 3 * m),
                   to_screen(t[k].frame + 3, t[k].value + 3 * m));
      }
      p.setPen(QPen(Qt::black, 1));
      p.setBrush(color);
      p.drawEllipse(q, 4, 4);
    }
    // The channel's own name when every curve is one layer's, else with the layer's.
    QString label = QString::fromStdString(channel_label(document_.highlights(), c));
    const bool one_layer = std::all_of(channels_.begin(), channels_.end(),
                                       [&](const ChannelId& o) { return o.layer == c.layer; });
    if (one_layer) label = label.mid(label.indexOf(QString::fromUtf8(" · ")) + 3);
    p.setPen(color);
    const QRectF box(6, 4 + 16 * double(i), kLeft - 70, 16);
    p.drawText(box, Qt::AlignLeft | Qt::AlignVCenter,
               p.fontMetrics().elidedText(label, Qt::ElideRight, int(box.width())));
  }
  const double xc = sheet_.x_of(document_.frame());
  p.setPen(QPen(QColor(70, 140, 255), 2));
  p.drawLine(QPointF(xc, 0), QPointF(xc, height()));
  if (channels_.empty()) {
    p.setPen(pal.text().color());
    p.drawText(rect(), Qt::AlignCenter,
               tr("No keyed number channel: select keys in the dope sheet, or key the layer (I)"));
  }
}

void CurveView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  for (const ChannelId& c : channels_)
    for (const auto& k : *track(c)) {
      const QPointF q = to_screen(k.frame, k.value);
      if (std::hypot(q.x() - event->position().x(), q.y() - event->position().y()) <= kPick) {
        grab_ = Grab{{c, k.frame}, k.value, k.frame};
        return;
      }
    }
  // Elsewhere: the current frame, as on the ruler.
  document_.set_frame(int(frame_at(event->position().x())));
}

void CurveView::mouseMoveEvent(QMouseEvent* event) {
  if (!grab_) {
    if (event->buttons() & Qt::LeftButton)
      document_.set_frame(int(frame_at(event->position().x())));
    return;
  }
  grab_->value = value_at(event->position().y());
  grab_->frame = int(frame_at(event->position().x()));
  if (event->modifiers() & Qt::ShiftModifier) grab_->frame = grab_->key.frame;  // value only
  update();
}

void CurveView::mouseReleaseEvent(QMouseEvent*) {
  if (!grab_) return;
  const Grab g = *grab_;
  grab_.reset();
  const ChannelId c = g.key.channel;
  const LayerChannelInfo& info = channel_info(c.channel);
  const double value = std::clamp(g.value, info.min, info.max);
  document_.edit_keys(tr("Move Key"), [&](HighlightDocument& d) {
    const std::vector<KeyRef> moved =
        move_keys(d, std::vector<KeyRef>{g.key}, g.frame - g.key.frame);
    HighlightLayer* l = find_layer(d, c.layer);
    if (!l || moved.empty()) return;
    for (auto& k : l->keys[c.channel])
      if (k.frame == moved.front().frame) k.value = value;
  });
  fit_values();
  update();
}

void CurveView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && grab_) {
    grab_.reset();
    update();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace glint::ui
