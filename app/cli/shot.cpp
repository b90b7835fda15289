#include "shot.hpp"

#include <sstream>

#include "glint/highlights/builtin_id.hpp"
#include "glint/mesh/error.hpp"
#include "glint/render/highlight_textures.hpp"

#include "arguments.hpp"

namespace glint::cli {

FrameRange parse_frames(const std::optional<std::string>& spec, const Timeline& timeline,
                        const std::string& option) {
  if (!spec) return {timeline.first, timeline.last};
  int a = 0, b = 0;
  char dash = 0, extra = 0;
  std::istringstream in(*spec);
  FrameRange r{};
  if ((in >> a) && !(in >> dash)) {
    r = {a, a};
  } else if (dash == '-' && (in >> b) && !(in >> extra)) {
    r = {a, b};
  } else {
    throw UsageError(option, "expected A-B or N (whole frames), found '" + *spec + "'");
  }
  if (r.last < r.first) throw UsageError(option, "the range ends before it starts");
  if (r.first < timeline.first || r.last > timeline.last)
    throw UsageError(option, "frames " + *spec + " lie outside the document's range "
                                 + std::to_string(timeline.first) + "-"
                                 + std::to_string(timeline.last));
  return r;
}

Shot open_shot(const std::filesystem::path& sidecar, const std::optional<std::string>& frames,
               const std::string& frames_option) {
  Shot shot;
  shot.sidecar = sidecar;
  if (!is_sidecar_file(sidecar))
    throw UsageError(sidecar.string(), "expected a highlight document (*.glint.json)");
  shot.model = open_model(sidecar);
  if (!shot.model->highlights)
    throw InputError(sidecar.string(), "",
                     shot.model->sidecar_problem.empty() ? std::string("no highlight document")
                                                         : shot.model->sidecar_problem);
  shot.range = parse_frames(frames, shot.document().timeline, frames_option);
  return shot;
}

bool has_clips(const Shot& shot) {
  const SceneContents& scene = shot.model->scene;
  for (std::size_t c = 0; c < scene.clips.size(); ++c)
    if (scene.rig.animates(int(c))) return true;
  return false;
}

std::unique_ptr<ShotSolver> make_shot_solver(const Shot& shot) {
  if (has_clips(shot)) return std::make_unique<ShotSolver>(*shot.model->surface, shot.model->scene);
  return std::make_unique<ShotSolver>(*shot.model->surface, *shot.model->curvature);
}

ShotTextures::ShotTextures(const std::filesystem::path& sidecar)
    : folder_(std::filesystem::absolute(sidecar).parent_path()) {}

const Image& ShotTextures::get(const std::string& id) {
  const auto known = images_.find(id);
  if (known != images_.end()) return known->second;
  Image image;
  if (const std::optional<std::string> name = builtin_name(id)) {
    if (!is_builtin_texture(*name))
      throw InputError(id, "", "unknown built-in texture '" + *name + "'");
    image = make_builtin_texture(*name);
  } else {
    image = read_highlight_texture(folder_ / id);
  }
  return images_.emplace(id, std::move(image)).first->second;
}

}  // namespace glint::cli
