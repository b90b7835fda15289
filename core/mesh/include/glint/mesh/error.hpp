#pragma once
// Typed errors of the geometry core. Loaders and parsers throw InputError; long computations
// that a caller cancels throw Cancelled. Nothing in the core aborts on bad input.

#include <stdexcept>
#include <string>

namespace glint {

// Bad input: names the file (or the argument), the place inside it, and the reason.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string place, std::string reason);

  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }
  const std::string& reason() const { return reason_; }
  // "place: reason", or just the reason when there is no place.
  std::string detail() const;

 private:
  std::string file_;
  std::string place_;
  std::string reason_;
};

// Thrown by a computation whose progress callback asked it to stop.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace glint
