#pragma once
// A highlight document turned into what a view draws on one frame: the one step from document to
// renderer layers that Studio's views and `glint render --sidecar` share. A keyed document is
// tracked along its shot from the first frame (shot_solver.hpp), seen from the view's camera
// unless its camera is keyed; a still one is searched for the view's viewer (highlight_solver.hpp).
// The values drawn — offsets, colours, regions — come from `shown`, the still document of the
// frame (in Studio with the artist's changes since the key). No Qt.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "glint/highlights/highlight_solver.hpp"
#include "glint/render/document_layers.hpp"
#include "glint/shot/background_shot.hpp"
#include "glint/shot/shot_solver.hpp"

namespace glint {

class ShotScene {
 public:
  ShotScene(const Surface& surface, const CurvatureField& curvature);
  // A character: a document whose timeline plays one of `scene`'s clips is solved on each
  // frame's pose, and prepare() leaves `surface` in the pose of the frame it prepared (the rest
  // pose for a document without a clip). Draw it after set_surface()/update_pose().
  ShotScene(Surface& surface, const SceneContents& scene);
  ~ShotScene();

  // A character's keyed shot is then tracked and posed on a thread (background_shot.hpp), and
  // prepare() never waits for it: until the frame asked for is ready it returns `pending` and
  // the view keeps what it drew last; `ready` is called on the thread when it is.
  void track_in_background(std::function<void()> ready);
  BackgroundShot* background() { return background_.get(); }

  struct Frame {
    std::vector<SolvedLayer> solved;  // one per layer of `shown`, fitted to the textures
    DocumentLayers layers;            // for ToonRenderer::set_layers
    bool searched = false;            // this call searched (a new frame, light, view or region)
    double search_ms = 0;             // of the last call that searched
    std::size_t faces = 0, solved_faces = 0;  // still documents: faces searched, faces solved
    // Tracked in the background and not ready yet: the rest of the frame is the last call's
    // (its layers may refer to a `shown` gone since: do not draw them again), and the view
    // keeps drawing its last complete frame.
    bool pending = false;
  };

  // `keyed` with its keys and `shown` the still document of `frame` (the same layers); `camera`
  // and `viewer` what the view looks from. `shown` must outlive the returned layers.
  // `preview`: `shown` holds values the keys do not (Studio's changes since the key): the frame is
  // solved from `shown` itself, each layer following the maximum its tracked frame shows and
  // turned as the tracking turns it, so that the change is seen at once.
  const Frame& prepare(const HighlightDocument& keyed, const HighlightDocument& shown, int frame,
                       const CameraState& camera, const Viewer& viewer,
                       const TextureLookup& textures, bool preview = false);
  // Drops the still document's cached search (the result is the same with or without it).
  void reset() { shot_.still_solver().reset(); }
  // Tracks further frames of the keyed document last prepared, at least one and then for about
  // `budget_ms` at most;
  // true while frames of its shot remain. Studio calls it when idle, so that a later jump finds
  // its frame already tracked (frames are tracked in order, so one far ahead costs them all).
  bool track_ahead(double budget_ms);

 private:
  ShotSolver shot_;
  Surface* surface_ = nullptr;  // a character's
  const SceneContents* scene_ = nullptr;
  std::unique_ptr<BackgroundShot> background_;
  Frame frame_;
  std::size_t tracked_before_ = 0;
  HighlightDocument last_shot_;  // what the last keyed prepare() tracked
  int last_frame_ = 0;           // and the frame it prepared
  bool has_shot_ = false;
};

}  // namespace glint
