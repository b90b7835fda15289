#include <cmath>
#include <ostream>

#include "glint/character/rig.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/mesh/bounds.hpp"
#include "glint/mesh/error.hpp"

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace glint::cli {

namespace {

// --clip: a clip's name, or its index from 0.
int clip_index(const Arguments& args, const SceneContents& scene, const std::string& file) {
  const std::optional<std::string> wanted = args.value("--clip");
  if (scene.clips.empty()) {
    if (wanted) throw InputError(file, "", "the file has no animation clips");
    return -1;  // the rest pose
  }
  if (!wanted) return 0;
  for (std::size_t c = 0; c < scene.clips.size(); ++c)
    if (scene.clips[c].name == *wanted) return int(c);
  char* end = nullptr;
  const long index = std::strtol(wanted->c_str(), &end, 10);
  if (!wanted->empty() && *end == '\0' && index >= 0 && std::size_t(index) < scene.clips.size())
    return int(index);
  std::string names;
  for (const AnimationClip& c : scene.clips)
    names += (names.empty() ? "'" : ", '") + c.name + "'";
  throw UsageError("--clip", "no clip '" + *wanted + "' (the file's clips: " + names
                                 + ", or an index from 0 to "
                                 + std::to_string(scene.clips.size() - 1) + ")");
}

}  // namespace

int run_pose(const Tokens& tokens, std::ostream& out) {
  const Arguments args(
      tokens, {{"--json"}, {"--clip", "--frame", "--fps", "--time", "--out"}, 1, 1}, "pose");
  const std::string file = args.positional()[0];
  const std::optional<std::string> target = args.value("--out");
  if (!target) throw UsageError("--out", "is required (posed.ply, .obj or .off)");
  const std::optional<double> frame = args.number("--frame"), time = args.number("--time");
  if (frame.has_value() == time.has_value())
    throw UsageError(frame ? "--time" : "--frame", "give exactly one of --frame and --time");
  const double fps = args.number("--fps").value_or(24.0);
  if (!(fps > 0 && fps <= 1000)) throw UsageError("--fps", "must be between 0 and 1000");
  if (frame && !(*frame >= 1 && std::floor(*frame) == *frame))
    throw UsageError("--frame", "frames are whole numbers from 1");
  if (time && !(*time >= 0 && std::isfinite(*time)))
    throw UsageError("--time", "must be a time in seconds, 0 or later");
  // Frame 1 is the clip's start, as in a document's timeline.
  const double seconds = frame ? (*frame - 1) / fps : *time;

  LoadedMesh loaded = load_mesh(file);
  const SceneContents& scene = loaded.scene;
  const int clip = clip_index(args, scene, file);
  TriangleMesh posed = loaded.mesh;
  double ticks = 0;
  if (clip >= 0) {
    ticks = seconds * scene.clips[std::size_t(clip)].ticks_per_second;
    posed.positions = posed_positions(scene.rig, clip, ticks);
  }
  save_mesh(posed, *target);

  Json j;
  j["file"] = file;
  j["out"] = *target;
  j["clip"] = clip >= 0 ? Json{{"index", clip},
                               {"name", scene.clips[std::size_t(clip)].name},
                               {"duration_s", scene.clips[std::size_t(clip)].duration_seconds()}}
                        : Json(nullptr);
  j["time_s"] = seconds;
  j["ticks"] = ticks;
  j["vertices"] = posed.vertex_count();
  j["faces"] = posed.face_count();
  const BoundingBox box = bounding_box(posed);
  j["bbox"] = {{"min", to_json(box.min)}, {"max", to_json(box.max)}};
  j["warnings"] = Json::array();
  if (clip < 0) j["warnings"].push_back("the file has no animation clips: the rest pose");
  if (clip >= 0 && seconds > scene.clips[std::size_t(clip)].duration_seconds())
    j["warnings"].push_back("the time is past the clip's end: its last pose");
  print(out, j, args.flag("--json"));
  return 0;
}

}  // namespace glint::cli
