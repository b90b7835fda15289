#pragma once
// Keys edited channel by channel: the channels a document has, their keys, and an edit made on
// one frame's still document written back into the keyed document. Studio's timeline, Insert Key
// and auto-key use it. The rules are the ones artists know from Blender and Maya:
//
// - a channel without keys takes an edit as its static value;
// - a channel with keys shows its value at the frame; an edit of it there is either keyed on that
//   frame (auto-key) or stays a change "since the key" that the caller keeps on show until the
//   frame changes or the change is keyed — the keys themselves are untouched;
// - with auto-key, any channel the edit changes is keyed on the frame.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "glint/highlights/highlight_document.hpp"

namespace glint {

// One animatable channel: the light, the camera, or one of a layer's (by the layer's id).
struct ChannelId {
  enum class Kind { Light, Camera, Layer, Color, Visible, Texture, Pin };
  Kind kind = Kind::Light;
  std::uint32_t layer = 0;                          // the layer kinds
  LayerChannel channel = LayerChannel::TranslateU;  // Kind::Layer

  static ChannelId light() { return {Kind::Light, 0, {}}; }
  static ChannelId camera() { return {Kind::Camera, 0, {}}; }
  static ChannelId of_layer(std::uint32_t id, LayerChannel c) { return {Kind::Layer, id, c}; }
  static ChannelId color(std::uint32_t id) { return {Kind::Color, id, {}}; }
  static ChannelId visible(std::uint32_t id) { return {Kind::Visible, id, {}}; }
  static ChannelId texture(std::uint32_t id) { return {Kind::Texture, id, {}}; }
  static ChannelId pin(std::uint32_t id) { return {Kind::Pin, id, {}}; }  // the surface point
  bool operator==(const ChannelId&) const = default;
};

// One key: its channel and frame.
struct KeyRef {
  ChannelId channel;
  int frame = 0;
  bool operator==(const KeyRef&) const = default;
};

// For people: "Light", "Camera", "Star · Offset U".
std::string channel_label(const HighlightDocument& document, const ChannelId& channel);
// A layer's channels: its number channels, colour, visibility, texture, and for a layer pinned to
// the surface its point.
std::vector<ChannelId> layer_channel_ids(const HighlightLayer& layer);
// The light, the camera, then every layer's channels in document order.
std::vector<ChannelId> all_channels(const HighlightDocument& document);

bool has_keys(const HighlightDocument& document, const ChannelId& channel);
std::vector<int> key_frames(const HighlightDocument& document, const ChannelId& channel);
// The interpolation of a key; none when there is no such key.
std::optional<Interpolation> key_interpolation(const HighlightDocument& document,
                                               const KeyRef& key);

// Whether a channel has the same value in two still documents (its layer in both or neither).
bool same_value(const HighlightDocument& a, const HighlightDocument& b, const ChannelId& channel);
// Copies a channel's (static) value from one document into another (the layer matched by id).
void copy_value(const HighlightDocument& from, HighlightDocument& to, const ChannelId& channel);

// Keys `channel` on `frame` with its value in the still document `values`. A key already there is
// replaced and keeps its interpolation; a new key takes the interpolation of the key before it
// (smooth when none).
void insert_key(HighlightDocument& keyed, const ChannelId& channel, int frame,
                const HighlightDocument& values);
bool remove_key(HighlightDocument& keyed, const KeyRef& key);
void set_interpolation(HighlightDocument& keyed, std::span<const KeyRef> keys,
                       Interpolation interpolation);
// Copies the keys `keys` of `from` onto the same channels of `to`, `delta` frames later (keys
// there are replaced; channels of layers `to` lacks are skipped). Returns the keys written.
std::vector<KeyRef> paste_keys(HighlightDocument& to, const HighlightDocument& from,
                               std::span<const KeyRef> keys, int delta);
// Moves keys by `delta` frames, replacing keys they land on. Returns where they are now.
std::vector<KeyRef> move_keys(HighlightDocument& keyed, std::span<const KeyRef> keys, int delta);

struct FrameEdit {
  HighlightDocument document;      // the keyed document after the edit
  std::vector<ChannelId> unkeyed;  // keyed channels the edit changed without keying them
};

// `edited` is `shown` (the still document of `frame`, as the artist saw it) after an edit; the
// edit is written back into `keyed` by the rules above. Layers are matched by id: added layers
// come without keys, removed ones take their keys with them.
FrameEdit apply_frame_edit(const HighlightDocument& keyed, const HighlightDocument& shown,
                           const HighlightDocument& edited, int frame, bool auto_key);

}  // namespace glint
