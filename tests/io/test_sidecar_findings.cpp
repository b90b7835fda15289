// The fuzzer's and a reviewer's findings in the sidecar reader, each pinned down: no exception
// escapes, no undefined behaviour, no value accepted that could not be written back and read
// again, no duplicate keys, documented ranges and limits enforced, byte-exact round trips, and no
// path that leads outside the sidecar's folder.

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"
#include "glint/shot/document_channels.hpp"

#include "models.hpp"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The reader's message ("place: reason") for a text it must refuse.
std::string refusal(const std::string& text) {
  try {
    sidecar_from_json(text, "doc.glint.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "doc.glint.json");
    return e.detail();
  }
  ADD_FAILURE() << "accepted:\n" << text.substr(0, 400);
  return {};
}

void expect_refused(const std::string& text, const std::string& part) {
  const std::string message = refusal(text);
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
}

// A valid document to edit one field at a time.
Json valid() {
  HighlightDocument d;
  d.model_file = "bear.off";
  d.light = Light::directional({0.4f, 0.6f, 1.f});
  d.camera.position = {0.f, 0.2f, 4.f};
  HighlightLayer l;
  l.name = "Star";
  l.texture = "builtin:star";
  d.layers = {l};
  return Json::parse(sidecar_to_json(d));
}

std::string edited(const std::string& pointer, const Json& value) {
  Json j = valid();
  j[Json::json_pointer(pointer)] = value;
  return j.dump();
}

std::filesystem::path repro(const std::string& name) {
  return test::test_data_path("repro/" + name);
}

TEST(SidecarFindings, ValidBaseIsAccepted) {
  EXPECT_NO_THROW(sidecar_from_json(valid().dump(), "doc.glint.json"));
}

TEST(SidecarFindings, NumberOverflowIsAMessageNotAnEscapedException) {
  expect_refused(read_text(repro("sidecar_out_of_range_406_min.json")), "not readable JSON");
  EXPECT_FALSE(refusal(read_text(repro("sidecar_number_overflow_escapes.json"))).empty());
}

TEST(SidecarFindings, HugeVersionIsANewerVersionWithoutUndefinedBehaviour) {
  expect_refused(read_text(repro("ub_sidecar_version_1e10.glint.json")),
                 "/version: written by a newer Glint (version 10000000000)");
}

TEST(SidecarFindings, ValuesBeyondFloatAreRefusedSoEverySavedFileReadsBack) {
  expect_refused(read_text(repro("sidecar_accepts_1e300_color_cannot_reload.glint.json")),
                 "/layers/0/color/0: expected a number between 0 and 1");
  expect_refused(edited("/light/vector/0", 1e300), "/light/vector/0: expected a number between");
  expect_refused(edited("/camera/position/2", -1e39), "/camera/position/2");
}

TEST(SidecarFindings, DocumentedRangesAreEnforced) {
  expect_refused(edited("/layers/0/color", {1.5, 0, 0}), "/layers/0/color/0");
  expect_refused(edited("/shading/base_color", {0, -0.1, 0}), "/shading/base_color/1");
  expect_refused(edited("/layers/0/offsets/translate", {1e9, 0}), "/layers/0/offsets/translate/0");
  expect_refused(edited("/layers/0/offsets/rotation_degrees", 1e9),
                 "/layers/0/offsets/rotation_degrees");
  expect_refused(edited("/shading/ramp", "anything"), "/shading/ramp: unknown ramp 'anything'");
  expect_refused(edited("/model/sha256", "x"), "/model/sha256: expected 64 lowercase hexadecimal");
  EXPECT_NO_THROW(sidecar_from_json(edited("/model/sha256", ""), "d"));
  EXPECT_NO_THROW(sidecar_from_json(edited("/shading/ramp", "builtin:two-band"), "d"));
}

TEST(SidecarFindings, CameraThatCannotLookAnywhereIsRefused) {
  Json j = valid();
  j["camera"]["position"] = j["camera"]["focal_point"];
  expect_refused(j.dump(), "/camera/focal_point: the camera's position and focal point");
  expect_refused(edited("/camera/view_up", {0, 0, 0}), "/camera/view_up: view up must not be zero");
  j = valid();
  j["camera"]["position"] = {0, 0, 4};
  j["camera"]["focal_point"] = {0, 0, 0};
  j["camera"]["view_up"] = {0, 0, 1};  // the camera looks along −z
  expect_refused(j.dump(), "/camera/view_up: view up is parallel");
}

TEST(SidecarFindings, DuplicateKeysAreRefused) {
  std::string text = valid().dump();
  text.insert(text.find("\"version\""), "\"version\":1,");
  expect_refused(text, "the key \"version\" appears twice");
  // The same key in different objects is fine.
  EXPECT_NO_THROW(sidecar_from_json(valid().dump(), "d"));
}

TEST(SidecarFindings, LimitsOnCountsAndStrings) {
  expect_refused(edited("/layers/0/name", std::string(kSidecarMaxString + 1, 'a')),
                 "/layers/0/name: string of 257 bytes; the limit is 256");
  Json j = valid();
  for (std::size_t i = 0; i < kSidecarMaxLayers; ++i)
    j["layers"].push_back(j["layers"][0]);
  expect_refused(j.dump(), "/layers: 65 layers; a document holds at most 64");
  j = valid();
  j["layers"][0]["region"] = {{"kind", "faces"}, {"faces", Json::array()}};
  for (std::size_t f = 0; f <= kSidecarMaxRegionFaces; ++f)
    j["layers"][0]["region"]["faces"].push_back(f);
  expect_refused(j.dump(), "/layers/0/region/faces: 4194305 faces; a region holds at most");
}

TEST(SidecarFindings, PathsStayInsideTheSidecarsFolder) {
  expect_refused(edited("/model/file", "/etc/passwd"), "/model/file: '/etc/passwd' is an absolute");
  expect_refused(edited("/model/file", "../../etc/passwd"), "leaves the sidecar's folder");
  expect_refused(edited("/model/file", "models/../../x.off"), "leaves the sidecar's folder");
  expect_refused(edited("/model/file", ""), "/model/file: expected a file name");
  expect_refused(edited("/layers/0/texture", "/home/someone/star.png"),
                 "/layers/0/texture: '/home/someone/star.png' is an absolute");
  expect_refused(edited("/layers/0/texture", "..\\\\secret.png"), "use '/' between folders");
  EXPECT_NO_THROW(sidecar_from_json(edited("/model/file", "models/bear.off"), "d"));
  EXPECT_NO_THROW(sidecar_from_json(edited("/layers/0/texture", "bear.textures/a b.png"), "d"));
}

TEST(SidecarFindings, SaveLoadSaveIsByteExact) {
  for (const glm::vec3 light : {glm::vec3(0.4f, 0.6f, 1.f), glm::vec3(-0.3f, 0.05f, 0.7f),
                                glm::vec3(1.f, 1.f, 1.f), glm::vec3(0.f, 0.f, -3.f)}) {
    Json j = valid();
    j["light"]["vector"] = {light.x, light.y, light.z};
    const HighlightDocument first = sidecar_from_json(j.dump(), "d");
    const std::string saved = sidecar_to_json(first);
    const std::string again = sidecar_to_json(sidecar_from_json(saved, "d"));
    EXPECT_EQ(saved, again);
  }
}

// Every sidecar Glint writes validates against docs/sidecar.schema.json, as do the hand-written
// valid fixture and the schema's own limits (the refused repro file fails it too).
TEST(SidecarSchema, WrittenFilesValidateAndRefusedOnesDoNot) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "glint-schema-test";
  std::filesystem::create_directories(dir);
  std::vector<HighlightDocument> documents(3);
  documents[0] = sidecar_from_json(valid().dump(), "d");
  documents[1] = documents[0];
  documents[1].light = Light::point({1e4f, -5e3f, 2e3f});
  documents[1].camera.perspective = true;
  documents[1].ramp = "builtin:two-band";
  HighlightLayer band;
  band.method = HighlightMethod::HalfwayVector;
  band.region.kind = LayerRegion::Kind::Faces;
  band.region.faces = {0, 5, 9};
  band.anjyo.square_sigma = 0.5f;
  band.anjyo.square_n = 3;
  HighlightLayer painted;
  painted.texture = "bear.textures/star-1.png";
  painted.region.kind = LayerRegion::Kind::Component;
  painted.region.component = 2;
  painted.offsets.scale_u = 2.5f;
  painted.blend = BlendMode::Add;
  painted.anchor = SurfacePoint{12, 0.3f, 0.25f};
  documents[1].layers = {band, painted};
  documents[2].layers.clear();
  documents[2].model_file = "models/cm/elk.obj";
  // Keys on every kind of channel.
  documents.push_back(documents[1]);
  HighlightDocument& keyed = documents.back();
  keyed.timeline = {10, 80, 25, 40, {}};
  keyed.light_keys = {{10, {1e4, -5e3, 2e3}}, {80, {0, 10, 0}, Interpolation::Linear}};
  Orbit orbit;
  orbit.position = {0, 0, 5};
  keyed.camera_keys = {{10, orbit, Interpolation::Ease}};
  for (const LayerChannelInfo& c : layer_channels())
    keyed.layers[1].keys[c.channel] = {{10, c.min}, {80, c.max, Interpolation::Constant}};
  keyed.layers[1].keys.color = {{12, {0.5, 1, 0}}};
  keyed.layers[1].keys.visible = {{10, false}, {11, true}};
  keyed.layers[1].keys.texture = {{10, "builtin:sparkle"}, {20, "bear.textures/star-2.png"}};
  keyed.layers[1].anchor_mode = AnchorMode::Surface;
  keyed.layers[1].keys.pin = {{10, SurfacePoint{12, 0.3f, 0.25f}},
                              {40, SurfacePoint{7, 1.f, 0.f}, Interpolation::Linear}};
  std::string files;
  for (std::size_t i = 0; i < documents.size(); ++i) {
    const std::filesystem::path file = dir / ("written-" + std::to_string(i) + ".glint.json");
    save_sidecar(documents[i], file);
    files += " '" + file.string() + "'";
  }
  const std::string validate = std::string("/usr/bin/python3 '") + GLINT_SCHEMA_VALIDATOR + "' '"
                               + GLINT_SIDECAR_SCHEMA + "'";
  const std::string valid_fixture = test::test_data_path("sidecar/valid.glint.json").string();
  const std::string example =
      (std::filesystem::path(GLINT_EXAMPLES_DIR) / "bear-turntable.glint.json").string();
  EXPECT_EQ(std::system((validate + files + " '" + valid_fixture + "' '" + example + "'").c_str()),
            0);
  const std::string refused =
      repro("sidecar_accepts_1e300_color_cannot_reload.glint.json").string();
  EXPECT_NE(std::system((validate + " '" + refused + "' 2>/dev/null").c_str()), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace glint
