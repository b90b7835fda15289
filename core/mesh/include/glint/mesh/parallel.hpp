#pragma once
// When a loop over a mesh's elements runs on every core. Smaller loops run on one thread:
// starting and joining a team costs more than they save, and on a busy machine (a build beside
// Studio) a team's barrier waits for a thread that is not running — milliseconds a loop, for a
// character whose pose takes a fraction of one. Used as `#pragma omp parallel for if (…)`.

#include <cstddef>

namespace glint {

inline constexpr std::ptrdiff_t kParallelFrom = 32768;  // elements

}  // namespace glint
