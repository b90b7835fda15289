#include "glint/shot/background_shot.hpp"

#include <algorithm>
#include <exception>

namespace glint {

namespace {

TriangleMesh rest_mesh(const Surface& surface) {
  TriangleMesh mesh = surface.mesh();
  mesh.positions = surface.rest_positions();
  return mesh;
}

}  // namespace

BackgroundShot::BackgroundShot(const Surface& surface, const SceneContents& scene,
                               std::function<void()> ready, const CurvatureOptions& options)
    : rest_(rest_mesh(surface)),
      scene_(scene),
      options_(options),
      ready_(std::move(ready)),
      thread_([this] { run(); }) {}

BackgroundShot::~BackgroundShot() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void BackgroundShot::request(const HighlightDocument& shot, int frame, std::uint64_t shown_pose) {
  HighlightDocument key = tracking_key(shot);
  std::lock_guard lock(mutex_);
  shown_pose_ = shown_pose;
  if (job_ && job_->frame == frame && job_->key == key) {
    // The frame is asked for already; published without its pose only if the view had it then.
    const bool lacks_pose =
        done_ == serial_ && published_ && published_->pose_tag != shown_pose && !published_->pose;
    if (!lacks_pose) return;
  } else {
    job_ = Job{std::move(key), shot, frame};
  }
  ++serial_;
  wake_.notify_all();
}

std::optional<TrackedFrame> BackgroundShot::take(const HighlightDocument& shot, int frame,
                                                 Surface& surface, std::chrono::microseconds wait) {
  const HighlightDocument key = tracking_key(shot);
  std::unique_lock lock(mutex_);
  const auto is_ready = [&] {
    return published_ && published_->frame == frame && published_->key == key;
  };
  if (wait.count() > 0)
    published_cv_.wait_for(lock, wait, [&] { return is_ready() || !error_.empty(); });
  if (!is_ready()) return std::nullopt;
  if (surface.pose_tag() != published_->pose_tag) {
    if (!published_->pose) return std::nullopt;
    surface.adopt_pose(std::move(*published_->pose));
    published_->pose.reset();
  }
  return published_->tracked;
}

std::string BackgroundShot::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void BackgroundShot::set_paused(bool paused) {
  {
    std::lock_guard lock(mutex_);
    paused_ = paused;
  }
  wake_.notify_all();
}

std::optional<BackgroundShot::Published> BackgroundShot::step(const Job& job, bool ahead,
                                                              std::uint64_t shown_pose) {
  const Timeline& t = job.shot.timeline;
  const std::size_t tracked = solver_->tracks(job.shot) ? solver_->cached_frames() : 0;
  const int frame = std::clamp(job.frame, t.first, t.last);
  if (ahead || tracked <= std::size_t(frame - t.first)) {
    // Frames are tracked in order: the next one.
    if (tracked < std::size_t(std::max(0, t.frame_count())))
      solver_->solve(job.shot, t.first + int(tracked));
    return std::nullopt;
  }
  Published out;
  out.key = job.key;
  out.frame = job.frame;
  out.tracked = solver_->solve(job.shot, frame);
  solver_->pose(job.shot, frame);
  out.pose_tag = surface_->pose_tag();
  if (out.pose_tag != shown_pose) {
    // The whole curvature only where a view draws it (halfway-vector layers' directions): at a
    // million triangles it costs more than the rest of the pose.
    const bool halfway = std::any_of(job.shot.layers.begin(), job.shot.layers.end(), [](auto& l) {
      return l.method != HighlightMethod::ProjectedTexture;
    });
    out.pose =
        surface_->copy_pose(halfway ? std::vector{options_} : std::vector<CurvatureOptions>{});
  }
  return out;
}

void BackgroundShot::run() {
  std::unique_lock lock(mutex_);
  std::optional<Job> job;  // the thread's copy of job_
  std::uint64_t job_serial = 0;
  for (;;) {
    wake_.wait(lock, [&] {
      return stop_ || (!paused_ && error_.empty() && job_ && (done_ != serial_ || ahead_));
    });
    if (stop_) return;
    if (!solver_) {
      // Made on the first request: a view that is never drawn costs no surface.
      lock.unlock();
      std::string failed;
      try {
        surface_ = std::make_unique<Surface>(std::move(rest_));
        solver_ = std::make_unique<ShotSolver>(*surface_, scene_, options_);
      } catch (const std::exception& e) {
        failed = e.what();
      }
      lock.lock();
      if (!failed.empty()) {
        error_ = "preparing the character's poses: " + failed;
        continue;
      }
    }
    if (job_serial != serial_) {
      job = job_;
      job_serial = serial_;
    }
    const bool ahead = done_ == serial_;
    const std::uint64_t shown_pose = shown_pose_;
    lock.unlock();
    std::optional<Published> out;
    std::string failed;
    bool remaining = false;
    try {
      out = step(*job, ahead, shown_pose);
      const Timeline& t = job->shot.timeline;
      remaining = solver_->tracks(job->shot)
                  && solver_->cached_frames() < std::size_t(std::max(0, t.frame_count()));
    } catch (const std::exception& e) {
      failed = e.what();
    }
    lock.lock();
    if (!failed.empty()) {
      error_ = "tracking frame " + std::to_string(job->frame) + " of the shot: " + failed;
      published_cv_.notify_all();
      continue;
    }
    if (job_serial != serial_) continue;  // asked for something else meanwhile
    ahead_ = remaining;
    if (out) {
      published_ = std::move(*out);
      done_ = serial_;
      published_cv_.notify_all();
      lock.unlock();
      if (ready_) ready_();
      lock.lock();
    }
  }
}

}  // namespace glint
