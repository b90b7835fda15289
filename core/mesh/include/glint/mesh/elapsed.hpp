#pragma once
// Milliseconds since a steady-clock instant: the one definition behind every timing Glint
// reports (load, curvature and search times, the CLI's frame times, benchmarks' counters).

#include <chrono>

namespace glint {

inline double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace glint
