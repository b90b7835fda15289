#include "glint/shot/shot_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "glint/mesh/closest_point.hpp"
#include "glint/shot/document_at_frame.hpp"

namespace glint {

ProjectorFrame quarter_turned(const ProjectorFrame& frame, int k) {
  ProjectorFrame out = frame;
  switch (((k % 4) + 4) % 4) {
    case 1:
      out.right = frame.up;
      out.up = -frame.right;
      break;
    case 2:
      out.right = -frame.right;
      out.up = -frame.up;
      break;
    case 3:
      out.right = -frame.up;
      out.up = frame.right;
      break;
    default:
      return out;
  }
  if (k % 2 != 0) {
    out.size = {frame.size.y, frame.size.x};
    out.kappa = {frame.kappa.y, frame.kappa.x};
  }
  return out;
}

int closest_quarter_turn(const ProjectorFrame& frame, const ProjectorFrame& previous) {
  int best = 0;
  float best_alignment = -3.f;
  for (int k = 0; k < 4; ++k) {
    const ProjectorFrame turned = quarter_turned(frame, k);
    const float alignment =
        glm::dot(turned.right, previous.right) + glm::dot(turned.up, previous.up);
    if (alignment > best_alignment) {
      best_alignment = alignment;
      best = k;
    }
  }
  return best;
}

namespace {

// 0 where the curvatures along the two axes are equal (umbilic), 1 from 30 % apart.
float anisotropy_weight(const glm::vec2& kappa) {
  const float magnitude = std::abs(kappa.x) + std::abs(kappa.y);
  if (!(magnitude > 0)) return 0.f;
  const float a = std::abs(kappa.x - kappa.y) / magnitude;
  const float t = std::clamp((a - 0.1f) / 0.2f, 0.f, 1.f);
  return t * t * (3 - 2 * t);
}

// `v` turned by the smallest rotation that takes unit `from` to unit `to`.
glm::vec3 carried(const glm::vec3& v, const glm::vec3& from, const glm::vec3& to) {
  const glm::vec3 axis = glm::cross(from, to);
  const float c = glm::dot(from, to);
  if (c < -0.999f) return v - 2 * glm::dot(v, from) * from;  // reversed look: mirror
  // Rodrigues with k = axis / |axis|, sin = |axis|: v c + (axis × v) + axis (axis·v) / (1 + c).
  return v * c + glm::cross(axis, v) + axis * (glm::dot(axis, v) / (1 + c));
}

}  // namespace

double rotation_degrees(const ProjectorFrame& a, const ProjectorFrame& b) {
  const double trace = glm::dot(a.right, b.right) + glm::dot(a.up, b.up) + glm::dot(a.look, b.look);
  return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) * 180 / std::numbers::pi;
}

ProjectorFrame tracked_frame(const ProjectorFrame& frame, const ProjectorFrame& previous) {
  ProjectorFrame out = quarter_turned(frame, closest_quarter_turn(frame, previous));
  // The previous axes on this tangent plane.
  glm::vec3 right = carried(previous.right, previous.look, out.look);
  right = glm::normalize(right - glm::dot(right, out.look) * out.look);
  const glm::vec3 up = glm::cross(-out.look, right);
  // The curvature's right, at most 45° from the carried one, and the share it gets.
  const float phi = std::atan2(glm::dot(out.right, up), glm::dot(out.right, right));
  const float turn = anisotropy_weight(out.kappa) * phi;
  out.right = std::cos(turn) * right + std::sin(turn) * up;
  out.up = glm::cross(-out.look, out.right);
  return out;
}

ShotSolver::ShotSolver(const Surface& surface, const CurvatureField& curvature) {
  solver_.emplace(surface, curvature);
}

ShotSolver::ShotSolver(Surface& surface, const SceneContents& scene,
                       const CurvatureOptions& options)
    : posable_(&surface),
      scene_(&scene),
      curvature_options_(options),
      poses_(std::make_unique<ClipPoses>(scene)) {}

HighlightSolver& ShotSolver::still_solver() {
  if (posable_ && (!solver_ || solver_pose_ != posable_->pose_id())) {
    // A pose's search reads the curvature of a few hundred vertices: evaluated where it reads.
    solver_.emplace(*posable_, posable_->curvature_on_demand(curvature_options_));
    solver_pose_ = posable_->pose_id();
  }
  return *solver_;
}

bool ShotSolver::move_to(const PoseKey& key) {
  // The surface says which pose it is in, whoever moved it there (Studio's views share one).
  const std::uint64_t tag = pose_tag(key);
  if (!posable_ || posable_->pose_tag() == tag) return false;
  if (key.clip < 0) {
    posable_->set_positions(posable_->rest_positions(), tag);
  } else {
    posable_->set_positions(*poses_->positions(key), tag);
  }
  return true;
}

bool ShotSolver::pose(const HighlightDocument& document, int frame) {
  if (!posable_) return false;
  const Timeline& t = document.timeline;
  return move_to(pose_key(*scene_, t, std::clamp(frame, t.first, t.last)));
}

TrackedFrame ShotSolver::step(const HighlightDocument& document, int frame,
                              const TrackedFrame* previous) {
  if (posable_) move_to(pose_key(*scene_, document.timeline, frame));
  HighlightSolver& solver = still_solver();
  HighlightDocument at = document_at_frame(document, frame);
  // Each layer follows the maximum it showed the last time it was found.
  std::vector<const SolvedLayer*> last(at.layers.size(), nullptr);
  if (previous) {
    for (std::size_t i = 0; i < at.layers.size(); ++i) {
      const TrackedLayer& p = previous->layers[i];
      last[i] = p.solved.found ? &p.solved : (p.last_found ? &*p.last_found : nullptr);
      // A layer pinned to the surface stays on its point; only its frame is tracked.
      if (!last[i] || at.layers[i].anchor_mode == AnchorMode::Surface) continue;
      const IntensityMaximum& m = last[i]->maximum;
      at.layers[i].anchor = SurfacePoint{m.face, float(m.alpha), float(m.beta)};
    }
  }
  const std::vector<SolvedLayer>& solved = solver.solve(at, viewer_of(at.camera));
  TrackedFrame out;
  out.frame = frame;
  out.layers.resize(at.layers.size());
  for (std::size_t i = 0; i < at.layers.size(); ++i) {
    TrackedLayer& t = out.layers[i];
    t.solved = solved[i];
    const SolvedLayer* p = last[i];
    if (!t.solved.found) {
      if (p) t.last_found = *p;
      continue;
    }
    if (!p) continue;
    t.solved.automatic = tracked_frame(t.solved.automatic, p->automatic);
    t.solved.frame = apply_offsets(t.solved.automatic, at.layers[i].offsets);
    const glm::vec2 size = p->automatic.size;
    // Measured from where the previous maximum's surface point is now (a character's skin may
    // have carried it).
    const IntensityMaximum& m = p->maximum;
    const glm::dvec3 carried_to =
        surface_position(solver.surface().mesh(),
                         SurfacePoint{m.face, float(m.alpha), float(m.beta)})
            .value_or(m.position);
    const double moved = glm::length(t.solved.maximum.position - carried_to);
    t.slide = moved;
    t.jumped = at.layers[i].anchor_mode == AnchorMode::Maximum
               && moved > 0.5 * double(std::max(size.x, size.y));
  }
  return out;
}

HighlightDocument tracking_key(const HighlightDocument& document) {
  HighlightDocument key = document;
  key.timeline.current = key.timeline.first;  // where the artist is changes nothing tracked
  for (HighlightLayer& l : key.layers) {
    l.offsets = {};
    for (LayerChannel c : {LayerChannel::TranslateU, LayerChannel::TranslateV,
                           LayerChannel::Rotation, LayerChannel::ScaleU, LayerChannel::ScaleV})
      l.keys[c].clear();
  }
  return key;
}

const TrackedFrame& ShotSolver::solve(const HighlightDocument& document, int frame) {
  HighlightDocument key = tracking_key(document);
  if (!(key == document_)) {
    document_ = std::move(key);
    frames_.clear();
  }
  const Timeline& t = document_.timeline;
  frame = std::clamp(frame, t.first, t.last);
  const std::size_t index = std::size_t(frame - t.first);
  while (frames_.size() <= index) {
    const int f = t.first + int(frames_.size());
    const TrackedFrame* previous = frames_.empty() ? nullptr : &frames_.back();
    TrackedFrame next = step(document_, f, previous);
    frames_.push_back(std::move(next));
    ++solved_count_;
  }
  // The offsets of this frame on the tracked automatic frames.
  result_ = frames_[index];
  const HighlightDocument at = document_at_frame(document, frame);
  for (std::size_t i = 0; i < result_.layers.size(); ++i) {
    SolvedLayer& s = result_.layers[i].solved;
    if (s.found) s.frame = apply_offsets(s.automatic, at.layers[i].offsets);
  }
  return result_;
}

}  // namespace glint
