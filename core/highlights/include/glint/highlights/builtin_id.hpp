#pragma once
// Ids of the form "builtin:NAME" (built-in textures and ramps) as documents and the CLI name them.

#include <optional>
#include <string>
#include <string_view>

namespace glint {

inline constexpr std::string_view kBuiltinPrefix = "builtin:";

// NAME for "builtin:NAME", nothing for any other id (a file path).
inline std::optional<std::string> builtin_name(std::string_view id) {
  if (id.substr(0, kBuiltinPrefix.size()) != kBuiltinPrefix) return std::nullopt;
  return std::string(id.substr(kBuiltinPrefix.size()));
}

// "builtin:NAME".
inline std::string builtin_id(std::string_view name) {
  return std::string(kBuiltinPrefix) + std::string(name);
}

}  // namespace glint
