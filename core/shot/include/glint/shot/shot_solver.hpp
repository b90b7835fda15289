#pragma once
// The highlights of a shot, frame by frame, tracked along the timeline. A projector cannot simply
// be keyed: its automatic frame comes from principal directions, which are defined only up to
// sign and swap near umbilics, and its maximum may vanish. So the shot is solved in frame order
// from the range's first frame:
//
// - each projected layer follows, on frame f, the maximum nearest the one it showed on f − 1 (on
//   the first frame, the document's anchor rule, as a still document);
// - its automatic frame is turned by the quarter turn about the look axis (0, 90, 180 or 270°,
//   sizes and curvatures turning with the axes, so the footprint is unchanged) that keeps right
//   and up closest to the previous frame's: the texture never flips. Where the surface is nearly
//   umbilic (the curvatures along right and up differ by less than 10 % of their magnitudes;
//   30 % and more: fully), principal directions say nothing, and the frame keeps the previous
//   frame's axes carried onto the new tangent plane, blending smoothly into the curvature's
//   direction as the surface becomes anisotropic;
// - a maximum more than half a projector size away from the previous frame's (the nearest one
//   disappeared) is reported as a jump, never hidden.
//
// Frames are cached until the document changes (other than in its offsets, which never change
// what a layer tracks), so frame N is the same picture whether one plays, scrubs or jumps there,
// in Studio or in the CLI.
//
// A character whose timeline plays a clip is solved on each frame's pose: the solver moves the
// surface there first (clip_poses.hpp). A layer's maximum of the previous frame is carried
// through the deformation — the same face and barycentric point, now where the skin took it —
// and the nearest maximum to that point is chosen, so a highlight on the sword stays on the
// sword when the arm swings.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "glint/character/clip_poses.hpp"
#include "glint/highlights/highlight_solver.hpp"

namespace glint {

struct TrackedLayer {
  SolvedLayer solved;   // automatic and final frames as tracked
  bool jumped = false;  // the maximum moved to another place since the last frame it was found
  // How far the maximum slid over the surface since that frame: from where the previous
  // maximum's surface point is now (on a character the skin carries it; the motion of the body
  // itself is not counted). 0 on the first frame it is found.
  double slide = 0;
  // Not found on this frame: what it showed the last time it was, which the next frame follows.
  std::optional<SolvedLayer> last_found;
};

struct TrackedFrame {
  int frame = 0;
  std::vector<TrackedLayer> layers;  // one per document layer
};

// Turns a frame's axes by k quarter turns about its look axis (sizes and curvatures with them).
ProjectorFrame quarter_turned(const ProjectorFrame& frame, int k);

// The quarter turn of `frame` whose right and up lie closest to `previous`'s.
int closest_quarter_turn(const ProjectorFrame& frame, const ProjectorFrame& previous);

// Degrees of the rotation that takes one frame's axes to another's (the angle of the rotation
// matrix [right up look]ᵀ[right' up' look']), what `glint keys stability` reports.
double rotation_degrees(const ProjectorFrame& a, const ProjectorFrame& b);

// The automatic frame `frame` as tracked from `previous` (the rules above).
ProjectorFrame tracked_frame(const ProjectorFrame& frame, const ProjectorFrame& previous);

// What tracking depends on: the document without the artist's offsets (they move the projector
// off its automatic frame but never change which maximum a layer follows) and without the current
// frame, so that scrubbing and dragging a keyed highlight keep the solved frames.
HighlightDocument tracking_key(const HighlightDocument& document);

class ShotSolver {
 public:
  // A still model.
  ShotSolver(const Surface& surface, const CurvatureField& curvature);
  // A character (`scene` holds its rig and clips): frames are solved on their poses, and the
  // solver moves `surface` to them. Curvature is estimated with `options` on every pose.
  ShotSolver(Surface& surface, const SceneContents& scene, const CurvatureOptions& options = {});

  // Moves a character's surface to the pose of `frame` of the document's clip (the rest pose
  // without one), for drawing that frame; true when it moved. A still model never moves.
  bool pose(const HighlightDocument& document, int frame);
  // The solver of the surface's current pose.
  HighlightSolver& still_solver();

  // Frame `frame` of the document's range (clamped into it), tracked from its first frame.
  const TrackedFrame& solve(const HighlightDocument& document, int frame);
  // Frames solved so far for the current document.
  std::size_t cached_frames() const { return frames_.size(); }
  // Whether the frames cached are `document`'s (its tracking_key()).
  bool tracks(const HighlightDocument& document) const {
    return tracking_key(document) == document_;
  }
  // Frames solved since construction (cached ones not counted again).
  std::size_t frames_solved() const { return solved_count_; }

 private:
  TrackedFrame step(const HighlightDocument& document, int frame, const TrackedFrame* previous);
  bool move_to(const PoseKey& key);

  Surface* posable_ = nullptr;  // a character's surface, which poses move
  const SceneContents* scene_ = nullptr;
  CurvatureOptions curvature_options_;
  std::unique_ptr<ClipPoses> poses_;
  std::optional<HighlightSolver> solver_;
  std::uint64_t solver_pose_ = 0;  // the surface's pose_id() the solver was made on
  HighlightDocument document_;     // what the cache holds frames of (tracking_key of the document)
  std::vector<TrackedFrame> frames_;
  TrackedFrame result_;  // the frame asked for, with its offsets
  std::size_t solved_count_ = 0;
};

}  // namespace glint
