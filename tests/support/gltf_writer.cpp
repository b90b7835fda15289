#include "gltf_writer.hpp"

#include <cstdint>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "glint/character/clip_poses.hpp"

#include "shapes.hpp"

namespace glint::test {
namespace {

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= std::uint8_t(bytes[i + 2]);
    out += digits[(n >> 18) & 63];
    out += digits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

template <typename T>
void append(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

}  // namespace

std::string gltf_scene(const std::vector<GltfMesh>& meshes, const std::vector<GltfNode>& nodes,
                       const std::vector<int>& roots,
                       const std::vector<GltfAnimation>& animations) {
  using nlohmann::json;
  json j;
  j["asset"] = {{"version", "2.0"}};
  j["buffers"] = json::array();
  j["bufferViews"] = json::array();
  j["accessors"] = json::array();
  j["materials"] = json::array();
  j["meshes"] = json::array();
  // One buffer per primitive: positions (float VEC3), then indices (uint32).
  for (const GltfMesh& mesh : meshes) {
    json primitives = json::array();
    for (const GltfPrimitive& p : mesh.primitives) {
      std::string bytes;
      glm::vec3 lo(1e30f), hi(-1e30f);
      for (const glm::vec3& v : p.mesh.positions) {
        append(bytes, v.x), append(bytes, v.y), append(bytes, v.z);
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
      }
      const std::size_t position_bytes = bytes.size();
      for (const glm::uvec3& t : p.mesh.triangles)
        append(bytes, t.x), append(bytes, t.y), append(bytes, t.z);
      const std::size_t buffer = j["buffers"].size(), view = j["bufferViews"].size(),
                        accessor = j["accessors"].size();
      j["buffers"].push_back({{"byteLength", bytes.size()},
                              {"uri", "data:application/octet-stream;base64," + base64(bytes)}});
      j["bufferViews"].push_back(
          {{"buffer", buffer}, {"byteOffset", 0}, {"byteLength", position_bytes}});
      j["bufferViews"].push_back({{"buffer", buffer},
                                  {"byteOffset", position_bytes},
                                  {"byteLength", bytes.size() - position_bytes}});
      j["accessors"].push_back({{"bufferView", view},
                                {"componentType", 5126},
                                {"count", p.mesh.vertex_count()},
                                {"type", "VEC3"},
                                {"min", {lo.x, lo.y, lo.z}},
                                {"max", {hi.x, hi.y, hi.z}}});
      j["accessors"].push_back({{"bufferView", view + 1},
                                {"componentType", 5125},
                                {"count", 3 * p.mesh.face_count()},
                                {"type", "SCALAR"}});
      const std::size_t material = j["materials"].size();
      j["materials"].push_back({{"name", p.material}});
      primitives.push_back({{"attributes", {{"POSITION", accessor}}},
                            {"indices", accessor + 1},
                            {"material", material}});
    }
    j["meshes"].push_back({{"name", mesh.name}, {"primitives", primitives}});
  }
  json out_nodes = json::array();
  for (const GltfNode& n : nodes) {
    json node = {{"name", n.name},
                 {"translation", n.translation},
                 {"rotation", n.rotation},
                 {"scale", n.scale}};
    if (n.mesh >= 0) node["mesh"] = n.mesh;
    if (!n.children.empty()) node["children"] = n.children;
    out_nodes.push_back(node);
  }
  j["nodes"] = out_nodes;
  // One buffer per track: its times (float SCALAR), then its values (float VEC3).
  json out_animations = json::array();
  for (const GltfAnimation& a : animations) {
    json samplers = json::array(), channels = json::array();
    for (const GltfTranslationTrack& t : a.tracks) {
      std::string bytes;
      for (const double time : t.times)
        append(bytes, float(time));
      const std::size_t time_bytes = bytes.size();
      for (const auto& v : t.values)
        append(bytes, float(v[0])), append(bytes, float(v[1])), append(bytes, float(v[2]));
      const std::size_t buffer = j["buffers"].size(), view = j["bufferViews"].size(),
                        accessor = j["accessors"].size();
      j["buffers"].push_back({{"byteLength", bytes.size()},
                              {"uri", "data:application/octet-stream;base64," + base64(bytes)}});
      j["bufferViews"].push_back(
          {{"buffer", buffer}, {"byteOffset", 0}, {"byteLength", time_bytes}});
      j["bufferViews"].push_back({{"buffer", buffer},
                                  {"byteOffset", time_bytes},
                                  {"byteLength", bytes.size() - time_bytes}});
      j["accessors"].push_back({{"bufferView", view},
                                {"componentType", 5126},
                                {"count", t.times.size()},
                                {"type", "SCALAR"},
                                {"min", {float(t.times.front())}},
                                {"max", {float(t.times.back())}}});
      j["accessors"].push_back({{"bufferView", view + 1},
                                {"componentType", 5126},
                                {"count", t.values.size()},
                                {"type", "VEC3"}});
      channels.push_back(
          {{"sampler", samplers.size()}, {"target", {{"node", t.node}, {"path", "translation"}}}});
      samplers.push_back(
          {{"input", accessor}, {"output", accessor + 1}, {"interpolation", "LINEAR"}});
    }
    out_animations.push_back({{"name", a.name}, {"samplers", samplers}, {"channels", channels}});
  }
  if (!animations.empty()) j["animations"] = out_animations;
  j["scenes"] = {{{"nodes", roots}}};
  j["scene"] = 0;
  return j.dump();
}

std::string two_sphere_character(double offset, int level) {
  const TriangleMesh sphere = make_icosphere(level, 1.0);
  std::vector<GltfNode> nodes(2);
  nodes[0].name = "Head";
  nodes[0].mesh = 0;
  nodes[0].translation = {-offset, 0, 0};
  nodes[1].name = "Sword";
  nodes[1].mesh = 1;
  nodes[1].translation = {offset, 0, 0};
  return gltf_scene({{"HeadMesh", {{sphere, "Skin"}}}, {"SwordMesh", {{sphere, "Steel"}}}}, nodes,
                    {0, 1});
}

std::string leaping_sword_character(int level) {
  const TriangleMesh sphere = make_icosphere(level, 1.0);
  std::vector<GltfNode> nodes(2);
  nodes[0].name = "Head";
  nodes[0].mesh = 0;
  nodes[0].translation = {-1.5, 0, 0};
  nodes[1].name = "Sword";
  nodes[1].mesh = 1;
  nodes[1].translation = {1.5, 0, 0};
  GltfAnimation leap{"Leap",
                     {{1,
                       {0.0, 0.5, 0.5 + 1.0 / 24, 1.0},
                       {{{1.5, 0, 0}}, {{1.5, 0, 0}}, {{-1.5, 4, 0}}, {{-1.5, 4, 0}}}}}};
  return gltf_scene({{"HeadMesh", {{sphere, "Skin"}}}, {"SwordMesh", {{sphere, "Steel"}}}}, nodes,
                    {0, 1}, {leap});
}

HighlightDocument leaping_sword_document(const SceneContents& scene) {
  HighlightDocument d;
  d.model_file = "leap.gltf";
  d.light = Light::directional({0, 0, 1});
  d.camera.position = {0, 2, 20};
  d.camera.focal_point = {0, 2, 0};
  d.camera.parallel_scale = 5;
  d.timeline = timeline_for_clip(scene.clips.at(0), Timeline{});
  HighlightLayer star;
  star.id = 1;
  star.name = "Star";
  star.anchor = SurfacePoint{faces_named(scene, "Steel").at(0), 0.3f, 0.3f};
  d.layers = {star};
  return d;
}

}  // namespace glint::test
