#pragma once
// Progress reporting for long computations: the callback receives the finished fraction in
// [0, 1] on the calling thread and returns false to cancel (the computation then throws
// glint::Cancelled).

#include <functional>

namespace glint {

using Progress = std::function<bool(double fraction)>;

}  // namespace glint
