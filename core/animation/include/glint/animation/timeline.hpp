#pragma once
// A document's time axis: the shot's frame range (inclusive, whole frames), its rate and the
// frame the artist is on; for a character, the animation clip it plays from its first frame.

#include <string>

namespace glint {

struct Timeline {
  int first = 1;
  int last = 120;
  double fps = 24;
  int current = 1;
  std::string clip;  // a character's clip by name; empty: the rest pose

  bool operator==(const Timeline&) const = default;
  int frame_count() const { return last - first + 1; }
};

// Limits a timeline stays within (the sidecar refuses others).
inline constexpr int kTimelineMinFrame = -1000000;
inline constexpr int kTimelineMaxFrame = 1000000;
inline constexpr double kTimelineMinFps = 1;
inline constexpr double kTimelineMaxFps = 1000;

}  // namespace glint
