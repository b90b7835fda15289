#pragma once
// When a loop over a mesh's elements runs on every core. Smaller loops run on one thread:
// starting and joining a team costs more than they save, and on a busy machine (a build beside
// Studio) a team's barrier waits for a thread that is not running — milliseconds a loop, for a
// character whose pose takes a fraction of one. Used as `#pragma omp parallel for if (…)`.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>

namespace glint {

inline constexpr std::ptrdiff_t kParallelFrom = 32768;  // elements

// While it lives, the OpenMP loops this thread starts run on this thread alone. For two halves
// of a frame's work that run side by side, one per core: a team of two in each would leave
// three threads on two cores, whose barriers wait for the one not running.
class OneThreadScope {
 public:
  explicit OneThreadScope(bool active = true);
  ~OneThreadScope();
  OneThreadScope(const OneThreadScope&) = delete;
  OneThreadScope& operator=(const OneThreadScope&) = delete;

 private:
  int previous_ = 0;  // the thread count to restore; 0: nothing changed
};

// A thread lent to another for the rest of a frame's work. Of two halves side by side, one per
// core, the one done first (the silhouettes' worker) calls help(): it then takes chunks of the
// loops the other thread runs through for_each_chunk() (parallel_chunks.hpp: the search's cull and
// solves) until that thread calls release(). Without it the first half's core stays idle while the
// second ends.
class ThreadLoan {
 public:
  ThreadLoan() = default;
  ThreadLoan(const ThreadLoan&) = delete;
  ThreadLoan& operator=(const ThreadLoan&) = delete;

  // On the lent thread, once its own work is done: runs the chunks of the loops the lender
  // shares until release(). Returns at once when already released.
  void help();
  // On the lender: help() returns, after the chunk it may be running. May be called again.
  void release();
  // Chunks the lent thread has run so far.
  std::size_t chunks_helped() const { return helped_.load(); }

  // body(chunk, worker) for every chunk in [0, count): on this thread (worker 0) and on the lent
  // thread (worker 1) while it helps. Returns when every chunk is done.
  template <typename Body>
  void run(std::size_t count, Body& body) {
    run_job(
        count,
        [](void* b, std::size_t chunk, int worker) { (*static_cast<Body*>(b))(chunk, worker); },
        &body);
  }

  // The loan a Use on this thread shares its loops with, or null.
  static ThreadLoan* on_this_thread();

  // While it lives, for_each_chunk() on this thread shares its chunks with the loan (null:
  // nothing lent, loops as before) and other OpenMP loops run on this thread alone; at its end
  // the loan is released.
  class Use {
   public:
    explicit Use(ThreadLoan* loan);
    ~Use();
    Use(const Use&) = delete;
    Use& operator=(const Use&) = delete;

   private:
    ThreadLoan* loan_;
    ThreadLoan* previous_;
    OneThreadScope one_thread_;
  };

 private:
  using Chunk = void (*)(void*, std::size_t, int);
  struct Job {
    std::size_t count;
    Chunk chunk;
    void* body;
    std::atomic<std::size_t> next{0};
  };
  void run_job(std::size_t count, Chunk chunk, void* body);

  std::mutex mutex_;
  std::condition_variable changed_;
  Job* job_ = nullptr;        // the loop being shared, or null
  std::uint64_t posted_ = 0;  // loops shared so far
  int busy_ = 0;              // 1 while the lent thread runs chunks of job_
  bool released_ = false;
  std::atomic<std::size_t> helped_{0};
};

}  // namespace glint
