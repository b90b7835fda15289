#include "glint/shot/document_channels.hpp"

#include <algorithm>
#include <array>
#include <numbers>

namespace glint {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

const std::array<LayerChannelInfo, kLayerChannelCount> kChannels{{
    {LayerChannel::TranslateU, "offsets.translate_u", "Offset U", false, -100, 100,
     [](HighlightLayer& l) -> float& { return l.offsets.translate_u; }},
    {LayerChannel::TranslateV, "offsets.translate_v", "Offset V", false, -100, 100,
     [](HighlightLayer& l) -> float& { return l.offsets.translate_v; }},
    {LayerChannel::Rotation, "offsets.rotation_degrees", "Rotation", true, -3600, 3600,
     [](HighlightLayer& l) -> float& { return l.offsets.rotation; }},
    {LayerChannel::ScaleU, "offsets.scale_u", "Scale U", false, 1e-3, 1e3,
     [](HighlightLayer& l) -> float& { return l.offsets.scale_u; }},
    {LayerChannel::ScaleV, "offsets.scale_v", "Scale V", false, 1e-3, 1e3,
     [](HighlightLayer& l) -> float& { return l.offsets.scale_v; }},
    {LayerChannel::Intensity, "intensity", "Intensity", false, 0, 10,
     [](HighlightLayer& l) -> float& { return l.intensity; }},
    {LayerChannel::Threshold, "threshold", "Threshold", false, -1, 1,
     [](HighlightLayer& l) -> float& { return l.threshold; }},
    {LayerChannel::Softness, "softness", "Softness", false, 0, 1,
     [](HighlightLayer& l) -> float& { return l.softness; }},
    {LayerChannel::HalfwayTranslateU, "anjyo.translate_u", "Halfway translate U", false, -10, 10,
     [](HighlightLayer& l) -> float& { return l.anjyo.translate_u; }},
    {LayerChannel::HalfwayTranslateV, "anjyo.translate_v", "Halfway translate V", false, -10, 10,
     [](HighlightLayer& l) -> float& { return l.anjyo.translate_v; }},
    {LayerChannel::HalfwayRotation, "anjyo.rotation_degrees", "Halfway rotation", true, -3600, 3600,
     [](HighlightLayer& l) -> float& { return l.anjyo.rotation; }},
    {LayerChannel::HalfwayScaleU, "anjyo.scale_u", "Halfway scale U", false, -10, 10,
     [](HighlightLayer& l) -> float& { return l.anjyo.scale_u; }},
    {LayerChannel::HalfwayScaleV, "anjyo.scale_v", "Halfway scale V", false, -10, 10,
     [](HighlightLayer& l) -> float& { return l.anjyo.scale_v; }},
    {LayerChannel::HalfwaySplitU, "anjyo.split_u", "Halfway split U", false, -10, 10,
     [](HighlightLayer& l) -> float& { return l.anjyo.split_u; }},
    {LayerChannel::HalfwaySplitV, "anjyo.split_v", "Halfway split V", false, -10, 10,
     [](HighlightLayer& l) -> float& { return l.anjyo.split_v; }},
    {LayerChannel::HalfwaySquareSigma, "anjyo.square_sigma", "Halfway square σ", false, 0, 1,
     [](HighlightLayer& l) -> float& { return l.anjyo.square_sigma; }},
}};

}  // namespace

double LayerChannelInfo::to_file(double value) const {
  return angle ? value * kDegrees : value;
}
double LayerChannelInfo::from_file(double value) const {
  return angle ? value / kDegrees : value;
}

std::span<const LayerChannelInfo> layer_channels() {
  return kChannels;
}

const LayerChannelInfo& channel_info(LayerChannel channel) {
  return kChannels[std::size_t(channel)];
}

std::optional<LayerChannel> parse_layer_channel(std::string_view name) {
  for (const LayerChannelInfo& c : kChannels)
    if (name == c.name) return c.channel;
  return std::nullopt;
}

float channel_value(const HighlightLayer& layer, LayerChannel channel) {
  // The table's accessors serve reads and writes alike; this one only reads.
  return channel_info(channel).field(const_cast<HighlightLayer&>(layer));
}

Orbit orbit_of(const CameraState& camera) {
  return {glm::dvec3(camera.position), glm::dvec3(camera.focal_point), glm::dvec3(camera.view_up),
          camera.parallel_scale, camera.view_angle};
}

void apply_orbit(const Orbit& orbit, CameraState& camera) {
  camera.position = glm::vec3(orbit.position);
  camera.focal_point = glm::vec3(orbit.focal_point);
  camera.view_up = glm::vec3(orbit.view_up);
  camera.parallel_scale = orbit.parallel_scale;
  camera.view_angle = orbit.view_angle;
}

}  // namespace glint
