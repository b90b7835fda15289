// A character's poses on a timeline: which tick a frame shows, and the cache of poses — bounded
// in bytes, the least recently used dropped first. The character is a baked clip of four
// frames written by hand (vertex v of frame k at (k, v, 0)), so every pose is known.

#include <gtest/gtest.h>

#include "glint/character/clip_poses.hpp"

namespace glint {
namespace {

SceneContents four_frames(std::size_t vertices) {
  SceneContents s;
  AnimationClip clip;
  clip.name = "Wave";
  clip.duration_ticks = 3;
  clip.ticks_per_second = 24;
  s.clips = {clip};
  std::vector<Array<glm::vec3>> frames(4);
  for (std::size_t k = 0; k < frames.size(); ++k)
    for (std::size_t v = 0; v < vertices; ++v)
      frames[k].push_back(glm::vec3(float(k), float(v), 0.f));
  s.rig.clip_frames = {frames};
  return s;
}

TEST(ClipPoses, AFrameShowsItsTickOfTheClip) {
  const SceneContents s = four_frames(3);
  Timeline t;
  t.first = 5;
  t.fps = 24;
  t.clip = "Wave";
  EXPECT_EQ(pose_key(s, t, 5), (PoseKey{0, 0.0}));
  EXPECT_EQ(pose_key(s, t, 7), (PoseKey{0, 2.0}));
  EXPECT_EQ(pose_key(s, t, 50), (PoseKey{0, 3.0})) << "past the end: the last pose";
  t.clip = "Walk";
  EXPECT_EQ(pose_key(s, t, 7), PoseKey{}) << "a clip the character lacks: the rest pose";
  EXPECT_EQ(pose_tag(PoseKey{}), 0u);
  EXPECT_NE(pose_tag(PoseKey{0, 1.0}), pose_tag(PoseKey{0, 2.0}));
  EXPECT_NE(pose_tag(PoseKey{0, 1.0}), 0u);
}

TEST(ClipPoses, TheCacheKeepsWhatFitsAndDropsTheLeastRecentlyUsed) {
  const SceneContents s = four_frames(1000);  // 12 kB a pose
  ClipPoses poses(s, 2 * 12000 + 100);        // room for two
  ASSERT_EQ(poses.capacity(), 2u);
  EXPECT_EQ((*poses.positions({0, 1.0}))[7], glm::vec3(1, 7, 0));
  EXPECT_EQ((*poses.positions({0, 2.0}))[7], glm::vec3(2, 7, 0));
  EXPECT_EQ(poses.posed(), 2u);
  poses.positions({0, 1.0});  // used again: 2.0 is now the least recent
  EXPECT_EQ(poses.posed(), 2u) << "a cached pose is not posed again";
  EXPECT_EQ((*poses.positions({0, 1.5}))[7], glm::vec3(1.5f, 7, 0));  // drops 2.0
  EXPECT_EQ(poses.cached(), 2u);
  poses.positions({0, 1.0});
  EXPECT_EQ(poses.posed(), 3u) << "1.0 was kept";
  poses.positions({0, 2.0});
  EXPECT_EQ(poses.posed(), 4u) << "2.0 was dropped";
  // However little room there is, one pose is kept.
  ClipPoses tight(s, 10);
  EXPECT_EQ(tight.capacity(), 1u);
}

}  // namespace
}  // namespace glint
