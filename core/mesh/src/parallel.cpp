#include "glint/mesh/parallel.hpp"

#include <omp.h>

namespace glint {

OneThreadScope::OneThreadScope(bool active) {
  if (!active) return;
  previous_ = omp_get_max_threads();
  omp_set_num_threads(1);
}

OneThreadScope::~OneThreadScope() {
  if (previous_ > 0) omp_set_num_threads(previous_);
}

namespace {
thread_local ThreadLoan* loan_in_use = nullptr;
}  // namespace

ThreadLoan* ThreadLoan::on_this_thread() {
  return loan_in_use;
}

ThreadLoan::Use::Use(ThreadLoan* loan)
    : loan_(loan), previous_(loan_in_use), one_thread_(loan != nullptr) {
  if (loan_) loan_in_use = loan_;
}

ThreadLoan::Use::~Use() {
  if (!loan_) return;
  loan_in_use = previous_;
  loan_->release();
}

void ThreadLoan::help() {
  std::unique_lock lock(mutex_);
  std::uint64_t seen = 0;  // the last loop joined (posted_ counts from 1): the current one is new
  for (;;) {
    changed_.wait(lock, [&] { return released_ || (job_ && posted_ != seen); });
    if (released_) return;
    seen = posted_;
    Job& job = *job_;
    ++busy_;
    lock.unlock();
    std::size_t ran = 0;
    for (std::size_t c; (c = job.next.fetch_add(1)) < job.count; ++ran)
      job.chunk(job.body, c, 1);
    helped_ += ran;
    lock.lock();
    --busy_;
    changed_.notify_all();
  }
}

void ThreadLoan::release() {
  {
    const std::lock_guard lock(mutex_);
    released_ = true;
  }
  changed_.notify_all();
}

void ThreadLoan::run_job(std::size_t count, Chunk chunk, void* body) {
  Job job{count, chunk, body};
  {
    const std::lock_guard lock(mutex_);
    job_ = &job;
    ++posted_;
  }
  changed_.notify_all();
  for (std::size_t c; (c = job.next.fetch_add(1)) < count;)
    chunk(body, c, 0);
  std::unique_lock lock(mutex_);
  job_ = nullptr;  // no new helper enters; wait for the one inside to finish its chunk
  changed_.wait(lock, [&] { return busy_ == 0; });
}

}  // namespace glint
