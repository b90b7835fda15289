#pragma once
// Keys on whole frames and the curves through them. A track is a list of keys sorted by frame,
// at most one per frame; before its first key a track holds the first value, after its last the
// last one; a track without keys leaves the static value in place. Evaluation works at any real
// frame (playback at another rate, motion blur) and is a pure function of the keys.
//
// Scalars follow the cubic of their interpolation (interpolation.hpp). Values that are not
// scalars — a direction, a camera — move along their own path (a great circle, an orbit) with a
// progress s ∈ [0, 1] per segment; for smooth keys the progress is the smooth curve through the
// cumulative distance along the keys, so that speed is continuous through a key and no segment
// overshoots its ends.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/animation/interpolation.hpp"

namespace glint {

template <class T>
struct Key {
  int frame = 1;
  T value{};
  Interpolation interpolation = Interpolation::Smooth;

  bool operator==(const Key&) const = default;
};

template <class T>
using Track = std::vector<Key<T>>;

// Where a frame falls among the keys.
struct TrackPosition {
  std::size_t key = 0;   // the key in effect, or the first key of the segment
  double t = 0;          // within the segment [key, key + 1], when between two keys
  bool between = false;  // false: before the first key, on a key, or after the last
};

template <class T>
TrackPosition locate(const Track<T>& track, double frame) {
  if (track.empty() || frame <= track.front().frame) return {};
  if (frame >= track.back().frame) return {track.size() - 1, 0, false};
  const auto next = std::upper_bound(track.begin(), track.end(), frame,
                                     [](double f, const Key<T>& k) { return f < k.frame; });
  const std::size_t i = std::size_t(next - track.begin()) - 1;
  const double f0 = track[i].frame, f1 = track[i + 1].frame;
  if (frame == f0) return {i, 0, false};
  return {i, (frame - f0) / (f1 - f0), true};
}

// The automatic clamped slope (value per frame) at a key between two others: zero where the key
// is an extremum or a plateau, else the neighbours' chord slope limited to three times the
// smaller adjacent slope (the Fritsch–Carlson bound, under which a cubic Hermite segment stays
// monotone, so it never leaves the range of its two keys).
double clamped_slope(double f0, double v0, double f1, double v1, double f2, double v2);

// Scalar curve of a smooth segment from key i to i + 1 at t, with the neighbours i − 1 and
// i + 2 where they exist (flat at the ends of the track).
struct SmoothWindow {
  double f0, v0, f1, v1;
  std::optional<double> f_before, v_before, f_after, v_after;
};
double smooth_segment(const SmoothWindow& window, double t);

// A scalar track at a frame; `fallback` when it has no keys. `period` > 0: values are angles of
// that period (360 for degrees) and each segment turns the shorter way round (the result may then
// differ from the keys by whole periods).
double evaluate_scalar(const Track<double>& track, double frame, double fallback,
                       double period = 0);

// Component by component (colours, a point light's position).
glm::dvec3 evaluate_components(const Track<glm::dvec3>& track, double frame,
                               const glm::dvec3& fallback);

// Unit directions along great circles, the shorter arc between two keys (a light's direction).
glm::dvec3 evaluate_direction(const Track<glm::dvec3>& track, double frame,
                              const glm::dvec3& fallback);

// Stepped values (visible, texture): the last key at or before the frame.
template <class T>
const T& evaluate_stepped(const Track<T>& track, double frame, const T& fallback) {
  if (track.empty()) return fallback;
  return track[locate(track, frame).key].value;
}

// Progress s ∈ [0, 1] of the segment starting at key i (between == true) for values with
// distances d[j] = distance(key j, key j + 1); `reverses[j]`: the path turns back at key j (its
// slope is then zero, as a scalar's is at an extremum). Shared by directions and cameras.
double segment_progress(Interpolation interpolation, double t, double d_before, double d,
                        double d_after, double frames_before, double frames, double frames_after,
                        bool reverses_at_start, bool reverses_at_end);

// True when frames increase strictly (what a track must satisfy).
template <class T>
bool frames_increase(const Track<T>& track) {
  for (std::size_t i = 1; i < track.size(); ++i)
    if (track[i].frame <= track[i - 1].frame) return false;
  return true;
}

// Inserts or replaces the key on its frame, keeping the track sorted.
template <class T>
void set_key(Track<T>& track, const Key<T>& key) {
  auto at = std::lower_bound(track.begin(), track.end(), key.frame,
                             [](const Key<T>& k, int f) { return k.frame < f; });
  if (at != track.end() && at->frame == key.frame)
    *at = key;
  else
    track.insert(at, key);
}

}  // namespace glint
