// glint render --sidecar SIDECAR [--frames A-B | --frame N] --out DIR/frame_%04d.png: renders a
// highlight document's frames headless, each the document evaluated at that frame with its
// tracked projectors (the same shot solver as `glint keys`, the same layer mapping as Studio's
// views). The model, the window and the GL context are set up once, and each PNG is written
// while the next frame renders; a progress line on stderr counts frames, frames per second and
// the time left.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <optional>
#include <ostream>
#include <unistd.h>

#include "glint/highlights/builtin_id.hpp"
#include "glint/highlights/toon_ramp.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/render/camera_navigation.hpp"
#include "glint/render/offscreen_window.hpp"
#include "glint/render/shot_scene.hpp"
#include "glint/render/toon_renderer.hpp"
#include "glint/shot/document_at_frame.hpp"

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "shot.hpp"
#include "view_options.hpp"

namespace glint::cli {

namespace {

// An output name with one frame number field, %d or %0Nd (N ≤ 9); without one, a single frame.
class FrameNames {
 public:
  FrameNames(const std::string& pattern, const FrameRange& range) {
    const std::size_t at = pattern.find('%');
    if (at == std::string::npos) {
      if (range.count() != 1)
        throw UsageError("--out",
                         "several frames need a frame number in the name, e.g. "
                         "shot/frame_%04d.png");
      prefix_ = pattern;
      single_ = true;
      return;
    }
    std::size_t i = at + 1;
    if (i < pattern.size() && pattern[i] == '0') ++i;
    if (i < pattern.size() && pattern[i] >= '1' && pattern[i] <= '9') width_ = pattern[i++] - '0';
    if (i >= pattern.size() || pattern[i] != 'd' || pattern.find('%', i) != std::string::npos)
      throw UsageError("--out",
                       "expected one frame number field, %d or %0Nd, in '" + pattern + "'");
    prefix_ = pattern.substr(0, at);
    suffix_ = pattern.substr(i + 1);
  }
  std::string operator()(int frame) const {
    if (single_) return prefix_;
    std::string digits = std::to_string(std::abs(frame));
    if (int(digits.size()) < width_) digits.insert(0, std::size_t(width_) - digits.size(), '0');
    return prefix_ + (frame < 0 ? "-" : "") + digits + suffix_;
  }

 private:
  std::string prefix_, suffix_;
  int width_ = 0;
  bool single_ = false;
};

std::string clock_text(double seconds) {
  const int s = int(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%d:%02d", s / 60, s % 60);
  return text;
}

}  // namespace

int run_render_shot(const Tokens& tokens, std::ostream& out) {
  const Arguments args(
      tokens,
      {{"--json"}, {"--sidecar", "--frames", "--frame", "--out", "--mask-out", "--size"}, 0, 0},
      "render");
  if (args.value("--frames") && args.value("--frame"))
    throw UsageError("--frame", "give --frames A-B or --frame N, not both");
  const std::optional<std::string> pattern = args.value("--out");
  if (!pattern) throw UsageError("--out", "is required (e.g. shot/frame_%04d.png)");
  const auto [width, height] = image_size_from(args);
  const bool one = args.value("--frame").has_value();
  const Shot shot =
      open_shot(*args.value("--sidecar"), one ? args.value("--frame") : args.value("--frames"),
                one ? "--frame" : "--frames");
  const FrameNames names(*pattern, shot.range);
  const std::optional<std::string> mask_pattern = args.value("--mask-out");
  const std::optional<FrameNames> mask_names =
      mask_pattern ? std::optional<FrameNames>(FrameNames(*mask_pattern, shot.range))
                   : std::nullopt;
  const HighlightDocument& document = shot.document();

  // Every texture the shot can show is read before any window opens: a bad one is an error now,
  // not at frame 80.
  ShotTextures textures(shot.sidecar);
  for (const HighlightLayer& l : document.layers) {
    if (l.method != HighlightMethod::ProjectedTexture) continue;
    textures.get(l.texture);
    for (const Key<std::string>& k : l.keys.texture)
      textures.get(k.value);
  }
  const std::filesystem::path first_file = names(shot.range.first);
  if (first_file.has_parent_path()) std::filesystem::create_directories(first_file.parent_path());
  if (mask_names) {
    const std::filesystem::path first_mask = (*mask_names)(shot.range.first);
    if (first_mask.has_parent_path()) std::filesystem::create_directories(first_mask.parent_path());
  }

  Surface& surface = *shot.model->surface;
  OffscreenWindow window(width, height, "glint render --sidecar ...");
  ToonRenderer scene;
  scene.set_surface(surface, *shot.model->curvature);  // the rest pose, before any frame moves it
  scene.set_ramp(builtin_ramp(builtin_name(document.ramp).value_or(document.ramp)));
  scene.set_base_color(document.base_color);
  scene.set_background({0.94f, 0.93f, 0.90f});
  SilhouetteStyle style;
  style.width = float(std::max(1, height / 360)) * 1.5f;
  scene.set_silhouettes(style);
  window.add_renderer(scene.renderer());
  // A character's frames are solved and drawn on their poses.
  const std::unique_ptr<ShotScene> shot_scene =
      has_clips(shot) ? std::make_unique<ShotScene>(surface, shot.model->scene)
                      : std::make_unique<ShotScene>(surface, *shot.model->curvature);
  const TextureLookup lookup = [&](const std::string& id) {
    return TextureRef{&textures.get(id), 0};
  };

  // One frame's state: the evaluated document, its tracked projectors and the renderer's layers,
  // the same step Studio's views take.
  HighlightDocument at;
  const auto show = [&](int f) {
    at = document_at_frame(document, f);
    const ShotScene::Frame& frame =
        shot_scene->prepare(document, at, f, at.camera, viewer_of(at.camera), lookup);
    scene.update_pose();
    scene.set_light(at.light);
    apply_camera_state(scene.camera(), at.camera);
    scene.set_layers(frame.layers.layers);
  };

  // The first frame compiles the shaders; its re-renders measure a still frame.
  show(shot.range.first);
  window.render();
  double still_ms = 1e300;
  for (int i = 0; i < 3; ++i) {
    const auto t = std::chrono::steady_clock::now();
    window.render();
    still_ms = std::min(still_ms, ms_since(t));
  }

  const bool tty = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  double render_ms = 0, solve_ms = 0, write_ms = 0;
  std::future<void> writing;
  int done = 0;
  for (int f = shot.range.first; f <= shot.range.last; ++f) {
    auto t = std::chrono::steady_clock::now();
    show(f);
    solve_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    Image image = window.render();
    render_ms += ms_since(t);
    // The PNG is encoded and written while the next frame renders; its wait is what it costs.
    t = std::chrono::steady_clock::now();
    if (writing.valid()) writing.get();  // rethrows a failed write
    write_ms += ms_since(t);
    std::optional<Image> mask;
    if (mask_names) {
      scene.set_mask_mode(true);
      mask = window.render();
      scene.set_mask_mode(false);
    }
    writing = std::async(std::launch::async,
                         [image = std::move(image), file = names(f), mask = std::move(mask),
                          mask_file = mask_names ? (*mask_names)(f) : ""] {
                           write_png(image, file, PngEffort::Fast);
                           if (mask) write_png(*mask, mask_file, PngEffort::Fast);
                         });
    ++done;
    const double seconds = ms_since(start) / 1000;
    const double fps = done / std::max(seconds, 1e-9);
    std::fprintf(stderr, "%sframe %d (%d of %d), %.1f frames/s, %s left%s", tty ? "\r" : "", f,
                 done, shot.range.count(), fps,
                 clock_text((shot.range.count() - done) / fps).c_str(), tty ? "   " : "\n");
  }
  if (writing.valid()) writing.get();
  if (tty) std::fprintf(stderr, "\n");
  const double total_ms = ms_since(start);

  Json j;
  j["sidecar"] = shot.sidecar.string();
  j["out"] = *pattern;
  j["first_file"] = names(shot.range.first);
  j["frames"] = {shot.range.first, shot.range.last};
  j["size"] = {width, height};
  j["still_frame_ms"] = still_ms;
  j["per_frame_ms"] = total_ms / done;             // evaluation, search, render and PNG
  j["render_per_frame_ms"] = render_ms / done;     // the render alone
  j["solve_per_frame_ms"] = solve_ms / done;       // evaluation, tracked search, layers
  j["write_wait_per_frame_ms"] = write_ms / done;  // waiting for the previous frame's PNG
  j["frames_per_second"] = done / (total_ms / 1000);
  print(out, j, args.flag("--json"));
  return 0;
}

}  // namespace glint::cli
