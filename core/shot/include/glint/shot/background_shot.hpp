#pragma once
// A character's shot tracked on a thread of its own (shot_solver.hpp), for a view that must never
// wait for a pose: the view asks for a frame and keeps drawing the last complete one until that
// frame's track and pose are both ready, then takes them together.
//
// The thread owns a surface made from the view's rest mesh and copies of the scene, so it shares
// nothing with the view but what it hands over under a lock: a tracked frame, and the pose
// (Surface::PoseArrays; its whole curvature when the shot has halfway-vector layers) that the
// view's surface adopts without computing it again. After the frame asked for it tracks the rest of
// the shot ahead, one frame at a time, and takes up a new request between any two frames. Its
// frames are ShotSolver's, to the bit.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "glint/shot/shot_solver.hpp"

namespace glint {

class BackgroundShot {
 public:
  // `ready` is called on the thread whenever a frame asked for can be taken.
  BackgroundShot(const Surface& surface, const SceneContents& scene, std::function<void()> ready,
                 const CurvatureOptions& options = {});
  ~BackgroundShot();  // stops the thread after its current step
  BackgroundShot(const BackgroundShot&) = delete;
  BackgroundShot& operator=(const BackgroundShot&) = delete;

  // Asks for frame `frame` of `shot`, to be drawn on a surface now in the pose `shown_pose` (its
  // pose_tag(): a pose the view already has is not copied again). Returns at once; asking again
  // for the same costs nothing.
  void request(const HighlightDocument& shot, int frame, std::uint64_t shown_pose);
  // Frame `frame` of `shot` once it is ready: `surface` (the view's) is moved to its pose unless
  // it is there already, and the tracked frame is returned. Empty until then; `wait` is how long
  // it may wait for the thread (a small character's pose takes less than a millisecond: a view
  // that waits that long draws each frame once instead of twice).
  std::optional<TrackedFrame> take(const HighlightDocument& shot, int frame, Surface& surface,
                                   std::chrono::microseconds wait = {});

  // Why the thread stopped tracking (it failed on a frame), or empty.
  std::string error() const;
  // Holds the thread before its next step: what a view shows while a frame is not ready.
  void set_paused(bool paused);

 private:
  struct Job {
    HighlightDocument key;  // tracking_key(shot)
    HighlightDocument shot;
    int frame = 0;
  };
  struct Published {
    HighlightDocument key;
    int frame = 0;
    TrackedFrame tracked;
    std::uint64_t pose_tag = 0;
    std::optional<Surface::PoseArrays> pose;  // none once taken, or when the view had it
  };
  void run();
  // One frame of work for `job`; the frame asked for, when it is the one tracked now.
  std::optional<Published> step(const Job& job, bool ahead, std::uint64_t shown_pose);

  // The thread's own.
  TriangleMesh rest_;
  SceneContents scene_;
  CurvatureOptions options_;
  std::unique_ptr<Surface> surface_;
  std::unique_ptr<ShotSolver> solver_;

  // Shared, under the lock.
  mutable std::mutex mutex_;
  std::condition_variable wake_;          // the thread: a request, a pause lifted, the end
  std::condition_variable published_cv_;  // take(): a frame published
  std::function<void()> ready_;
  std::optional<Job> job_;
  std::uint64_t serial_ = 0, done_ = 0;  // the job asked for last, and the last one published
  std::uint64_t shown_pose_ = 0;
  bool ahead_ = false;  // frames of the job's shot remain to be tracked
  bool paused_ = false, stop_ = false;
  std::optional<Published> published_;
  std::string error_;

  std::thread thread_;  // last: it starts once everything above exists
};

}  // namespace glint
