#include "text_scan.hpp"

#include <cstdio>

namespace glint::detail {

std::string quote(std::string_view word) {
  constexpr std::size_t kMax = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < word.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(word[i]);
    if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (word.size() > kMax) out += "...";
  return out + "'";
}

}  // namespace glint::detail

#include "glint/mesh/error.hpp"

#include "mesh_file_parse.hpp"

namespace glint::detail {

void require_text(std::string_view bytes, const std::string& name, const char* format) {
  const auto nul = bytes.find('\0');
  if (nul != std::string_view::npos)
    throw InputError(name, "byte " + std::to_string(nul),
                     std::string("binary data where ") + format + " text was expected");
}

}  // namespace glint::detail
