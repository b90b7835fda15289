#pragma once
// glTF 2.0 scenes written by the tests: meshes (each a list of primitives with a material),
// nodes with translation, rotation and scale, buffers embedded as base64 data URIs, so that one
// JSON text is the whole file. The tests know every position and face they wrote.

#include <array>
#include <string>
#include <vector>

#include "glint/character/scene_contents.hpp"
#include "glint/highlights/highlight_document.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint::test {

struct GltfPrimitive {
  TriangleMesh mesh;
  std::string material;  // a material of this name is made for it
};

struct GltfMesh {
  std::string name;
  std::vector<GltfPrimitive> primitives;
};

struct GltfNode {
  std::string name;
  int mesh = -1;  // none
  std::array<double, 3> translation{0, 0, 0};
  std::array<double, 4> rotation{0, 0, 0, 1};  // quaternion x, y, z, w
  std::array<double, 3> scale{1, 1, 1};
  std::vector<int> children;
};

// A node's translation keyed over time (seconds), interpolated linearly.
struct GltfTranslationTrack {
  int node = 0;
  std::vector<double> times;
  std::vector<std::array<double, 3>> values;
};

struct GltfAnimation {
  std::string name;
  std::vector<GltfTranslationTrack> tracks;
};

// The file's text; `roots` are the scene's top nodes.
std::string gltf_scene(const std::vector<GltfMesh>& meshes, const std::vector<GltfNode>& nodes,
                       const std::vector<int>& roots,
                       const std::vector<GltfAnimation>& animations = {});

// A character of two unit icospheres (subdivision `level`) at x = ∓offset: node "Head" (mesh
// "HeadMesh", material "Skin") at x < 0 and node "Sword" (mesh "SwordMesh", material "Steel")
// at x > 0.
std::string two_sphere_character(double offset, int level);

// The same two spheres at x = ∓1.5, with clip "Leap" (1 s): the Sword node stays at rest until
// 0.5 s, then leaps in one tick of 1/24 s to (−1.5, 4, 0), above the Head, and stays there.
std::string leaping_sword_character(int level);

// Its shot: light and camera on +z, the camera looking at (0, 2, 0) with 5 units above and below,
// the clip "Leap" on the timeline (frames 1–25 at 24 frames/s) and one projected layer "Star",
// anchored on the Sword on the first frame. `scene` is the character's, as loaded.
HighlightDocument leaping_sword_document(const SceneContents& scene);

}  // namespace glint::test
