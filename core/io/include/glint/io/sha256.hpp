#pragma once
// SHA-256 (FIPS 180-4), to tie a sidecar to the exact model file it was made for.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace glint {

std::string sha256_hex(std::string_view bytes);
// Of a file's bytes; throws InputError naming the file when it cannot be read.
std::string sha256_of_file(const std::filesystem::path& file);

}  // namespace glint
