#include "glint/character/clip_poses.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace glint {

std::optional<std::size_t> find_clip(const SceneContents& scene, const std::string& name) {
  if (name.empty()) return std::nullopt;
  for (std::size_t c = 0; c < scene.clips.size(); ++c)
    if (scene.clips[c].name == name) return c;
  return std::nullopt;
}

double clip_ticks(const AnimationClip& clip, const Timeline& timeline, int frame) {
  const double seconds = double(frame - timeline.first) / timeline.fps;
  return std::clamp(seconds * clip.ticks_per_second, 0.0, clip.duration_ticks);
}

Timeline timeline_for_clip(const AnimationClip& clip, Timeline timeline) {
  timeline.clip = clip.name;
  // The last frame is the first whose time reaches the clip's end (a rounding hair before it
  // counts as reaching it).
  const double frames = clip.duration_seconds() * timeline.fps;
  const long span = std::lround(std::ceil(frames - 1e-6));
  timeline.last =
      int(std::min<long>(long(timeline.first) + std::max(0L, span), long(kTimelineMaxFrame)));
  timeline.current = std::clamp(timeline.current, timeline.first, timeline.last);
  return timeline;
}

PoseKey pose_key(const SceneContents& scene, const Timeline& timeline, int frame) {
  const std::optional<std::size_t> clip = find_clip(scene, timeline.clip);
  if (!clip || !scene.rig.animates(int(*clip))) return {};
  return {int(*clip), clip_ticks(scene.clips[*clip], timeline, frame)};
}

namespace {

std::uint64_t mixed(std::uint64_t x) {  // splitmix64's finaliser
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t pose_tag(const PoseKey& key) {
  if (key.clip < 0) return 0;
  const std::uint64_t tag =
      mixed(std::bit_cast<std::uint64_t>(key.ticks) ^ mixed(std::uint64_t(key.clip) + 1));
  return tag == 0 || tag == ~std::uint64_t{0} ? 1 : tag;
}

ClipPoses::ClipPoses(const SceneContents& scene, std::size_t bytes) : scene_(scene) {
  std::size_t vertices = scene.rig.mesh_position.size();
  for (const auto& frames : scene.rig.clip_frames)
    if (!frames.empty()) vertices = std::max(vertices, frames.front().size());
  capacity_ = std::max<std::size_t>(1, bytes / std::max<std::size_t>(1, 12 * vertices));
}

std::shared_ptr<const Array<glm::vec3>> ClipPoses::positions(const PoseKey& key) {
  const auto hit = std::find_if(cache_.begin(), cache_.end(),
                                [&](const auto& entry) { return entry.first == key; });
  if (hit != cache_.end()) {
    cache_.splice(cache_.begin(), cache_, hit);
    return cache_.front().second;
  }
  auto pose =
      std::make_shared<const Array<glm::vec3>>(posed_positions(scene_.rig, key.clip, key.ticks));
  ++posed_;
  cache_.emplace_front(key, pose);
  if (cache_.size() > capacity_) cache_.pop_back();
  return pose;
}

}  // namespace glint
