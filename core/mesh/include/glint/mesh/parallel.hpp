#pragma once
// When a loop over a mesh's elements runs on every core. Smaller loops run on one thread:
// starting and joining a team costs more than they save, and on a busy machine (a build beside
// Studio) a team's barrier waits for a thread that is not running — milliseconds a loop, for a
// character whose pose takes a fraction of one. Used as `#pragma omp parallel for if (…)`.

#include <cstddef>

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

}  // namespace glint
