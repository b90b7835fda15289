#pragma once
// What moves a character: its node tree (each node's rest transform relative to its parent),
// the bones that skin its vertices, and the clips' keys for the nodes they move. Posing at a
// time evaluates the clip's keys into node transforms and moves every vertex of the flattened
// mesh: a skinned one by linear blend skinning, Σ w_b · G(node_b) · O_b · p, with O_b the
// bone's offset (inverse bind) matrix and p the vertex in its mesh's space; any other by its
// node's transform, G(node) · p. With no clip (or at the rest transforms) every vertex is where
// the flattened mesh has it. Morph targets move p first, in its mesh's space:
// p = p₀ + Σ_t w_t · (p_t − p₀), the weights keyed per clip (or the file's defaults).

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

// One placed mesh's morph targets: the flattened vertices they move and, per target, each one's
// offset (target − base) in the mesh's space.
struct RigMorph {
  std::string node, mesh;                // what places it and what it is (clips name either)
  std::vector<float> default_weights;    // per target, when no clip keys them
  Array<std::uint32_t> vertices;         // flattened vertices
  std::vector<Array<glm::vec3>> deltas;  // [target][entry of `vertices`]
  friend bool operator==(const RigMorph&, const RigMorph&) = default;
};

// One morph's weights keyed in one clip (a weight per target at each key).
struct MorphTrack {
  int morph = -1;
  std::vector<TimedKey<std::vector<float>>> weights;
  friend bool operator==(const MorphTrack&, const MorphTrack&) = default;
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
  std::vector<RigMorph> morphs;
  std::vector<std::vector<MorphTrack>> clip_morph_tracks;  // per clip, like clip_tracks
  // A baked clip (a numbered mesh sequence): every vertex's position on each tick 0, 1, …,
  // blended linearly between ticks. Per clip; empty for clips of keys.
  std::vector<std::vector<Array<glm::vec3>>> clip_frames;

  // Whether clip `clip` moves anything (keys on nodes or morphs, or baked frames).
  bool animates(int clip) const;

  bool skinned() const { return !bones.empty(); }
  friend bool operator==(const Rig&, const Rig&) = default;
};

// Every node's transform to the world at `ticks` of clip `clip` (−1: the rest pose). Keys are
// interpolated linearly (rotations spherically); before the first and after the last key the
// end key holds.
std::vector<glm::dmat4> node_transforms(const Rig& rig, int clip, double ticks);

// Every morph's weights at `ticks` of clip `clip` (−1: the defaults), interpolated linearly.
std::vector<std::vector<float>> morph_weights(const Rig& rig, int clip, double ticks);

// The flattened mesh's vertex positions for the node transforms of node_transforms() and the
// morph weights of morph_weights() (none: the defaults); vertices are posed in parallel.
Array<glm::vec3> posed_positions(const Rig& rig, const std::vector<glm::dmat4>& to_world,
                                 const std::vector<std::vector<float>>& morph_weights = {});

// The pose at `ticks` of clip `clip` (−1: the rest pose): its baked frames, or its keys through
// node_transforms(), morph_weights() and skinning.
Array<glm::vec3> posed_positions(const Rig& rig, int clip, double ticks);

}  // namespace glint
