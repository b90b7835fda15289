// Parts by name and clip lengths, on contents written by hand.

#include <gtest/gtest.h>

#include "glint/character/scene_contents.hpp"

namespace glint {
namespace {

SceneContents knight() {
  SceneContents s;
  s.parts = {{"Body-0", "Skin", "Knight", 3},
             {"Body-1", "Steel", "Knight", 2},
             {"Blade", "Steel", "Sword", 2}};
  s.face_part = {0, 1, 0, 2, 1, 0, 2};
  return s;
}

TEST(SceneContents, FacesNamedMatchAMeshAMaterialOrANode) {
  const SceneContents s = knight();
  EXPECT_EQ(faces_named(s, "Steel"), (std::vector<std::uint32_t>{1, 3, 4, 6}));
  EXPECT_EQ(faces_named(s, "Sword"), (std::vector<std::uint32_t>{3, 6}));
  EXPECT_EQ(faces_named(s, "Body-0"), (std::vector<std::uint32_t>{0, 2, 5}));
  EXPECT_EQ(faces_named(s, "Knight").size(), 5u);
  // Exact and case-sensitive: artists' names differ by case ("Eye" and "eye" are two parts).
  EXPECT_TRUE(faces_named(s, "steel").empty());
  EXPECT_TRUE(faces_named(s, "Stee").empty());
  EXPECT_TRUE(faces_named(SceneContents{}, "Steel").empty());
}

TEST(SceneContents, AFaceWhosePartIsUnknownBelongsToNoName) {
  SceneContents s = knight();
  s.face_part.push_back(7);  // past the parts: matched by nothing, never read out of range
  EXPECT_EQ(faces_named(s, "Steel").size(), 4u);
}

TEST(SceneContents, ClipLengthInSeconds) {
  AnimationClip walk{"Walk", 48, 24, true, 19, 0};
  EXPECT_DOUBLE_EQ(walk.duration_seconds(), 2.0);
  AnimationClip unrated{"Idle", 300, kDefaultTicksPerSecond, false, 21, 0};
  EXPECT_DOUBLE_EQ(unrated.duration_seconds(), 12.0);
  EXPECT_EQ(AnimationClip{}.duration_seconds(), 0.0);
}

}  // namespace
}  // namespace glint
