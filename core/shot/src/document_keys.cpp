#include "glint/shot/document_keys.hpp"

#include <algorithm>
#include <type_traits>

#include "glint/shot/document_channels.hpp"

namespace glint {

namespace {

using Kind = ChannelId::Kind;

// Calls f with the channel's track (Track<double>, Track<dvec3>, Track<bool>, Track<string> or
// Track<Orbit>); false when its layer is not in the document.
template <class Document, class F>
bool visit_track(Document& d, const ChannelId& c, F&& f) {
  if (c.kind == Kind::Light) {
    f(d.light_keys);
    return true;
  }
  if (c.kind == Kind::Camera) {
    f(d.camera_keys);
    return true;
  }
  auto* layer = find_layer(d, c.layer);
  if (!layer) return false;
  switch (c.kind) {
    case Kind::Layer:
      f(layer->keys[c.channel]);
      break;
    case Kind::Color:
      f(layer->keys.color);
      break;
    case Kind::Visible:
      f(layer->keys.visible);
      break;
    case Kind::Texture:
      f(layer->keys.texture);
      break;
    case Kind::Pin:
      f(layer->keys.pin);
      break;
    default:
      break;
  }
  return true;
}

template <class Track>
using ValueOf = decltype(std::declval<typename Track::value_type>().value);

// A channel's value in a still document, as its keys hold it.
template <class T>
T value_in(const HighlightDocument& d, const ChannelId& c) {
  if constexpr (std::is_same_v<T, Orbit>) {
    return orbit_of(d.camera);
  } else {
    const HighlightLayer* l = c.kind == Kind::Light ? nullptr : find_layer(d, c.layer);
    if constexpr (std::is_same_v<T, glm::dvec3>)
      return c.kind == Kind::Light ? glm::dvec3(d.light.vector) : glm::dvec3(l->color);
    else if constexpr (std::is_same_v<T, bool>)
      return l->visible;
    else if constexpr (std::is_same_v<T, std::string>)
      return l->texture;
    else if constexpr (std::is_same_v<T, SurfacePoint>)
      return l->anchor.value_or(SurfacePoint{});
    else
      return channel_info(c.channel).to_file(channel_value(*l, c.channel));
  }
}

template <class T>
auto find_key(T& track, int frame) {
  return std::find_if(track.begin(), track.end(), [&](const auto& k) { return k.frame == frame; });
}

}  // namespace

std::string channel_label(const HighlightDocument& document, const ChannelId& c) {
  if (c.kind == Kind::Light) return "Light";
  if (c.kind == Kind::Camera) return "Camera";
  const HighlightLayer* l = find_layer(document, c.layer);
  const std::string layer = l ? l->name : "Layer " + std::to_string(c.layer);
  switch (c.kind) {
    case Kind::Layer:
      return layer + " · " + channel_info(c.channel).label;
    case Kind::Color:
      return layer + " · Colour";
    case Kind::Visible:
      return layer + " · Visible";
    case Kind::Texture:
      return layer + " · Texture";
    case Kind::Pin:
      return layer + " · Surface point";
    default:
      return layer;
  }
}

std::vector<ChannelId> layer_channel_ids(const HighlightLayer& layer) {
  std::vector<ChannelId> out;
  for (const LayerChannelInfo& c : layer_channels())
    out.push_back(ChannelId::of_layer(layer.id, c.channel));
  out.push_back(ChannelId::color(layer.id));
  out.push_back(ChannelId::visible(layer.id));
  out.push_back(ChannelId::texture(layer.id));
  if (layer.anchor_mode == AnchorMode::Surface) out.push_back(ChannelId::pin(layer.id));
  return out;
}

std::vector<ChannelId> all_channels(const HighlightDocument& document) {
  std::vector<ChannelId> out{ChannelId::light(), ChannelId::camera()};
  for (const HighlightLayer& l : document.layers) {
    const std::vector<ChannelId> own = layer_channel_ids(l);
    out.insert(out.end(), own.begin(), own.end());
  }
  return out;
}

bool has_keys(const HighlightDocument& document, const ChannelId& channel) {
  bool any = false;
  visit_track(document, channel, [&](const auto& track) { any = !track.empty(); });
  return any;
}

std::vector<int> key_frames(const HighlightDocument& document, const ChannelId& channel) {
  std::vector<int> out;
  visit_track(document, channel, [&](const auto& track) {
    for (const auto& k : track)
      out.push_back(k.frame);
  });
  return out;
}

std::optional<Interpolation> key_interpolation(const HighlightDocument& document,
                                               const KeyRef& key) {
  std::optional<Interpolation> out;
  visit_track(document, key.channel, [&](const auto& track) {
    const auto at = find_key(track, key.frame);
    if (at != track.end()) out = at->interpolation;
  });
  return out;
}

bool same_value(const HighlightDocument& a, const HighlightDocument& b, const ChannelId& c) {
  if (c.kind == Kind::Light) return a.light == b.light;
  if (c.kind == Kind::Camera) return a.camera == b.camera;
  const HighlightLayer* la = find_layer(a, c.layer);
  const HighlightLayer* lb = find_layer(b, c.layer);
  if (!la || !lb) return !la && !lb;
  switch (c.kind) {
    case Kind::Layer:
      return channel_value(*la, c.channel) == channel_value(*lb, c.channel);
    case Kind::Color:
      return la->color == lb->color;
    case Kind::Visible:
      return la->visible == lb->visible;
    case Kind::Texture:
      return la->texture == lb->texture;
    case Kind::Pin:
      return la->anchor == lb->anchor;
    default:
      return true;
  }
}

void copy_value(const HighlightDocument& from, HighlightDocument& to, const ChannelId& c) {
  if (c.kind == Kind::Light) {
    to.light = from.light;
    return;
  }
  if (c.kind == Kind::Camera) {
    to.camera = from.camera;
    return;
  }
  const HighlightLayer* source = find_layer(from, c.layer);
  HighlightLayer* target = find_layer(to, c.layer);
  if (!source || !target) return;
  switch (c.kind) {
    case Kind::Layer:
      channel_info(c.channel).field(*target) = channel_value(*source, c.channel);
      break;
    case Kind::Color:
      target->color = source->color;
      break;
    case Kind::Visible:
      target->visible = source->visible;
      break;
    case Kind::Texture:
      target->texture = source->texture;
      break;
    case Kind::Pin:
      target->anchor = source->anchor;
      break;
    default:
      break;
  }
}

void insert_key(HighlightDocument& keyed, const ChannelId& channel, int frame,
                const HighlightDocument& values) {
  if (channel.kind != Kind::Light && channel.kind != Kind::Camera
      && !find_layer(values, channel.layer))
    return;
  if (channel.kind == Kind::Pin) {
    // Only a layer pinned to the surface has a point to key (the sidecar refuses others).
    const HighlightLayer* target = find_layer(keyed, channel.layer);
    if (!find_layer(values, channel.layer)->anchor || !target
        || target->anchor_mode != AnchorMode::Surface)
      return;
  }
  visit_track(keyed, channel, [&](auto& track) {
    using T = ValueOf<std::remove_reference_t<decltype(track)>>;
    Interpolation interpolation = Interpolation::Smooth;
    for (const auto& k : track)
      if (k.frame <= frame) interpolation = k.interpolation;
    set_key(track, {frame, value_in<T>(values, channel), interpolation});
  });
}

bool remove_key(HighlightDocument& keyed, const KeyRef& key) {
  bool removed = false;
  visit_track(keyed, key.channel, [&](auto& track) {
    const auto at = find_key(track, key.frame);
    if (at == track.end()) return;
    track.erase(at);
    removed = true;
  });
  return removed;
}

void set_interpolation(HighlightDocument& keyed, std::span<const KeyRef> keys,
                       Interpolation interpolation) {
  for (const KeyRef& key : keys)
    visit_track(keyed, key.channel, [&](auto& track) {
      const auto at = find_key(track, key.frame);
      if (at != track.end()) at->interpolation = interpolation;
    });
}

std::vector<KeyRef> paste_keys(HighlightDocument& to, const HighlightDocument& from,
                               std::span<const KeyRef> keys, int delta) {
  std::vector<KeyRef> written;
  for (const KeyRef& key : keys) {
    visit_track(from, key.channel, [&](const auto& source) {
      const auto at = find_key(source, key.frame);
      if (at == source.end()) return;
      const long long frame = (long long)key.frame + delta;
      if (frame < kTimelineMinFrame || frame > kTimelineMaxFrame) return;
      auto copy = *at;
      copy.frame = int(frame);
      if (key.channel.kind == Kind::Pin) {
        const HighlightLayer* target = find_layer(to, key.channel.layer);
        if (!target || target->anchor_mode != AnchorMode::Surface) return;
      }
      const bool pasted = visit_track(to, key.channel, [&](auto& target) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(target)>,
                                     std::remove_cvref_t<decltype(source)>>)
          set_key(target, copy);
      });
      if (pasted) written.push_back({key.channel, copy.frame});
    });
  }
  return written;
}

std::vector<KeyRef> move_keys(HighlightDocument& keyed, std::span<const KeyRef> keys, int delta) {
  const HighlightDocument before = keyed;
  for (const KeyRef& key : keys)
    remove_key(keyed, key);
  return paste_keys(keyed, before, keys, delta);
}

FrameEdit apply_frame_edit(const HighlightDocument& keyed, const HighlightDocument& shown,
                           const HighlightDocument& edited, int frame, bool auto_key) {
  FrameEdit out{edited, {}};
  HighlightDocument& d = out.document;
  d.light_keys = keyed.light_keys;
  d.camera_keys = keyed.camera_keys;
  for (HighlightLayer& layer : d.layers) {
    layer.pin_segment.reset();  // the still document's, never the keyed one's
    if (const HighlightLayer* before = layer.id ? find_layer(keyed, layer.id) : nullptr)
      layer.keys = before->keys;
    // Pin keys belong to a layer pinned to the surface: one that follows the maximum again
    // drops them (undo brings them back).
    if (layer.anchor_mode != AnchorMode::Surface) layer.keys.pin.clear();
  }
  for (const ChannelId& c : all_channels(d)) {
    // A layer the edit added starts with its values as they are and no keys.
    if (c.kind != Kind::Light && c.kind != Kind::Camera && !find_layer(shown, c.layer)) continue;
    const bool changed = !same_value(shown, edited, c);
    const bool keyed_before = has_keys(keyed, c);
    if (keyed_before) copy_value(keyed, d, c);  // the static value stays what it was
    if (changed && auto_key)
      insert_key(d, c, frame, edited);
    else if (changed && keyed_before)
      out.unkeyed.push_back(c);
  }
  return out;
}

}  // namespace glint
