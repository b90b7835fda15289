#pragma once
// What a scene file (glTF, FBX, Collada, B3D) holds beside the flattened triangle mesh: for
// every face the part it came from, and a summary of the rig — bones, morph targets and the
// animation clips with their lengths. A mesh file (OBJ, OFF, PLY, STL) has none of it: no parts,
// no bones, no clips.

#include <cstdint>
#include <string>
#include <vector>

#include "glint/character/rig.hpp"
#include "glint/mesh/array.hpp"

namespace glint {

// One placed mesh of the scene: a mesh as a node instances it, with the material it is drawn
// with. A mesh that two nodes instance is two parts.
struct ScenePart {
  std::string mesh;       // the mesh's name in the file, or "mesh N" when it has none
  std::string material;   // the material's name, or "material N"
  std::string node;       // the node that places it, or "node N"
  std::size_t faces = 0;  // triangles of the flattened mesh that came from it
  friend bool operator==(const ScenePart&, const ScenePart&) = default;
};

struct AnimationClip {
  std::string name;               // "clip N" when the file names none
  double duration_ticks = 0;      // as the file stores it
  double ticks_per_second = 0;    // the file's rate, or kDefaultTicksPerSecond when it gives none
  bool rate_from_file = true;     // false: the file gave no rate
  std::size_t bone_channels = 0;  // nodes the clip moves
  std::size_t morph_channels = 0;
  double duration_seconds() const {
    return ticks_per_second > 0 ? duration_ticks / ticks_per_second : 0;
  }
  friend bool operator==(const AnimationClip&, const AnimationClip&) = default;
};

// The rate assumed for a clip whose file gives none (B3D and some older formats).
inline constexpr double kDefaultTicksPerSecond = 25.0;

struct SceneContents {
  std::vector<ScenePart> parts;
  Array<std::uint32_t> face_part;  // per face of the flattened mesh: index into parts
  std::vector<std::string> bones;  // distinct bone names over all meshes, in first-use order
  std::size_t morph_targets = 0;   // over all meshes
  std::vector<AnimationClip> clips;
  Rig rig;  // what poses the flattened mesh: nodes, bones, weights, the clips' keys

  bool empty() const { return parts.empty(); }
  friend bool operator==(const SceneContents&, const SceneContents&) = default;
};

// The faces whose part has this mesh, material or node name (exact, case-sensitive), in
// increasing order; empty when no part matches.
std::vector<std::uint32_t> faces_named(const SceneContents& scene, const std::string& name);

}  // namespace glint
