#pragma once
// The highlight document an artist edits and saves beside the model (`<model>.glint.json`):
// the light, the camera, and the highlight layers with their regions, textures, colours and the
// artist's offsets relative to the automatic projector, and the keys that animate them over the
// document's frame range. Pure data; docs/sidecar.md describes the file, sidecar.hpp reads and
// writes it, and document_at_frame.hpp evaluates the keys into the still document of one frame.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/animation/orbit.hpp"
#include "glint/animation/timeline.hpp"
#include "glint/animation/track.hpp"
#include "glint/highlights/anjyo.hpp"
#include "glint/highlights/halfway.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/mesh/surface_point.hpp"

namespace glint {

enum class HighlightMethod { ProjectedTexture, HalfwayVector };
enum class BlendMode { Normal, Add, Screen };
// Where a projected layer sits: at the maximal-intensity point nearest its anchor (it follows
// the light), or pinned to its anchor, a point of the surface (it stays where the artist put it;
// its frame still comes from the curvature there).
enum class AnchorMode { Maximum, Surface };

const char* to_string(HighlightMethod method);
const char* to_string(BlendMode blend);
const char* to_string(AnchorMode mode);

// Where a layer looks for its maximum: the whole model, one connected component, painted faces,
// or a named part of a character (a mesh, material or node name of its file: "Sword", "Hair").
// A part is saved by name, so it survives a re-export that renumbers the faces; its faces are
// found when the document meets its model (resolve_part_regions in core/io) and never saved.
struct LayerRegion {
  enum class Kind { Whole, Component, Faces, Part };
  Kind kind = Kind::Whole;
  std::uint32_t component = 0;       // Kind::Component
  std::vector<std::uint32_t> faces;  // Kind::Faces, and Kind::Part once resolved: sorted, unique
  std::string part;                  // Kind::Part

  bool operator==(const LayerRegion&) const = default;
};

// A surface-anchored layer between two keys of its point, as document_at_frame evaluates it: the
// layer's anchor is the earlier key's point, `to` the later one's, `progress` how far along
// (0–1, by the earlier key's interpolation). The solver, which has the mesh, takes the surface
// point nearest the blend of the two positions. Never saved.
struct PinSegment {
  SurfacePoint to;
  float progress = 0.f;

  bool operator==(const PinSegment&) const = default;
};

// A layer's number-valued channels that keys can animate (document_channels.hpp names them).
enum class LayerChannel {
  TranslateU,
  TranslateV,
  Rotation,
  ScaleU,
  ScaleV,
  Intensity,
  Threshold,
  Softness,
  HalfwayTranslateU,
  HalfwayTranslateV,
  HalfwayRotation,
  HalfwayScaleU,
  HalfwayScaleV,
  HalfwaySplitU,
  HalfwaySplitV,
  HalfwaySquareSigma,
};
inline constexpr std::size_t kLayerChannelCount = 16;

// A layer's keys. Values are in the sidecar's units (degrees for rotations, as the artist types
// them); a channel without keys keeps the layer's static value.
struct LayerKeys {
  std::array<Track<double>, kLayerChannelCount> channels;
  Track<glm::dvec3> color;
  Track<bool> visible;         // stepped
  Track<std::string> texture;  // stepped
  Track<SurfacePoint> pin;     // AnchorMode::Surface: the point the layer is pinned to

  Track<double>& operator[](LayerChannel c) { return channels[std::size_t(c)]; }
  const Track<double>& operator[](LayerChannel c) const { return channels[std::size_t(c)]; }
  bool empty() const;
  std::size_t count() const;  // keys over all channels
  bool operator==(const LayerKeys&) const = default;
};

struct HighlightLayer {
  // Stable for the layer's life: solver state, undo, keys and the sidecar refer to layers by id,
  // never by position. 0: not yet given one (assign_layer_ids gives it the next free one).
  std::uint32_t id = 0;
  std::string name = "Highlight";
  bool visible = true;
  bool solo = false;
  HighlightMethod method = HighlightMethod::ProjectedTexture;
  std::string texture = "builtin:star";  // builtin:NAME or a PNG path relative to the sidecar
  glm::vec3 color{1.f, 0.99f, 0.94f};
  float intensity = 1.f;
  BlendMode blend = BlendMode::Normal;
  LayerRegion region;
  // Projected texture, AnchorMode::Maximum: which maximum in the region the layer follows. With
  // an anchor, the one nearest it; without, the broadest footprint. Stored, so that the choice
  // depends on the document, the light and the camera alone, never on what happened before.
  // AnchorMode::Surface: the point the layer is pinned to (none: it shows nothing).
  std::optional<SurfacePoint> anchor;
  AnchorMode anchor_mode = AnchorMode::Maximum;
  std::optional<PinSegment> pin_segment;  // document_at_frame's, between two pin keys
  ProjectorOffsets offsets;               // projected texture: relative to the automatic frame
  AnjyoParams anjyo;                      // halfway vector
  float threshold = 0.93f;                // halfway vector: lit where N·H' > threshold
  float softness = 0.f;
  LayerKeys keys;

  bool operator==(const HighlightLayer&) const = default;
};

struct CameraState {
  bool perspective = false;
  glm::vec3 position{0.f, 0.f, 3.f};
  glm::vec3 focal_point{0.f};
  glm::vec3 view_up{0.f, 1.f, 0.f};
  double parallel_scale = 1.0;  // half the visible height, orthographic
  double view_angle = 30.0;     // degrees, perspective

  bool operator==(const CameraState&) const = default;
};

struct HighlightDocument {
  std::string model_file;    // as the sidecar names it (relative to the sidecar's folder)
  std::string model_sha256;  // of the model file's bytes; a mismatch is reported on load
  Light light = Light::directional({0.4f, 0.6f, 1.f});
  CameraState camera;
  std::string ramp = "builtin:three-band";
  glm::vec3 base_color{0.93f, 0.78f, 0.66f};
  double sigma = 0.9;           // projector sizing
  double projector_radius = 0;  // highlight curvature scale; 0: 5 % of the model's diagonal
  std::vector<HighlightLayer> layers;
  Timeline timeline;
  Track<glm::dvec3> light_keys;  // directions (directional light) or positions (point light)
  Track<Orbit> camera_keys;      // the projection itself is not keyed

  bool operator==(const HighlightDocument&) const = default;
  bool animated() const;  // any key on any channel, or a character's clip playing
};

// The viewer a camera defines: the eye for perspective, the direction towards it for parallel
// projection (as the renderer derives it from its camera).
Viewer viewer_of(const CameraState& camera);

// The layer with this id, or none.
const HighlightLayer* find_layer(const HighlightDocument& document, std::uint32_t id);
HighlightLayer* find_layer(HighlightDocument& document, std::uint32_t id);
// One more than the largest id in use.
std::uint32_t next_layer_id(const HighlightDocument& document);
// Gives every layer with id 0 the next free id, in document order.
void assign_layer_ids(HighlightDocument& document);

}  // namespace glint
