#pragma once
// A numbered mesh sequence — walk_0001.obj, walk_0002.obj, … (or walk.0001.ply, walk1.off): the
// frames of a baked cache, as studios exchange animation between tools. The file opened is one
// of them; its siblings with the same name before the number, the same number of digits and
// the same extension, numbered on without a gap, are the others. Only files in the opened
// file's folder are read.

#include <filesystem>
#include <string>
#include <vector>

namespace glint::detail {

struct MeshSequence {
  std::string clip;                          // the name before the number ("walk")
  std::vector<std::filesystem::path> files;  // in frame order
  std::size_t opened = 0;                    // which of them was opened
};

// The sequence `file` belongs to; fewer than two files when it belongs to none.
MeshSequence find_mesh_sequence(const std::filesystem::path& file);

}  // namespace glint::detail
