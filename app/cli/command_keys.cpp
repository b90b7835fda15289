// glint keys export SIDECAR --format json|csv --out FILE [--frames A-B]: the baked track. For
// every frame and layer, the final absolute projector (after the tracked automatic frame at the
// maximum, the keyed offsets and the texture's aspect) and the evaluated values a renderer
// needs; for halfway-vector layers the evaluated operator values.
// glint keys stability SIDECAR [--frames A-B]: how much each layer's projector turns and moves
// from frame to frame, and where its maximum jumped. docs/cli.md describes both; the frames come
// from the same evaluation and shot solver.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <ostream>
#include <sstream>
#include <tuple>

#include <glm/geometric.hpp>

#include "glint/highlights/builtin_id.hpp"
#include "glint/io/atomic_file.hpp"
#include "glint/io/open_model.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/mesh/error.hpp"
#include "glint/render/highlight_textures.hpp"
#include "glint/shot/document_at_frame.hpp"
#include "glint/shot/shot_solver.hpp"

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "shot.hpp"

namespace glint::cli {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// One layer on one frame, as the track reports it.
struct Sample {
  int frame;
  const HighlightLayer* layer;  // evaluated
  bool drawn;
  bool found;
  bool jumped;
  ProjectorFrame projector;
};

Json vec3(const glm::vec3& v) {
  return to_json(v);
}

Json sample_json(const Sample& s) {
  const HighlightLayer& l = *s.layer;
  Json j;
  j["id"] = l.id;
  j["visible"] = s.drawn;
  j["texture"] = l.texture;
  j["color"] = vec3(l.color);
  j["intensity"] = tidy(l.intensity);
  j["blend"] = to_string(l.blend);
  if (l.method == HighlightMethod::ProjectedTexture) {
    j["found"] = s.found;
    j["jumped"] = s.jumped;
    if (s.found) {
      const ProjectorFrame& p = s.projector;
      j["center"] = vec3(p.center);
      j["right"] = vec3(p.right);
      j["up"] = vec3(p.up);
      j["look"] = vec3(p.look);
      j["size"] = to_json(p.size);
      j["depth_range"] = tidy(p.depth_range);
    }
  } else {
    const AnjyoParams& a = l.anjyo;
    j["anjyo"] = {{"translate", {tidy(a.translate_u), tidy(a.translate_v)}},
                  {"rotation_degrees", double(a.rotation) * kDegrees},
                  {"scale", {tidy(a.scale_u), tidy(a.scale_v)}},
                  {"split", {tidy(a.split_u), tidy(a.split_v)}},
                  {"square", {{"sigma", tidy(a.square_sigma)}, {"n", a.square_n}}}};
    j["threshold"] = tidy(l.threshold);
    j["softness"] = tidy(l.softness);
  }
  return j;
}

const char* const kCsvHeader =
    "frame,layer_id,layer_name,method,visible,found,jumped,center_x,center_y,center_z,right_x,"
    "right_y,"
    "right_z,up_x,up_y,up_z,look_x,look_y,look_z,size_u,size_v,depth_range,texture,color_r,"
    "color_g,color_b,intensity,blend,anjyo_translate_u,anjyo_translate_v,"
    "anjyo_rotation_degrees,anjyo_scale_u,anjyo_scale_v,anjyo_split_u,anjyo_split_v,"
    "anjyo_square_sigma,anjyo_square_n,threshold,softness";

// A number as its shortest round-tripping text (as the JSON form writes it).
std::string number(double x) {
  return Json(x).dump();
}
std::string number(float x) {
  return Json(tidy(x)).dump();
}

// RFC 4180: quoted when it holds a comma, a quote or a line break.
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void csv_row(std::ostream& out, const Sample& s) {
  const HighlightLayer& l = *s.layer;
  const bool projected = l.method == HighlightMethod::ProjectedTexture;
  out << s.frame << ',' << l.id << ',' << csv_text(l.name) << ',' << to_string(l.method) << ','
      << (s.drawn ? "true" : "false") << ',' << (projected && s.found ? "true" : "false") << ','
      << (projected && s.jumped ? "true" : "false");
  const ProjectorFrame& p = s.projector;
  const bool frame = projected && s.found;
  for (const glm::vec3& v : {p.center, p.right, p.up, p.look})
    for (int c = 0; c < 3; ++c)
      out << ',' << (frame ? number(v[c]) : "");
  out << ',' << (frame ? number(p.size.x) : "") << ',' << (frame ? number(p.size.y) : "") << ','
      << (frame ? number(p.depth_range) : "");
  out << ',' << csv_text(l.texture);
  for (int c = 0; c < 3; ++c)
    out << ',' << number(l.color[c]);
  out << ',' << number(l.intensity) << ',' << to_string(l.blend);
  const AnjyoParams& a = l.anjyo;
  if (projected) {
    out << std::string(11, ',');  // the 11 halfway-vector columns
  } else {
    out << ',' << number(a.translate_u) << ',' << number(a.translate_v) << ','
        << number(double(a.rotation) * kDegrees) << ',' << number(a.scale_u) << ','
        << number(a.scale_v) << ',' << number(a.split_u) << ',' << number(a.split_v) << ','
        << number(a.square_sigma) << ',' << a.square_n << ',' << number(l.threshold) << ','
        << number(l.softness);
  }
  out << '\n';
}

int run_export(const Tokens& tokens, std::ostream& out) {
  const Arguments args(tokens, {{"--json"}, {"--format", "--out", "--frames"}, 1, 1},
                       "keys export");
  const std::string format = args.value("--format").value_or("json");
  if (format != "json" && format != "csv")
    throw UsageError("--format", "expected json or csv, found '" + format + "'");
  const std::optional<std::string> out_file = args.value("--out");
  if (!out_file) throw UsageError("--out", "the track's file is required");
  const auto start = std::chrono::steady_clock::now();
  const Shot shot = open_shot(args.positional()[0], args.value("--frames"));
  const HighlightDocument& document = shot.document();
  const FrameRange range = shot.range;
  ShotTextures textures(shot.sidecar);
  const std::unique_ptr<ShotSolver> solver = make_shot_solver(shot);

  Json frames = Json::array();
  std::ostringstream csv;
  csv << kCsvHeader << '\n';
  for (int f = range.first; f <= range.last; ++f) {
    const HighlightDocument at = document_at_frame(document, f);
    const std::vector<TrackedLayer>& tracked = solver->solve(document, f).layers;
    bool any_solo = false;
    for (const HighlightLayer& l : at.layers)
      any_solo = any_solo || (l.solo && l.visible);
    Json layers = Json::array();
    for (std::size_t i = 0; i < at.layers.size(); ++i) {
      const HighlightLayer& l = at.layers[i];
      const SolvedLayer& solved = tracked[i].solved;
      Sample s{f, &l, l.visible && (!any_solo || l.solo), solved.found, tracked[i].jumped, {}};
      if (s.found) {
        const Image& texture = textures.get(l.texture);
        s.projector = fit_texture_aspect(solved.frame, texture.width, texture.height);
      }
      if (format == "json")
        layers.push_back(sample_json(s));
      else
        csv_row(csv, s);
    }
    if (format == "json") frames.push_back({{"frame", f}, {"layers", std::move(layers)}});
  }

  std::string text;
  if (format == "json") {
    Json track;
    track["format"] = "glint-key-track";
    track["version"] = 1;
    track["model"] = document.model_file;
    track["fps"] = document.timeline.fps;
    track["frames"] = {range.first, range.last};
    Json layers = Json::array();
    for (const HighlightLayer& l : document.layers)
      layers.push_back({{"id", l.id}, {"name", l.name}, {"method", to_string(l.method)}});
    track["layers"] = std::move(layers);
    track["samples"] = std::move(frames);
    text = track.dump(1) + "\n";
  } else {
    text = csv.str();
  }
  write_file_atomically(*out_file, [&](std::ostream& o) { o << text; });

  Json summary;
  summary["out"] = *out_file;
  summary["format"] = format;
  summary["frames"] = range.last - range.first + 1;
  summary["layers"] = document.layers.size();
  summary["ms"] = ms_since(start);
  print(out, summary, args.flag("--json"));
  return 0;
}

}  // namespace

int run_stability(const Tokens& tokens, std::ostream& out) {
  const Arguments args(tokens, {{"--json"}, {"--frames"}, 1, 1}, "keys stability");
  const Shot shot = open_shot(args.positional()[0], args.value("--frames"));
  const HighlightDocument& document = shot.document();
  const std::unique_ptr<ShotSolver> solver = make_shot_solver(shot);
  struct Worst {
    int found = 0;
    double degrees = 0, sizes = 0, slide = 0;
    int degrees_at = 0, sizes_at = 0, slide_at = 0;
    Json jumps = Json::array(), lost = Json::array();
    std::optional<ProjectorFrame> previous;
  };
  std::vector<Worst> worst(document.layers.size());
  for (int f = shot.range.first; f <= shot.range.last; ++f) {
    const std::vector<TrackedLayer>& layers = solver->solve(document, f).layers;
    for (std::size_t i = 0; i < layers.size(); ++i) {
      if (document.layers[i].method != HighlightMethod::ProjectedTexture) continue;
      Worst& w = worst[i];
      const SolvedLayer& s = layers[i].solved;
      if (!s.found) {
        w.lost.push_back(f);
        continue;
      }
      ++w.found;
      if (layers[i].jumped) w.jumps.push_back(f);
      if (w.previous && !layers[i].jumped) {
        const double degrees = rotation_degrees(*w.previous, s.frame);
        const double sizes = glm::length(s.frame.center - w.previous->center)
                             / double(std::max(w.previous->size.x, w.previous->size.y));
        if (degrees > w.degrees) std::tie(w.degrees, w.degrees_at) = std::pair(degrees, f);
        if (sizes > w.sizes) std::tie(w.sizes, w.sizes_at) = std::pair(sizes, f);
        const double slide =
            layers[i].slide / double(std::max(w.previous->size.x, w.previous->size.y));
        if (slide > w.slide) std::tie(w.slide, w.slide_at) = std::pair(slide, f);
      }
      w.previous = s.frame;
    }
  }
  Json layers = Json::array();
  for (std::size_t i = 0; i < document.layers.size(); ++i) {
    const HighlightLayer& l = document.layers[i];
    Json j{{"id", l.id}, {"name", l.name}, {"method", to_string(l.method)}};
    if (l.method == HighlightMethod::ProjectedTexture) {
      const Worst& w = worst[i];
      j["frames_found"] = w.found;
      j["largest_rotation_degrees"] = w.degrees;
      j["largest_rotation_at"] = w.degrees_at;
      j["largest_translation_sizes"] = w.sizes;
      j["largest_translation_at"] = w.sizes_at;
      j["largest_slide_sizes"] = w.slide;
      j["largest_slide_at"] = w.slide_at;
      j["jumps"] = w.jumps;
      j["lost"] = w.lost;
    }
    layers.push_back(std::move(j));
  }
  Json report;
  report["frames"] = {shot.range.first, shot.range.last};
  report["layers"] = std::move(layers);
  print(out, report, args.flag("--json"));
  return 0;
}

int run_keys(const Tokens& tokens, std::ostream& out) {
  if (tokens.empty()) throw UsageError("keys", "expected a subcommand: export or stability");
  const Tokens rest(tokens.begin() + 1, tokens.end());
  if (tokens[0] == "export") return run_export(rest, out);
  if (tokens[0] == "stability") return run_stability(rest, out);
  throw UsageError("keys", "unknown subcommand '" + tokens[0] + "' (known: export, stability)");
}

}  // namespace glint::cli
