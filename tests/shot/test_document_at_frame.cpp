// document_at_frame: every keyed channel of a document evaluated at a frame, the rest unchanged,
// no keys left; values against the tracks' closed forms.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/shot/document_at_frame.hpp"
#include "glint/shot/document_channels.hpp"

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

HighlightDocument keyed_document() {
  HighlightDocument d;
  d.light = Light::directional({1, 0, 0});
  d.light_keys = {{1, {1, 0, 0}, Interpolation::Linear}, {11, {0, 0, 1}}};
  HighlightLayer a;
  a.id = 7;
  a.offsets.translate_u = 0.3f;  // keyed below: the static value is overridden
  a.keys[LayerChannel::TranslateU] = {{1, 0.0, Interpolation::Linear}, {11, 1.0}};
  a.keys[LayerChannel::Rotation] = {{1, 350.0, Interpolation::Linear}, {11, 10.0}};
  a.keys.color = {{1, {1, 0, 0}, Interpolation::Linear}, {11, {0, 0, 1}}};
  a.keys.visible = {{1, true}, {6, false}};
  a.keys.texture = {{1, "builtin:star"}, {4, "builtin:sparkle"}};
  HighlightLayer b;
  b.id = 9;
  b.offsets.scale_u = 2.f;
  d.layers = {a, b};
  return d;
}

TEST(DocumentAtFrame, EvaluatesEveryKeyedChannel) {
  const HighlightDocument d = keyed_document();
  const HighlightDocument at = document_at_frame(d, 3.5);
  EXPECT_FALSE(at.animated());
  const HighlightLayer& a = at.layers[0];
  EXPECT_EQ(a.id, 7u);
  EXPECT_NEAR(a.offsets.translate_u, 0.25, 1e-6);
  // 350° → 10° the short way: 355° at a quarter.
  EXPECT_NEAR(std::remainder(a.offsets.rotation, 2 * kPi), -5 * kPi / 180, 1e-6);
  EXPECT_NEAR(a.color.r, 0.75, 1e-6);
  EXPECT_NEAR(a.color.b, 0.25, 1e-6);
  EXPECT_TRUE(a.visible);
  EXPECT_EQ(a.texture, "builtin:star");  // stepped: the sparkle comes on frame 4
  EXPECT_EQ(document_at_frame(d, 4).layers[0].texture, "builtin:sparkle");
  // The light a quarter of the way along the great circle from x to z.
  EXPECT_NEAR(at.light.vector.x, std::cos(kPi / 8), 1e-6);
  EXPECT_NEAR(at.light.vector.z, std::sin(kPi / 8), 1e-6);
  EXPECT_NEAR(glm::length(at.light.vector), 1.0, 1e-6);
  // Unkeyed channels and layers keep their static values.
  EXPECT_EQ(at.layers[1].offsets.scale_u, 2.f);
  EXPECT_EQ(a.offsets.scale_u, 1.f);
  EXPECT_FALSE(document_at_frame(d, 6).layers[0].visible);
}

TEST(DocumentAtFrame, WithoutKeysIsTheDocumentItself) {
  HighlightDocument d;
  d.layers.resize(2);
  d.layers[0].offsets.translate_v = 0.5f;
  EXPECT_EQ(document_at_frame(d, 42), d);
}

TEST(DocumentAtFrame, ACameraKeyedAroundTheModelOrbits) {
  HighlightDocument d;
  d.camera.position = {0, 0, 4};
  Orbit front, side;
  front.position = {0, 0, 4};
  side.position = {4, 0, 0};
  d.camera_keys = {{1, front, Interpolation::Linear}, {9, side}};
  const CameraState c = document_at_frame(d, 5).camera;
  EXPECT_NEAR(glm::length(c.position), 4.0, 1e-5);
  EXPECT_NEAR(c.position.x, 4 * std::sqrt(0.5), 1e-5);
}

TEST(DocumentAtFrame, APointLightMovesComponentByComponent) {
  HighlightDocument d;
  d.light = Light::point({0, 0, 0});
  d.light_keys = {{1, {0, 0, 0}, Interpolation::Linear}, {5, {8, 4, 0}}};
  EXPECT_EQ(document_at_frame(d, 2).light.vector, glm::vec3(2, 1, 0));
}

TEST(DocumentChannels, NamesAreUniqueAndParse) {
  for (const LayerChannelInfo& c : layer_channels()) {
    EXPECT_EQ(parse_layer_channel(c.name), c.channel);
    EXPECT_EQ(&channel_info(c.channel), &c);
  }
  EXPECT_FALSE(parse_layer_channel("offsets.translate"));
}

TEST(LayerIds, AssignedInDocumentOrderAfterTheLargest) {
  HighlightDocument d;
  d.layers.resize(3);
  d.layers[1].id = 5;
  assign_layer_ids(d);
  EXPECT_EQ(d.layers[0].id, 6u);
  EXPECT_EQ(d.layers[1].id, 5u);
  EXPECT_EQ(d.layers[2].id, 7u);
  EXPECT_EQ(find_layer(d, 7), &d.layers[2]);
  EXPECT_EQ(find_layer(d, 1), nullptr);
  EXPECT_EQ(next_layer_id(d), 8u);
}

TEST(DocumentAtFrame, PinKeysGiveTheEarlierPointAndTheWayToTheNext) {
  HighlightDocument d;
  HighlightLayer l;
  l.id = 1;
  l.anchor_mode = AnchorMode::Surface;
  l.anchor = SurfacePoint{5, 0.1f, 0.1f};
  const SurfacePoint a{7, 0.2f, 0.3f}, b{9, 0.5f, 0.5f}, c{11, 0.f, 0.f};
  l.keys.pin = {{1, a, Interpolation::Linear}, {11, b, Interpolation::Smooth}, {21, c}};
  d.layers = {l};
  const HighlightLayer at0 = document_at_frame(d, 0).layers[0];
  EXPECT_EQ(at0.anchor, a);
  EXPECT_FALSE(at0.pin_segment.has_value());
  const HighlightLayer at6 = document_at_frame(d, 6).layers[0];
  EXPECT_EQ(at6.anchor, a);
  ASSERT_TRUE(at6.pin_segment.has_value());
  EXPECT_EQ(at6.pin_segment->to, b);
  EXPECT_FLOAT_EQ(at6.pin_segment->progress, 0.5f);  // linear
  // Smooth keys ease in and out of each point: 3t² − 2t³ at t = 0.25.
  const HighlightLayer at13 = document_at_frame(d, 13.5).layers[0];
  EXPECT_EQ(at13.anchor, b);
  EXPECT_NEAR(at13.pin_segment->progress, 3 * 0.0625 - 2 * 0.015625, 1e-6);
  const HighlightLayer at21 = document_at_frame(d, 21).layers[0];
  EXPECT_EQ(at21.anchor, c);
  EXPECT_FALSE(at21.pin_segment.has_value());
  EXPECT_TRUE(at21.keys.empty());
}

}  // namespace
}  // namespace glint
