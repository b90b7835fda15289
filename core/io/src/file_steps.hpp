#pragma once
// The steps atomic writes are made of (atomic_file.cpp, file_set.cpp): a temporary file beside
// the target, flushed to disk; fsync of a file or a folder.

#include <filesystem>
#include <functional>
#include <ostream>

namespace glint::detail {

// `.<name>.tmp-<pid>-<random>` beside `file`.
std::filesystem::path temporary_beside(const std::filesystem::path& file);

// True when `name` is a temporary made by temporary_beside for a file called `target_name`.
bool is_temporary_for(const std::string& name, const std::string& target_name);

// Writes `write`'s output to a new temporary beside `file` and flushes it to disk; returns its
// path. Throws InputError naming `file` (the temporary is removed) on any failure.
std::filesystem::path write_temporary(const std::filesystem::path& file,
                                      const std::function<void(std::ostream&)>& write);

// Best-effort fsync of a folder, so that renames in it survive a power cut.
void sync_folder(const std::filesystem::path& folder);

}  // namespace glint::detail
