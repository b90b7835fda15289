// Studio's frame time while the artist drags a highlight over the demo character, against a
// stock VTK render of the same mesh at the same size in the same run. Each Studio iteration is
// one mouse move of the drag (an undoable offset edit) and a render of the 1280×720 viewport
// inside paintGL, read back so that the frame is certainly complete; the stock frames are read
// back the same way.
// Needs an X display (xvfb-run -a).

#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>

#include <QApplication>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QWindow>
#include <benchmark/benchmark.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "glint/io/sidecar.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/render/camera_setup.hpp"
#include "glint/render/offscreen_window.hpp"
#include "glint/render/shot_scene.hpp"

#include "bench_models.hpp"
#include "bench_vtk.hpp"
#include "document/mesh_loader.hpp"
#include "document/scene_controller.hpp"
#include "document/studio_document.hpp"
#include "gltf_writer.hpp"
#include "viewport/studio_viewport.hpp"

namespace glint::bench {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

std::filesystem::path demo_model() {
  return std::filesystem::path(GLINT_MODELS_DIR) / "cgal/bear.off";
}

// Renders the widget now (paintGL) and reads the frame back.
void render_and_read(QOpenGLWidget& widget) {
  benchmark::DoNotOptimize(widget.grabFramebuffer());
}

void wait_until_exposed(QWidget& widget) {
  for (int i = 0; i < 200 && !(widget.windowHandle() && widget.windowHandle()->isExposed()); ++i)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
}

void send(QWidget& w, QEvent::Type type, QPointF p, Qt::MouseButtons buttons) {
  QMouseEvent e(type, p, w.mapToGlobal(p),
                type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(&w, &e);
}

// Argument 0: the demo bear (27.6k triangles); 1: a raw scan of 1.2M triangles (bench_models).
std::filesystem::path model_for(int which) {
  return which == 0 ? demo_model() : std::filesystem::path(million_triangle_raw_scan_file());
}

struct StudioScene {
  ui::StudioDocument document;
  ui::BrushSettings brush;
  std::unique_ptr<ui::StudioViewport> viewport;
  double open_ms = 0, first_frame_ms = 0;

  explicit StudioScene(int which = 0, std::optional<HighlightDocument> shot = std::nullopt) {
    const std::filesystem::path file = model_for(which);
    const auto start = std::chrono::steady_clock::now();
    auto model = open_model(file, std::filesystem::temp_directory_path() / "bench.glint.json", {});
    open_ms = ms_since(start);
    HighlightDocument d;
    HighlightLayer layer;
    d.layers.push_back(layer);
    layer.texture = "builtin:sparkle";
    d.layers.push_back(layer);  // two layers, as in the renderer's benchmark
    document.adopt(std::move(model), shot.value_or(d));
    viewport = std::make_unique<ui::StudioViewport>(document, brush);
    viewport->resize(kWidth, kHeight);
    viewport->show();
    wait_until_exposed(*viewport);
    viewport->standard_view(StandardView::Front);
    render_and_read(*viewport);
    first_frame_ms = ms_since(start);
    QApplication::processEvents();
  }
};

void BM_StudioDragFrame(benchmark::State& state) {
  StudioScene scene(int(state.range(0)));
  ui::StudioViewport& v = *scene.viewport;
  const auto& gizmo = v.projector_gizmo();
  if (!gizmo) {
    state.SkipWithError("no highlight on screen");
    return;
  }
  const QPointF centre(gizmo->center.x, gizmo->center.y);
  send(v, QEvent::MouseMove, centre, Qt::NoButton);
  send(v, QEvent::MouseButtonPress, centre, Qt::LeftButton);
  int step = 0;
  for (auto _ : state) {
    // Back and forth over ±30 pixels: the highlight stays on the tummy.
    const double t = std::sin(double(step++) * 0.2);
    send(v, QEvent::MouseMove, centre + QPointF(30.0 * t, 15.0 * t), Qt::LeftButton);
    render_and_read(v);
  }
  send(v, QEvent::MouseButtonRelease, centre, Qt::NoButton);
  state.counters["searches"] = double(v.scene().stats().searched);
  state.counters["undo_steps"] = double(scene.document.undo_stack()->count());
}

// The same frame without the drag: what the edit itself costs is the difference.
void BM_StudioStillFrame(benchmark::State& state) {
  StudioScene scene(int(state.range(0)));
  for (auto _ : state)
    render_and_read(*scene.viewport);
  state.counters["silhouette_edges"] =
      double(scene.viewport->scene().renderer().silhouette_edge_count());
  state.counters["segments"] =
      double(scene.viewport->scene().renderer().silhouette_segment_count());
  state.counters["open_ms"] = scene.open_ms;
  state.counters["first_frame_ms"] = scene.first_frame_ms;
}

// What the steps' maximal-intensity searches cost: milliseconds and faces solved per step.
struct SearchCounters {
  int steps = 0;
  double ms = 0, solved = 0;
  void add(const ui::FrameStats& stats) {
    ++steps;
    ms += stats.search_ms;
    solved += double(stats.solved);
  }
  void report(benchmark::State& state) const {
    state.counters["search_ms"] = ms / std::max(1, steps);
    state.counters["faces_solved"] = solved / std::max(1, steps);
  }
};

// An orbit step: the camera turns 2° about the focal point, as a left drag does (new
// silhouettes, a new search for the new viewer).
// The search and the silhouettes run side by side, one core each: `silhouettes_ms` is the
// worker's time, `wait_ms` how long the render then waited for it, `helped_chunks` how many
// chunks of the search's loops the worker took once done.
void BM_StudioOrbitFrame(benchmark::State& state) {
  StudioScene scene(int(state.range(0)));
  ui::StudioViewport& v = *scene.viewport;
  SearchCounters search;
  double find_ms = 0, wait_ms = 0, helped = 0;
  for (auto _ : state) {
    v.scene().renderer().camera()->Azimuth((search.steps / 10) % 2 ? -2.0 : 2.0);
    render_and_read(v);
    search.add(v.scene().stats());
    const ToonRenderer::SilhouetteTiming t = v.scene().renderer().silhouette_timing();
    find_ms += t.find_ms;
    wait_ms += t.wait_ms;
    helped += double(t.helped_chunks);
  }
  search.report(state);
  state.counters["silhouettes_ms"] = find_ms / std::max(1, search.steps);
  state.counters["wait_ms"] = wait_ms / std::max(1, search.steps);
  state.counters["helped_chunks"] = helped / std::max(1, search.steps);
}

// A light drag step: the light turns 1° a frame, one merged edit (a new search).
void BM_StudioLightFrame(benchmark::State& state) {
  StudioScene scene(int(state.range(0)));
  ui::StudioViewport& v = *scene.viewport;
  scene.document.begin_interaction();
  SearchCounters search;
  for (auto _ : state) {
    const double a = 0.3 * std::sin(double(search.steps) * std::numbers::pi / 90.0);
    const glm::vec3 l = glm::normalize(glm::vec3(0.4f + float(a), 0.6f, 1.f));
    scene.document.edit("Move Light", [&](HighlightDocument& d) { d.light.vector = l; });
    render_and_read(v);
    search.add(v.scene().stats());
  }
  search.report(state);
  scene.document.end_interaction();
}

// The example shot on the demo character (a light sweep, keyed offsets, two layers).
HighlightDocument example_shot() {
  return load_sidecar(std::filesystem::path(GLINT_EXAMPLES_DIR) / "bear-turntable.glint.json");
}

// A scrub step: the timeline moves one frame (forward through the shot, then back, as a drag on
// the ruler does), and the frame is drawn: evaluation, tracking (a new search for frames not yet
// solved; cached ones on the way back), the renderer's uniforms and the render.
void BM_StudioScrubFrame(benchmark::State& state) {
  StudioScene scene(0, example_shot());
  ui::StudioViewport& v = *scene.viewport;
  const Timeline t = scene.document.highlights().timeline;
  int frame = t.first, direction = 1;
  for (auto _ : state) {
    if (frame + direction > t.last || frame + direction < t.first) direction = -direction;
    frame += direction;
    scene.document.set_frame(frame);
    render_and_read(v);
  }
  state.counters["frames"] = double(t.frame_count());
}

// The same shot drawn again on one frame: the still frame a scrub step is measured against.
void BM_StudioShotStillFrame(benchmark::State& state) {
  StudioScene scene(0, example_shot());
  scene.document.set_frame(48);
  render_and_read(*scene.viewport);
  for (auto _ : state)
    render_and_read(*scene.viewport);
}

// The leaping character (two icospheres of subdivision `level`, 20·4^level triangles each) with
// its clip on the timeline, as Studio opens it.
std::unique_ptr<LoadedModel> leaping_character(int level) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("bench-leap-" + std::to_string(level) + ".gltf");
  if (!std::filesystem::exists(file)) std::ofstream(file) << test::leaping_sword_character(level);
  return open_model(file, std::filesystem::temp_directory_path() / "bench-leap.glint.json", {});
}

// A scrub step on a character: the timeline moves a frame and the view draws at once, on the UI
// thread, while the frame's pose is computed on the posing thread (BackgroundShot). The time is
// what the UI thread spends; `until_complete_ms` how long after it the frame was complete (the
// posing thread's share, timed apart). Argument: the spheres' subdivision level.
void BM_StudioCharacterScrub(benchmark::State& state) {
  ui::StudioDocument document;
  ui::BrushSettings brush;
  std::unique_ptr<LoadedModel> model = leaping_character(int(state.range(0)));
  const std::size_t faces = model->surface->mesh().face_count();
  HighlightDocument shot = test::leaping_sword_document(model->scene);
  document.adopt(std::move(model), shot);
  ui::StudioViewport v(document, brush);
  v.resize(kWidth, kHeight);
  v.show();
  wait_until_exposed(v);
  // As Studio waits: idle until the posing thread says the frame is ready, then one render.
  bool ready = false;
  QObject::connect(&v.scene(), &ui::SceneController::needs_render, [&] { ready = true; });
  const auto complete = [&] {
    for (int i = 0; i < 100000 && v.scene().stats().pending; ++i) {
      ready = false;
      for (int j = 0; j < 100000 && !ready; ++j)
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 5);
      render_and_read(v);
    }
  };
  render_and_read(v);
  complete();
  const Timeline t = document.highlights().timeline;
  int frame = t.first, direction = 1;
  double until_complete = 0;
  std::size_t pending = 0;
  for (auto _ : state) {
    if (frame + direction > t.last || frame + direction < t.first) direction = -direction;
    frame += direction;
    document.set_frame(frame);
    render_and_read(v);
    state.PauseTiming();
    pending += v.scene().stats().pending;
    const auto start = std::chrono::steady_clock::now();
    complete();
    until_complete += ms_since(start);
    state.ResumeTiming();
  }
  state.counters["faces"] = double(faces);
  state.counters["until_complete_ms"] = until_complete / double(state.iterations());
  state.counters["shown_pending"] = double(pending) / double(state.iterations());
}

// What the same step cost before poses had a thread: the frame's shot solved and posed on the
// caller's thread (ShotScene without a background), no render.
void BM_CharacterFrameOnCallerThread(benchmark::State& state) {
  std::unique_ptr<LoadedModel> model = leaping_character(int(state.range(0)));
  const HighlightDocument shot = test::leaping_sword_document(model->scene);
  ShotScene scene(*model->surface, model->scene);
  const Timeline t = shot.timeline;
  const Viewer viewer = viewer_of(shot.camera);
  const auto textures = [](const std::string&) { return TextureRef{}; };
  int frame = t.first, direction = 1;
  for (auto _ : state) {
    if (frame + direction > t.last || frame + direction < t.first) direction = -direction;
    frame += direction;
    benchmark::DoNotOptimize(scene.prepare(shot, shot, frame, shot.camera, viewer, textures));
  }
  state.counters["faces"] = double(model->surface->mesh().face_count());
}

// The demo mesh in VTK's default pipeline (Phong, one headlight), framed from the front.
vtkSmartPointer<vtkRenderer> stock_renderer(StudioScene& scene) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(
      plain_polydata(scene.document.surface().mesh(), scene.document.surface().vertex_normals()));
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  apply_camera(renderer, CameraSetup::orthographic({0.f, 0.f, 1.f}), scene.document.model().bounds);
  return renderer;
}

// The same mesh drawn by VTK's default Phong pipeline in the same Qt bridge and at the same size.
void BM_StockVtkInViewport(benchmark::State& state) {
  StudioScene scene(int(state.range(0)));  // for the mesh
  ui::VtkViewport viewport;
  viewport.render_window()->AddRenderer(stock_renderer(scene));
  viewport.resize(kWidth, kHeight);
  viewport.show();
  wait_until_exposed(viewport);
  render_and_read(viewport);
  for (auto _ : state)
    render_and_read(viewport);
}

// VTK alone: an X render window, no Qt.
void BM_StockVtkWindow(benchmark::State& state) {
  StudioScene scene(int(state.range(0)));
  OffscreenWindow window(kWidth, kHeight, "bench_studio");
  window.add_renderer(stock_renderer(scene));
  window.render();
  for (auto _ : state)
    benchmark::DoNotOptimize(window.render());
}

BENCHMARK(BM_StudioDragFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_StudioStillFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_StudioOrbitFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_StudioLightFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_StudioScrubFrame)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_StudioShotStillFrame)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_StudioCharacterScrub)->Arg(4)->Arg(7)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_CharacterFrameOnCallerThread)
    ->Arg(4)
    ->Arg(7)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_StockVtkInViewport)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_StockVtkWindow)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace glint::bench

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(glint::ui::VtkViewport::surface_format());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
