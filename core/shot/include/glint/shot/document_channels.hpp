#pragma once
// The keyable channels of a document, by name: one table that the sidecar, the evaluation, the
// CLI's exports and Studio's timeline share. Names are the sidecar's (`offsets.translate_u`, …);
// a layer holds rotations in radians, its keys hold them in degrees, as the file and the artist.

#include <optional>
#include <span>
#include <string_view>

#include "glint/highlights/highlight_document.hpp"

namespace glint {

struct LayerChannelInfo {
  LayerChannel channel;
  const char* name;   // in the sidecar's "keys" object
  const char* label;  // for people
  bool angle;         // the layer's radians, keyed in degrees, interpolated the shorter way
  double min, max;    // the range a value must lie in, in the file's units
  float& (*field)(HighlightLayer&);
  // A layer's value in the keys' units (degrees for angles) and back.
  double to_file(double value) const;
  double from_file(double value) const;
};

std::span<const LayerChannelInfo> layer_channels();
const LayerChannelInfo& channel_info(LayerChannel channel);
std::optional<LayerChannel> parse_layer_channel(std::string_view name);
// A layer's value of a channel, in the layer's units (radians for angles).
float channel_value(const HighlightLayer& layer, LayerChannel channel);

// Conversions between the document's camera and the orbit its keys hold.
Orbit orbit_of(const CameraState& camera);
void apply_orbit(const Orbit& orbit, CameraState& camera);

}  // namespace glint
