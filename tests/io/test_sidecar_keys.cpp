// Version 2 of the sidecar: the timeline, layer ids and keys survive save → open → save byte for
// byte; version 1 files migrate; every kind of bad key is refused with its JSON pointer.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"
#include "glint/shot/document_at_frame.hpp"
#include "glint/shot/document_channels.hpp"

#include "models.hpp"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

HighlightDocument keyed() {
  HighlightDocument d;
  d.model_file = "bear.off";
  d.timeline = {1, 48, 30, 12, {}};
  d.light_keys = {{1, {0.4, 0.6, 1}, Interpolation::Smooth}, {48, {-0.4, 0.6, 1}}};
  Orbit o;
  o.position = {0, 0, 3};
  d.camera_keys = {{1, o, Interpolation::Ease}};
  HighlightLayer a;
  a.id = 3;
  a.name = "Star";
  a.keys[LayerChannel::TranslateU] = {{1, 0.0, Interpolation::Linear}, {24, 0.35}, {48, -0.1}};
  a.keys[LayerChannel::Rotation] = {{1, 0.0}, {48, 45.5, Interpolation::Constant}};
  a.keys.color = {{10, {1, 0.5, 0.25}}};
  a.keys.visible = {{1, true}, {30, false}};
  a.keys.texture = {{1, "builtin:star"}, {20, "textures/glint.png"}};
  HighlightLayer b;
  b.id = 8;
  b.name = "Band";
  b.method = HighlightMethod::HalfwayVector;
  b.keys[LayerChannel::HalfwaySplitU] = {{5, 0.1}, {15, 0.3, Interpolation::Ease}};
  d.layers = {a, b};
  return d;
}

TEST(SidecarKeys, SaveOpenSaveGivesIdenticalBytes) {
  const std::string once = sidecar_to_json(keyed());
  const HighlightDocument read = sidecar_from_json(once, "memory");
  EXPECT_EQ(read.timeline, keyed().timeline);
  EXPECT_EQ(read.light_keys, keyed().light_keys);
  EXPECT_EQ(read.camera_keys, keyed().camera_keys);
  EXPECT_EQ(read.layers[0].keys, keyed().layers[0].keys);
  EXPECT_EQ(read.layers[1].keys, keyed().layers[1].keys);
  EXPECT_EQ(read.layers[1].id, 8u);
  EXPECT_EQ(sidecar_to_json(read), once);
}

TEST(SidecarKeys, WritesVersionTwo) {
  const Json j = Json::parse(sidecar_to_json(keyed()));
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["layers"][0]["keys"]["offsets.rotation_degrees"][1]["value"], 45.5);
  EXPECT_EQ(j["layers"][0]["keys"]["offsets.rotation_degrees"][1]["interpolation"], "constant");
}

TEST(SidecarKeys, LayersWithoutIdsGetThemOnSave) {
  HighlightDocument d;
  d.model_file = "bear.off";
  d.layers.resize(2);
  d.layers[1].id = 4;
  const HighlightDocument read = sidecar_from_json(sidecar_to_json(d), "memory");
  EXPECT_EQ(read.layers[0].id, 5u);
  EXPECT_EQ(read.layers[1].id, 4u);
}

TEST(SidecarKeys, VersionOneMigrates) {
  const auto path = test::test_data_path("sidecar/valid.glint.json");
  const HighlightDocument d = load_sidecar(path);
  EXPECT_EQ(d.timeline, Timeline{});
  ASSERT_EQ(d.layers.size(), 2u);
  EXPECT_EQ(d.layers[0].id, 1u);
  EXPECT_EQ(d.layers[1].id, 2u);
  EXPECT_FALSE(d.animated());
  // The first save writes version 2, which reads back as the same document.
  const std::string v2 = sidecar_to_json(d);
  EXPECT_EQ(Json::parse(v2)["version"], 2);
  EXPECT_EQ(sidecar_from_json(v2, "memory"), d);
}

// The shipped example: keys on the light and on several channels of two layers, all valid, and
// the document of a frame between keys as the tracks give it.
TEST(SidecarKeys, TheExampleShotLoads) {
  const HighlightDocument d =
      load_sidecar(std::filesystem::path(GLINT_EXAMPLES_DIR) / "bear-turntable.glint.json");
  EXPECT_EQ(d.timeline.last, 96);
  EXPECT_EQ(d.light_keys.size(), 3u);
  ASSERT_EQ(d.layers.size(), 2u);
  EXPECT_GE(d.layers[0].keys.count(), 10u);
  EXPECT_FALSE(d.layers[1].keys.visible.empty());
  const HighlightDocument mid = document_at_frame(d, 48);
  EXPECT_NEAR(mid.layers[0].offsets.translate_u, 0.25, 1e-6);
  EXPECT_NEAR(mid.layers[0].offsets.scale_u, 1.4, 1e-6);
  EXPECT_NEAR(mid.light.vector.x, 0.0, 1e-6);
  EXPECT_FALSE(document_at_frame(d, 72).layers[1].visible);
  // Saved by Glint, it reads back as the same document.
  EXPECT_EQ(sidecar_from_json(sidecar_to_json(d), "memory"), d);
}

struct BadKeys {
  const char* name;
  const char* pointer;  // where the edit goes
  Json value;           // what it puts there
  const char* where;    // the error's JSON pointer
  const char* reason;
};

void PrintTo(const BadKeys& b, std::ostream* os) {
  *os << b.name;
}

class BadKeyFile : public ::testing::TestWithParam<BadKeys> {};

TEST_P(BadKeyFile, IsRefusedWithItsPointer) {
  Json j = Json::parse(sidecar_to_json(keyed()));
  j[Json::json_pointer(GetParam().pointer)] = GetParam().value;
  try {
    sidecar_from_json(j.dump(2), "shot.glint.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "shot.glint.json");
    EXPECT_EQ(e.place(), GetParam().where);
    EXPECT_EQ(e.reason(), GetParam().reason);
  }
}

const char* const kTranslate = "/layers/0/keys/offsets.translate_u";

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadKeyFile,
    ::testing::Values(
        BadKeys{"after the range", "/layers/0/keys/offsets.translate_u/1/frame", 60,
                "/layers/0/keys/offsets.translate_u/1/frame",
                "frame 60 lies outside the frame range 1–48"},
        BadKeys{"backwards", "/layers/0/keys/offsets.translate_u/2/frame", 20,
                "/layers/0/keys/offsets.translate_u/2/frame",
                "frame 20 follows frame 24; keys must be in frame order"},
        BadKeys{"duplicate", "/layers/0/keys/offsets.translate_u/2/frame", 24,
                "/layers/0/keys/offsets.translate_u/2/frame", "a second key on frame 24"},
        BadKeys{"fractional frame", "/light/keys/1/frame", 47.5, "/light/keys/1/frame",
                "expected a whole number"},
        BadKeys{"unknown interpolation", "/layers/1/keys/anjyo.split_u/0/interpolation", "bezier",
                "/layers/1/keys/anjyo.split_u/0/interpolation",
                "unknown interpolation 'bezier' (known: constant, linear, smooth, ease)"},
        BadKeys{"not a number", "/layers/0/keys/offsets.translate_u/0/value", nullptr,
                "/layers/0/keys/offsets.translate_u/0/value", "expected a number"},
        BadKeys{"out of the channel's range", "/layers/0/keys/offsets.translate_u/0/value", 1e9,
                "/layers/0/keys/offsets.translate_u/0/value",
                "expected a number between -100 and 100"},
        BadKeys{"before the range", "/camera/keys/0/frame", 0, "/camera/keys/0/frame",
                "frame 0 lies outside the frame range 1–48"},
        BadKeys{"unknown channel", "/layers/0/keys/offsets.spin", Json::array(),
                "/layers/0/keys/offsets.spin",
                "unknown channel 'offsets.spin' (known: offsets.translate_u, offsets.translate_v, "
                "offsets.rotation_degrees, offsets.scale_u, offsets.scale_v, intensity, threshold, "
                "softness, anjyo.translate_u, anjyo.translate_v, anjyo.rotation_degrees, "
                "anjyo.scale_u, anjyo.scale_v, anjyo.split_u, anjyo.split_v, anjyo.square_sigma, "
                "color, visible, texture, pin)"},
        BadKeys{"unknown anchor mode", "/layers/0/anchor_mode", "glued", "/layers/0/anchor_mode",
                "expected one of maximum, surface, found 'glued'"},
        BadKeys{"pin keys on a layer that follows the maximum", "/layers/0/keys/pin",
                Json::array({{{"frame", 1},
                              {"value", {{"face", 3}, {"barycentric", {0.2, 0.3}}}},
                              {"interpolation", "linear"}}}),
                "/layers/0/keys/pin",
                "pin keys move a layer pinned to the surface; set anchor_mode to \"surface\" or "
                "remove them"},
        BadKeys{"camera key without a view", "/camera/keys/0/focal_point", Json::array({0, 0, 3}),
                "/camera/keys/0/focal_point",
                "the camera's position and focal point are the same point"},
        BadKeys{"zero light direction", "/light/keys/0/value", Json::array({0, 0, 0}),
                "/light/keys/0/value", "direction must not be zero"},
        BadKeys{"texture outside the folder", "/layers/0/keys/texture/1/value", "../x.png",
                "/layers/0/keys/texture/1/value",
                "'../x.png' leaves the sidecar's folder; files must lie in it or below it"},
        BadKeys{"colour out of range", "/layers/0/keys/color/0/value", Json::array({2, 0, 0}),
                "/layers/0/keys/color/0/value/0", "expected a number between 0 and 1"},
        BadKeys{"key not an object", "/light/keys/0", 5, "/light/keys/0",
                "expected a key: an object with frame, value, interpolation"},
        BadKeys{"range backwards", "/timeline/last", 0, "/timeline/last",
                "the last frame (0) comes before the first (1)"},
        BadKeys{"current outside", "/timeline/current", 49, "/timeline/current",
                "frame 49 lies outside the frame range 1–48"},
        BadKeys{"rate", "/timeline/fps", 0, "/timeline/fps",
                "expected a number between 1 and 1000"},
        BadKeys{"duplicate layer id", "/layers/1/id", 3, "/layers/1/id",
                "layer id 3 is used twice (also /layers/0/id)"},
        BadKeys{"layer id zero", "/layers/1/id", 0, "/layers/1/id", "layer ids start at 1"},
        BadKeys{"missing keys", "/layers/0/keys", nullptr, "/layers/0/keys",
                "expected an object of channels"}),
    [](const auto& param_info) {
      std::string name = param_info.param.name;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(SidecarKeys, ASurfaceAnchoredLayerAndItsPinKeysRoundTrip) {
  HighlightDocument d = keyed();
  HighlightLayer& l = d.layers[0];
  l.anchor_mode = AnchorMode::Surface;
  l.anchor = SurfacePoint{12, 0.25f, 0.5f};
  l.keys.pin = {{1, SurfacePoint{12, 0.25f, 0.5f}, Interpolation::Linear},
                {30, SurfacePoint{40, 0.f, 1.f}, Interpolation::Ease}};
  const std::string once = sidecar_to_json(d);
  const HighlightDocument read = sidecar_from_json(once, "memory");
  EXPECT_EQ(read, d);
  EXPECT_EQ(sidecar_to_json(read), once);
  EXPECT_NE(once.find("\"anchor_mode\": \"surface\""), std::string::npos);
  // A layer that follows the maximum writes no mode (files read and write as before).
  EXPECT_EQ(sidecar_to_json(keyed()).find("anchor_mode"), std::string::npos);
  // Pinned without a point is refused.
  Json j = Json::parse(once);
  j["layers"][0]["anchor"] = nullptr;
  j["layers"][0]["keys"].erase("pin");
  try {
    sidecar_from_json(j.dump(2), "pin.glint.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/layers/0/anchor_mode");
  }
}

TEST(SidecarKeys, AMillionKeysAreRefusedBeforeTheyAreRead) {
  Json j = Json::parse(sidecar_to_json(keyed()));
  j["timeline"]["last"] = 1000000;
  Json keys = Json::array();
  for (int f = 1; f <= 1000000; ++f)
    keys.push_back({{"frame", f}, {"value", 0}, {"interpolation", "linear"}});
  j["layers"][1]["keys"]["intensity"] = std::move(keys);
  const std::string text = j.dump();
  ASSERT_LT(text.size(), kSidecarMaxBytes) << "the size limit alone would refuse it";
  try {
    sidecar_from_json(text, "many.glint.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/layers/1/keys/intensity");
    EXPECT_EQ(e.reason(), "1000015 keys so far; a document holds at most 200000");
  }
}

}  // namespace
}  // namespace glint
