#pragma once
// Writes a file so that a crash or a full disk never leaves half of it behind: the content goes
// to a temporary file beside the target, is flushed to disk, and then renamed over the target.

#include <filesystem>
#include <functional>
#include <ostream>

namespace glint {

// Throws InputError naming the file when any step fails; the target is then left untouched.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write);

}  // namespace glint
