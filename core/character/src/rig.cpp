#include "glint/character/rig.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "glint/mesh/parallel.hpp"

namespace glint {

namespace {

// The value of a key list at `ticks`: the end keys hold outside their range, `mix` blends two.
template <typename T, typename Mix>
T sample(const std::vector<TimedKey<T>>& keys, double ticks, const T& rest, Mix mix) {
  if (keys.empty()) return rest;
  if (ticks <= keys.front().ticks) return keys.front().value;
  if (ticks >= keys.back().ticks) return keys.back().value;
  const auto after = std::upper_bound(keys.begin(), keys.end(), ticks,
                                      [](double t, const TimedKey<T>& k) { return t < k.ticks; });
  const auto before = after - 1;
  const double span = after->ticks - before->ticks;
  const double u = span > 0 ? (ticks - before->ticks) / span : 0.0;
  return mix(before->value, after->value, u);
}

// Translation, rotation and scale of a transform without shear: scale from the columns' lengths
// (one negated when the transform mirrors), rotation from the columns scaled back.
void decompose(const glm::dmat4& m, glm::dvec3& t, glm::dquat& r, glm::dvec3& s) {
  t = glm::dvec3(m[3]);
  glm::dmat3 basis(m);
  s = glm::dvec3(glm::length(basis[0]), glm::length(basis[1]), glm::length(basis[2]));
  if (glm::determinant(basis) < 0) s.x = -s.x;
  for (int c = 0; c < 3; ++c)
    if (s[c] != 0) basis[c] /= s[c];
  r = glm::normalize(glm::quat_cast(basis));
}

glm::dmat4 compose(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
  return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
}

}  // namespace

std::vector<glm::dmat4> node_transforms(const Rig& rig, int clip, double ticks) {
  std::vector<glm::dmat4> local(rig.nodes.size());
  for (std::size_t n = 0; n < rig.nodes.size(); ++n)
    local[n] = rig.nodes[n].rest;
  if (clip >= 0 && std::size_t(clip) < rig.clip_tracks.size())
    for (const NodeTrack& track : rig.clip_tracks[std::size_t(clip)]) {
      if (track.node < 0 || std::size_t(track.node) >= rig.nodes.size()) continue;
      // What the track leaves out keeps the rest value, taken apart from the rest transform.
      glm::dvec3 translation, scale;
      glm::dquat rotation;
      decompose(rig.nodes[std::size_t(track.node)].rest, translation, rotation, scale);
      const auto lerp = [](const glm::dvec3& a, const glm::dvec3& b, double u) {
        return glm::mix(a, b, u);
      };
      const glm::dvec3 t = sample(track.position, ticks, translation, lerp);
      const glm::dvec3 s = sample(track.scale, ticks, scale, lerp);
      const glm::dquat r = sample(track.rotation, ticks, rotation,
                                  [](const glm::dquat& a, const glm::dquat& b, double u) {
                                    return glm::normalize(glm::slerp(a, b, u));
                                  });
      local[std::size_t(track.node)] = compose(t, r, s);
    }
  std::vector<glm::dmat4> world(rig.nodes.size());
  for (std::size_t n = 0; n < rig.nodes.size(); ++n) {
    const int parent = rig.nodes[n].parent;
    world[n] = parent >= 0 ? world[std::size_t(parent)] * local[n] : local[n];
  }
  return world;
}

std::vector<std::vector<float>> morph_weights(const Rig& rig, int clip, double ticks) {
  std::vector<std::vector<float>> weights(rig.morphs.size());
  for (std::size_t m = 0; m < rig.morphs.size(); ++m)
    weights[m] = rig.morphs[m].default_weights;
  if (clip < 0 || std::size_t(clip) >= rig.clip_morph_tracks.size()) return weights;
  for (const MorphTrack& track : rig.clip_morph_tracks[std::size_t(clip)]) {
    if (track.morph < 0 || std::size_t(track.morph) >= weights.size()) continue;
    std::vector<float>& w = weights[std::size_t(track.morph)];
    w = sample(track.weights, ticks, w,
               [](const std::vector<float>& a, const std::vector<float>& b, double u) {
                 std::vector<float> out(std::max(a.size(), b.size()), 0.f);
                 for (std::size_t t = 0; t < out.size(); ++t) {
                   const double x = t < a.size() ? a[t] : 0.0, y = t < b.size() ? b[t] : 0.0;
                   out[t] = float(x + (y - x) * u);
                 }
                 return out;
               });
  }
  return weights;
}

Array<glm::vec3> posed_positions(const Rig& rig, const std::vector<glm::dmat4>& to_world,
                                 const std::vector<std::vector<float>>& morph_weights) {
  // The morph targets move the vertices in their meshes' spaces first.
  const Array<glm::vec3>* base = &rig.mesh_position;
  Array<glm::vec3> morphed;
  for (std::size_t m = 0; m < rig.morphs.size(); ++m) {
    const RigMorph& morph = rig.morphs[m];
    const std::vector<float>& w =
        m < morph_weights.size() ? morph_weights[m] : morph.default_weights;
    for (std::size_t t = 0; t < morph.deltas.size() && t < w.size(); ++t) {
      if (w[t] == 0.f) continue;
      if (morphed.empty()) {
        morphed = rig.mesh_position;
        base = &morphed;
      }
      const Array<glm::vec3>& delta = morph.deltas[t];
      for (std::size_t i = 0; i < morph.vertices.size(); ++i)
        morphed[morph.vertices[i]] += w[t] * delta[i];
    }
  }
  std::vector<glm::dmat4> skin(rig.bones.size());
  for (std::size_t b = 0; b < rig.bones.size(); ++b)
    skin[b] = to_world[std::size_t(rig.bones[b].node)] * rig.bones[b].offset;
  const auto n = std::int64_t(base->size());
  Array<glm::vec3> out(static_cast<std::size_t>(n));
  // Every vertex on its own: as many threads as the machine has.
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::int64_t v = 0; v < n; ++v) {
    const auto i = std::size_t(v);
    const glm::dvec4 p(glm::dvec3((*base)[i]), 1.0);
    const std::uint32_t begin = rig.weight_offsets[i], end = rig.weight_offsets[i + 1];
    glm::dvec3 q(0.0);
    if (begin == end) {
      q = glm::dvec3(to_world[std::size_t(rig.vertex_node[i])] * p);
    } else {
      for (std::uint32_t k = begin; k < end; ++k)
        q += double(rig.weights[k].weight) * glm::dvec3(skin[rig.weights[k].bone] * p);
    }
    out[i] = glm::vec3(q);
  }
  return out;
}

bool Rig::animates(int clip) const {
  if (clip < 0) return false;
  const auto c = std::size_t(clip);
  return !nodes.empty() || (c < clip_frames.size() && !clip_frames[c].empty());
}

Array<glm::vec3> posed_positions(const Rig& rig, int clip, double ticks) {
  if (clip >= 0 && std::size_t(clip) < rig.clip_frames.size()
      && !rig.clip_frames[std::size_t(clip)].empty()) {
    const std::vector<Array<glm::vec3>>& frames = rig.clip_frames[std::size_t(clip)];
    const double t = std::clamp(ticks, 0.0, double(frames.size() - 1));
    const auto a = std::size_t(t);
    const std::size_t b = std::min(a + 1, frames.size() - 1);
    const auto u = float(t - double(a));
    if (u == 0.f || a == b) return frames[a];
    Array<glm::vec3> out(frames[a].size());
    for (std::size_t v = 0; v < out.size(); ++v)
      out[v] = frames[a][v] + u * (frames[b][v] - frames[a][v]);
    return out;
  }
  return posed_positions(rig, node_transforms(rig, clip, ticks), morph_weights(rig, clip, ticks));
}

}  // namespace glint
