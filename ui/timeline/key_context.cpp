#include "timeline/key_context.hpp"

#include <QVariant>
#include <QWidget>

#include "glint/shot/document_channels.hpp"

#include "document/studio_document.hpp"

namespace glint::ui {

namespace {
constexpr const char* kProperty = "glintChannel";

bool inside(const QWidget* widget, const QWidget* ancestor) {
  for (; widget; widget = widget->parentWidget())
    if (widget == ancestor) return true;
  return false;
}
}  // namespace

void mark_channel(QWidget* widget, const QString& channel) {
  widget->setProperty(kProperty, channel);
}

QString marked_channel(const QWidget* widget) {
  for (; widget; widget = widget->parentWidget()) {
    const QVariant v = widget->property(kProperty);
    if (v.isValid()) return v.toString();
  }
  return {};
}

std::optional<ChannelId> channel_of_mark(const StudioDocument& document, const QString& mark) {
  if (mark == "light") return ChannelId::light();
  const HighlightLayer* l = document.layer(document.current_layer());
  if (!l || mark.isEmpty()) return std::nullopt;
  if (mark == "color") return ChannelId::color(l->id);
  if (mark == "pin")
    return l->anchor_mode == AnchorMode::Surface ? std::optional(ChannelId::pin(l->id))
                                                 : std::nullopt;
  if (const auto c = parse_layer_channel(mark.toStdString())) return ChannelId::of_layer(l->id, *c);
  return std::nullopt;
}

KeyState key_state(const StudioDocument& document, const ChannelId& channel) {
  if (document.changed_since_key(channel)) return KeyState::Changed;
  const HighlightDocument& d = document.highlights();
  if (!has_keys(d, channel)) return KeyState::Static;
  return key_interpolation(d, {channel, document.frame()}) ? KeyState::KeyedHere
                                                           : KeyState::Animated;
}

QString key_state_style(KeyState state) {
  const char* color = nullptr;
  switch (state) {
    case KeyState::Static:
      return {};
    case KeyState::Animated:
      color = "#5c9a4e";
      break;
    case KeyState::KeyedHere:
      color = "#c9b33a";
      break;
    case KeyState::Changed:
      color = "#d9822b";
      break;
  }
  return QString("QAbstractSpinBox { background-color: %1; color: #101010; }").arg(color);
}

std::vector<ChannelId> channels_to_key(const StudioDocument& document, const QWidget* hovered,
                                       const QWidget* focused, const QWidget* viewport) {
  const QWidget* field = inside(hovered, viewport) ? nullptr : hovered;
  for (const QWidget* w : {field, inside(hovered, viewport) ? nullptr : focused})
    if (const auto c = channel_of_mark(document, marked_channel(w))) return {*c};
  std::vector<ChannelId> out = document.changed_since_key();
  const auto add = [&](const ChannelId& c) {
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  if (const HighlightLayer* l = document.layer(document.current_layer())) {
    const bool projected = l->method == HighlightMethod::ProjectedTexture;
    for (const LayerChannelInfo& c : layer_channels()) {
      const bool offset = c.channel <= LayerChannel::ScaleV;
      const bool halfway = c.channel >= LayerChannel::HalfwayTranslateU;
      if (projected ? offset : halfway) add(ChannelId::of_layer(l->id, c.channel));
    }
    if (projected && l->anchor_mode == AnchorMode::Surface) add(ChannelId::pin(l->id));
  }
  return out;
}

}  // namespace glint::ui
