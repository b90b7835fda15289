#include "glint/mesh/error.hpp"

namespace glint {

namespace {
std::string compose(const std::string& file, const std::string& place, const std::string& reason) {
  std::string text = file;
  if (!place.empty()) text += ": " + place;
  return text + ": " + reason;
}
}  // namespace

InputError::InputError(std::string file, std::string place, std::string reason)
    : std::runtime_error(compose(file, place, reason)),
      file_(std::move(file)),
      place_(std::move(place)),
      reason_(std::move(reason)) {}

std::string InputError::detail() const {
  return place_.empty() ? reason_ : place_ + ": " + reason_;
}

}  // namespace glint
