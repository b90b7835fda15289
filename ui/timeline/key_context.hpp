#pragma once
// What Insert Key (I) keys, Blender's habit: the field under the cursor (or, away from the
// viewport, the field with focus) — a widget names its channel with mark_channel() — else, over
// the viewport or anywhere else, the current layer's placement (a projected layer's offsets, a
// halfway layer's operators) and every change since the key.

#include <optional>
#include <vector>

#include <QString>

#include "glint/shot/document_keys.hpp"

class QWidget;

namespace glint::ui {

class StudioDocument;

// Names the channel a field edits: "light", "color", or a layer channel's sidecar name
// ("offsets.translate_u"); the layer is the current one.
void mark_channel(QWidget* widget, const QString& channel);
// The channel a widget (or one of its parents) is marked with; empty when none.
QString marked_channel(const QWidget* widget);

std::vector<ChannelId> channels_to_key(const StudioDocument& document, const QWidget* hovered,
                                       const QWidget* focused, const QWidget* viewport);

// What a field shows by its colour: not animated, animated (green), keyed on this frame
// (yellow), changed since the key (orange) — the colours Blender uses.
enum class KeyState { Static, Animated, KeyedHere, Changed };
KeyState key_state(const StudioDocument& document, const ChannelId& channel);
// A style sheet for a spin box in that state (empty: the theme's own look).
QString key_state_style(KeyState state);

// The channel a mark names for the current layer; none when it names no channel or no layer.
std::optional<ChannelId> channel_of_mark(const StudioDocument& document, const QString& mark);

}  // namespace glint::ui
