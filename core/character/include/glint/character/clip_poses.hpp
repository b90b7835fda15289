#pragma once
// A character on a document's timeline: which clip plays (the timeline names it), at which tick
// of it each frame falls, and the flattened mesh's vertices there. The clip starts on the
// timeline's first frame and holds its last pose past its end; without a clip (or on a mesh
// without a rig) every frame is the rest pose. Poses are cached, the least recently used dropped
// first, so that playing, scrubbing and the shot's solve pose each frame once.

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "glint/animation/timeline.hpp"
#include "glint/character/scene_contents.hpp"

namespace glint {

// The clip of this name; none for an empty name or one the scene lacks.
std::optional<std::size_t> find_clip(const SceneContents& scene, const std::string& name);

// The clip's tick on `frame`: (frame − first) / fps seconds after its start, within its length.
double clip_ticks(const AnimationClip& clip, const Timeline& timeline, int frame);

// `timeline` playing `clip`: its name, and a range from the first frame that shows the whole
// clip (its last frame the first at or past the clip's end). The rate and the current frame
// (moved into the range) are kept.
Timeline timeline_for_clip(const AnimationClip& clip, Timeline timeline);

// What a frame's pose depends on: the clip (none: the rest pose) and the tick in it.
struct PoseKey {
  int clip = -1;
  double ticks = 0;
  bool operator==(const PoseKey&) const = default;
};

PoseKey pose_key(const SceneContents& scene, const Timeline& timeline, int frame);
// The pose's name for Surface::set_positions(): 0 for the rest pose, never Surface's unnamed.
std::uint64_t pose_tag(const PoseKey& key);

class ClipPoses {
 public:
  // `scene` must outlive this. It keeps as many poses as fit in `bytes` (12 a vertex), at
  // least one.
  static constexpr std::size_t kDefaultBytes = std::size_t{256} << 20;
  explicit ClipPoses(const SceneContents& scene, std::size_t bytes = kDefaultBytes);
  std::size_t capacity() const { return capacity_; }

  // The vertices of the pose, posed on first use.
  std::shared_ptr<const Array<glm::vec3>> positions(const PoseKey& key);
  std::size_t cached() const { return cache_.size(); }
  std::size_t posed() const { return posed_; }  // poses computed since construction

 private:
  const SceneContents& scene_;
  std::size_t capacity_;
  std::list<std::pair<PoseKey, std::shared_ptr<const Array<glm::vec3>>>> cache_;  // newest first
  std::size_t posed_ = 0;
};

}  // namespace glint
