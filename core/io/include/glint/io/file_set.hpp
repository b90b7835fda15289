#pragma once
// Writes a set of files that belong together (a sidecar and the textures it names) so that the
// set appears whole or not at all, even when the process is killed halfway or the disk fills up.
//
// 1. Every file goes to a temporary file beside its target (missing folders are created) and is
//    flushed. Any failure removes the temporaries and the folders this save created, and throws
//    InputError naming the file: the previous set is untouched.
// 2. A journal `.<last file's name>.saving` beside the last file lists the renames; once it is on
//    disk the save is committed.
// 3. The temporaries are renamed over their targets, the last file (the sidecar) last, and the
//    journal is removed.
// A process killed during step 3 leaves the journal; complete_interrupted_save() (called by
// load_sidecar) finishes the renames, so a reader always sees one whole set.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace glint {

struct FileInSet {
  std::filesystem::path file;
  std::function<void(std::ostream&)> write;
};

// Called after each step ("written", "committed", "renamed <n>") with the step's name; lets tests
// stop the process at a chosen point. Leave empty otherwise.
using FileSetObserver = std::function<void(const std::string& step)>;

// `files` is written in order; the last one completes the set (its journal sits beside it).
void write_file_set(const std::vector<FileInSet>& files, const FileSetObserver& observe = {});

// Finishes a committed save of the set whose last file is `last_file`, if its journal is there:
// returns true when renames were completed. A journal naming anything but temporaries beside
// their targets inside the last file's folder tree is refused (InputError) and left alone.
bool complete_interrupted_save(const std::filesystem::path& last_file);

// The journal's path for a set whose last file is `last_file`.
std::filesystem::path file_set_journal(const std::filesystem::path& last_file);

}  // namespace glint
