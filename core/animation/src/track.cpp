#include "glint/animation/track.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "glint/animation/orbit.hpp"

namespace glint {

namespace {

// A scalar curve through the keys' values read by `value(key)`; `period` > 0: values are angles
// and each segment turns the shorter way.
template <class T, class Value>
double evaluate_curve(const Track<T>& track, double frame, double period, Value value) {
  const bool angle = period > 0;
  // x in [−period/2, period/2]: the shorter way from one angle to another.
  const auto shorter_turn = [period](double x) { return std::remainder(x, period); };
  const TrackPosition at = locate(track, frame);
  const std::size_t i = at.key;
  const double v0 = value(track[i]);
  if (!at.between) return v0;
  const double raw1 = value(track[i + 1]);
  const double v1 = angle ? v0 + shorter_turn(raw1 - v0) : raw1;
  const Interpolation interpolation = track[i].interpolation;
  if (interpolation != Interpolation::Smooth) return v0 + eased(interpolation, at.t) * (v1 - v0);
  SmoothWindow w{double(track[i].frame), v0, double(track[i + 1].frame), v1, {}, {}, {}, {}};
  if (i > 0) {
    const double raw = value(track[i - 1]);
    w.f_before = track[i - 1].frame;
    w.v_before = angle ? v0 - shorter_turn(v0 - raw) : raw;
  }
  if (i + 2 < track.size()) {
    const double raw = value(track[i + 2]);
    w.f_after = track[i + 2].frame;
    w.v_after = angle ? v1 + shorter_turn(raw - raw1) : raw;
  }
  return smooth_segment(w, at.t);
}

}  // namespace

double clamped_slope(double f0, double v0, double f1, double v1, double f2, double v2) {
  const double d0 = (v1 - v0) / (f1 - f0), d1 = (v2 - v1) / (f2 - f1);
  if (!(d0 * d1 > 0)) return 0;  // extremum or plateau: flat
  const double chord = (v2 - v0) / (f2 - f0);
  const double limit = 3 * std::min(std::abs(d0), std::abs(d1));
  return std::copysign(std::min(std::abs(chord), limit), chord);
}

double smooth_segment(const SmoothWindow& w, double t) {
  const double frames = w.f1 - w.f0;
  const double m0 =
      w.f_before ? clamped_slope(*w.f_before, *w.v_before, w.f0, w.v0, w.f1, w.v1) : 0.0;
  const double m1 = w.f_after ? clamped_slope(w.f0, w.v0, w.f1, w.v1, *w.f_after, *w.v_after) : 0.0;
  return hermite(w.v0, w.v1, m0 * frames, m1 * frames, t);
}

double evaluate_scalar(const Track<double>& track, double frame, double fallback, double period) {
  if (track.empty()) return fallback;
  return evaluate_curve(track, frame, period, [](const Key<double>& k) { return k.value; });
}

glm::dvec3 evaluate_components(const Track<glm::dvec3>& track, double frame,
                               const glm::dvec3& fallback) {
  if (track.empty()) return fallback;
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c)
    out[c] =
        evaluate_curve(track, frame, 0.0, [c](const Key<glm::dvec3>& k) { return k.value[c]; });
  return out;
}

double segment_progress(Interpolation interpolation, double t, double d_before, double d,
                        double d_after, double frames_before, double frames, double frames_after,
                        bool reverses_at_start, bool reverses_at_end) {
  if (!(d > 0)) return 0;  // the two keys are equal: any progress gives the same value
  if (interpolation != Interpolation::Smooth) return eased(interpolation, t);
  // The smooth curve through the cumulative distance (−d_before, 0, d, d + d_after).
  SmoothWindow w{0, 0, frames, d, {}, {}, {}, {}};
  if (frames_before > 0 && !reverses_at_start) {
    w.f_before = -frames_before;
    w.v_before = -d_before;
  }
  if (frames_after > 0 && !reverses_at_end) {
    w.f_after = frames + frames_after;
    w.v_after = d + d_after;
  }
  return std::clamp(smooth_segment(w, t) / d, 0.0, 1.0);
}

// Shared by directions and orbits: the segment's progress from the distances to the neighbours.
template <class T, class Distance, class Reverses>
double progress_along(const Track<T>& track, const TrackPosition& at, Distance distance,
                      Reverses reverses) {
  const std::size_t i = at.key;
  const double d = distance(track[i].value, track[i + 1].value);
  double d_before = 0, d_after = 0, f_before = 0, f_after = 0;
  bool turn_start = false, turn_end = false;
  if (i > 0) {
    d_before = distance(track[i - 1].value, track[i].value);
    f_before = track[i].frame - track[i - 1].frame;
    turn_start = reverses(track[i - 1].value, track[i].value, track[i + 1].value);
  }
  if (i + 2 < track.size()) {
    d_after = distance(track[i + 1].value, track[i + 2].value);
    f_after = track[i + 2].frame - track[i + 1].frame;
    turn_end = reverses(track[i].value, track[i + 1].value, track[i + 2].value);
  }
  return segment_progress(track[i].interpolation, at.t, d_before, d, d_after, f_before,
                          track[i + 1].frame - track[i].frame, f_after, turn_start, turn_end);
}

glm::dvec3 evaluate_direction(const Track<glm::dvec3>& track, double frame,
                              const glm::dvec3& fallback) {
  if (track.empty()) return fallback;
  const TrackPosition at = locate(track, frame);
  const glm::dvec3 a = glm::normalize(track[at.key].value);
  if (!at.between) return a;
  const glm::dvec3 b = glm::normalize(track[at.key + 1].value);
  const auto distance = [](const glm::dvec3& p, const glm::dvec3& q) {
    return arc(glm::normalize(p), glm::normalize(q));
  };
  // The path turns back at q when it leaves q against the way it came.
  const auto reverses = [](const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
    return glm::dot(glm::normalize(r) - glm::normalize(q), glm::normalize(q) - glm::normalize(p))
           < 0;
  };
  return slerp(a, b, progress_along(track, at, distance, reverses));
}

Orbit evaluate_orbit(const Track<Orbit>& track, double frame, const Orbit& fallback) {
  if (track.empty()) return fallback;
  const TrackPosition at = locate(track, frame);
  if (!at.between) return track[at.key].value;
  const auto reverses = [](const Orbit& p, const Orbit& q, const Orbit& r) {
    return glm::dot(r.position - q.position, q.position - p.position) < 0;
  };
  const double s = progress_along(track, at, orbit_distance, reverses);
  return interpolate_orbit(track[at.key].value, track[at.key + 1].value, s);
}

}  // namespace glint
