#pragma once
// A highlight document opened for frame-by-frame work (`glint keys`, `glint render --sidecar`):
// the sidecar, its model and the frames asked for, and the textures its layers name, each read
// once.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "glint/io/open_model.hpp"
#include "glint/render/image.hpp"
#include "glint/shot/shot_solver.hpp"

namespace glint::cli {

struct FrameRange {
  int first = 1, last = 1;
  int count() const { return last - first + 1; }
};

// "A-B" or "N" (`option` names it in errors), inside the timeline; none: the whole range.
FrameRange parse_frames(const std::optional<std::string>& spec, const Timeline& timeline,
                        const std::string& option = "--frames");

struct Shot {
  std::filesystem::path sidecar;
  std::unique_ptr<LoadedModel> model;
  FrameRange range;
  const HighlightDocument& document() const { return *model->highlights; }
};

// Throws UsageError for a file that is not a sidecar, InputError for one that cannot be used.
Shot open_shot(const std::filesystem::path& sidecar, const std::optional<std::string>& frames,
               const std::string& frames_option = "--frames");

// Whether the shot's model is a character with clips (frames are solved and drawn on poses).
bool has_clips(const Shot& shot);
// The shot's solver: a character's, which poses the model's surface, or a still model's.
std::unique_ptr<ShotSolver> make_shot_solver(const Shot& shot);

// builtin:NAME or a PNG relative to the sidecar's folder, read on first use.
class ShotTextures {
 public:
  explicit ShotTextures(const std::filesystem::path& sidecar);
  const Image& get(const std::string& id);

 private:
  std::filesystem::path folder_;
  std::map<std::string, Image> images_;
};

}  // namespace glint::cli
