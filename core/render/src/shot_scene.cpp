#include "glint/render/shot_scene.hpp"

#include <algorithm>

#include "glint/mesh/elapsed.hpp"

namespace glint {

namespace {
constexpr std::chrono::microseconds kBackgroundWait{4000};
}  // namespace

ShotScene::ShotScene(const Surface& surface, const CurvatureField& curvature)
    : shot_(surface, curvature) {}

ShotScene::ShotScene(Surface& surface, const SceneContents& scene)
    : shot_(surface, scene), surface_(&surface), scene_(&scene) {}

ShotScene::~ShotScene() = default;

void ShotScene::track_in_background(std::function<void()> ready) {
  if (surface_)
    background_ = std::make_unique<BackgroundShot>(*surface_, *scene_, std::move(ready));
}

const ShotScene::Frame& ShotScene::prepare(const HighlightDocument& keyed,
                                           const HighlightDocument& shown, int frame,
                                           const CameraState& camera, const Viewer& viewer,
                                           const TextureLookup& textures, bool preview) {
  if (keyed.animated()) {
    // The shot as it is rendered, seen from this camera unless the camera is keyed.
    const auto start = std::chrono::steady_clock::now();
    HighlightDocument shot = keyed;
    if (shot.camera_keys.empty()) shot.camera = camera;
    std::optional<TrackedFrame> taken;
    if (background_) {
      background_->request(shot, frame, surface_->pose_tag());
      // A few milliseconds at most: a small character's frame is drawn once, and a large one's
      // never holds the view up.
      taken = background_->take(shot, frame, *surface_, kBackgroundWait);  // and its pose
      frame_.pending = !taken;
      if (!taken) return frame_;
      frame_.faces = frame_.solved_faces = 0;  // the searches ran on the thread, inside tracking
    }
    const TrackedFrame& tracked = taken ? *taken : shot_.solve(shot, frame);
    if (!taken) shot_.pose(shot, frame);  // a character is drawn in this frame's pose
    last_shot_ = std::move(shot);
    last_frame_ = frame;
    has_shot_ = true;
    frame_.solved.resize(tracked.layers.size());
    for (std::size_t i = 0; i < frame_.solved.size(); ++i) {
      SolvedLayer& s = frame_.solved[i];
      s = tracked.layers[i].solved;
      // The offsets shown (changes since the key included) on the tracked automatic frame.
      if (s.found && i < shown.layers.size())
        s.frame = apply_offsets(s.automatic, shown.layers[i].offsets);
    }
    frame_.searched = shot_.frames_solved() != tracked_before_;
    tracked_before_ = shot_.frames_solved();
    if (preview && shown.layers.size() == tracked.layers.size()) {
      HighlightDocument still = shown;
      for (std::size_t i = 0; i < still.layers.size(); ++i) {
        const SolvedLayer& t = tracked.layers[i].solved;
        if (t.found && still.layers[i].anchor_mode == AnchorMode::Maximum)
          still.layers[i].anchor =
              SurfacePoint{t.maximum.face, float(t.maximum.alpha), float(t.maximum.beta)};
      }
      HighlightSolver& still_solver = shot_.still_solver();
      const std::vector<SolvedLayer>& solved = still_solver.solve(still, viewer);
      for (std::size_t i = 0; i < solved.size(); ++i) {
        SolvedLayer s = solved[i];
        const SolvedLayer& t = tracked.layers[i].solved;
        if (s.found && t.found) s.automatic = tracked_frame(s.automatic, t.automatic);
        if (s.found) s.frame = apply_offsets(s.automatic, shown.layers[i].offsets);
        frame_.solved[i] = s;
      }
      frame_.searched = frame_.searched || still_solver.stats().searched;
    }
    if (frame_.searched) {
      frame_.search_ms = ms_since(start);
      frame_.faces = frame_.solved_faces = 0;
    }
  } else {
    has_shot_ = false;
    frame_.pending = false;
    shot_.pose(shown, frame);  // the rest pose
    HighlightSolver& still = shot_.still_solver();
    frame_.solved = still.solve(shown, viewer);
    const SolveStats& s = still.stats();
    frame_.searched = s.searched;
    if (s.searched) {
      frame_.search_ms = s.search_ms;
      frame_.faces = s.faces;
      frame_.solved_faces = s.solved;
    }
  }
  frame_.layers = document_layers(shown, frame_.solved, textures);
  return frame_;
}

bool ShotScene::track_ahead(double budget_ms) {
  if (!has_shot_ || background_) return false;  // the thread tracks ahead by itself
  const Timeline& t = last_shot_.timeline;
  const std::size_t count = std::size_t(std::max(0, t.frame_count()));
  const auto start = std::chrono::steady_clock::now();
  const std::size_t before = shot_.cached_frames();
  // At least one frame per call, however small the budget, so that idle calls always progress.
  while (shot_.cached_frames() < count
         && (shot_.cached_frames() == before || ms_since(start) < budget_ms))
    shot_.solve(last_shot_, t.first + int(shot_.cached_frames()));
  shot_.pose(last_shot_, last_frame_);      // back to the frame on show
  tracked_before_ = shot_.frames_solved();  // frames tracked ahead are no search of a frame shown
  return shot_.cached_frames() < count;
}

}  // namespace glint
