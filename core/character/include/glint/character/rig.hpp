#pragma once
// What moves a character: its node tree (each node's rest transform relative to its parent),
// the bones that skin its vertices, and the clips' keys for the nodes they move. Posing at a
// time evaluates the clip's keys into node transforms and moves every vertex of the flattened
// mesh: a skinned one by linear blend skinning, Σ w_b · G(node_b) · O_b · p, with O_b the
// bone's offset (inverse bind) matrix and p the vertex in its mesh's space; any other by its
// node's transform, G(node) · p. With no clip (or at the rest transforms) every vertex is where
// the flattened mesh has it.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "glint/mesh/array.hpp"

namespace glint {

struct RigNode {
  std::string name;
  int parent = -1;       // index of the parent node, which comes earlier; −1 for the root
  glm::dmat4 rest{1.0};  // local transform, relative to the parent
  friend bool operator==(const RigNode&, const RigNode&) = default;
};

struct RigBone {
  int node = -1;           // the node whose transform moves it
  glm::dmat4 offset{1.0};  // from the mesh's space to the bone's, at the bind pose
  friend bool operator==(const RigBone&, const RigBone&) = default;
};

struct BoneWeight {
  std::uint32_t bone = 0;
  float weight = 0;
  friend bool operator==(const BoneWeight&, const BoneWeight&) = default;
};

template <typename T>
struct TimedKey {
  double ticks = 0;
  T value{};
  friend bool operator==(const TimedKey&, const TimedKey&) = default;
};

// One node's keys in one clip; a missing kind keeps the node's rest value of it.
struct NodeTrack {
  int node = -1;
  std::vector<TimedKey<glm::dvec3>> position, scale;
  std::vector<TimedKey<glm::dquat>> rotation;
  friend bool operator==(const NodeTrack&, const NodeTrack&) = default;
};

struct Rig {
  std::vector<RigNode> nodes;
  std::vector<RigBone> bones;
  // Per vertex of the flattened mesh: its node, its position in its mesh's own space, and its
  // bone weights (weights[weight_offsets[v] .. weight_offsets[v + 1]), summing to 1 or empty).
  Array<std::int32_t> vertex_node;
  Array<glm::vec3> mesh_position;
  Array<std::uint32_t> weight_offsets{0};
  Array<BoneWeight> weights;
  // Per clip (the order of SceneContents::clips): the tracks of the nodes it moves.
  std::vector<std::vector<NodeTrack>> clip_tracks;

  bool skinned() const { return !bones.empty(); }
  friend bool operator==(const Rig&, const Rig&) = default;
};

// Every node's transform to the world at `ticks` of clip `clip` (−1: the rest pose). Keys are
// interpolated linearly (rotations spherically); before the first and after the last key the
// end key holds.
std::vector<glm::dmat4> node_transforms(const Rig& rig, int clip, double ticks);

// The flattened mesh's vertex positions for the node transforms of node_transforms(); vertices
// are posed in parallel.
Array<glm::vec3> posed_positions(const Rig& rig, const std::vector<glm::dmat4>& to_world);

}  // namespace glint
