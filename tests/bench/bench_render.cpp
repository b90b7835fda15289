// Frame time of Glint's toon shading (toon ramp + two projected highlights + silhouettes)
// against VTK's default Phong rendering of the same mesh at 1280×720, and silhouette extraction
// per camera change against vtkPolyDataSilhouette. Needs an X display (xvfb-run -a).

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataSilhouette.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "glint/character/clip_poses.hpp"
#include "glint/highlights/maximal_intensity.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/highlights/silhouette_chains.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/render/camera_navigation.hpp"
#include "glint/render/camera_setup.hpp"
#include "glint/render/highlight_textures.hpp"
#include "glint/render/offscreen_window.hpp"
#include "glint/render/shot_scene.hpp"
#include "glint/render/toon_renderer.hpp"
#include "glint/shot/document_at_frame.hpp"

#include "bench_models.hpp"
#include "bench_vtk.hpp"

namespace glint::bench {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

// 0: the demo bear; 1: a smooth 1.3M-triangle mesh; 2: a raw scan of 1.2M triangles.
const TriangleMesh& mesh_for(std::int64_t which) {
  if (which == 2) return million_triangle_raw_scan();
  return which == 0 ? real_model("cgal/bear.off") : million_triangle_mesh();
}

const Surface& surface_for(std::int64_t which) {
  static Surface* surfaces[3] = {nullptr, nullptr, nullptr};
  if (!surfaces[which]) {
    surfaces[which] = new Surface(mesh_for(which));
    surfaces[which]->curvature({});
  }
  return *surfaces[which];
}

// range(1): 0 the full look (toon + two projected highlights + silhouettes), 1 toon only,
// 2 toon + silhouettes, 3 toon + two projected highlights: where the time goes.
void BM_FrameGlint(benchmark::State& state) {
  const Surface& s = surface_for(state.range(0));
  const std::int64_t config = state.range(1);
  OffscreenWindow window(kWidth, kHeight, "the render benchmarks");
  ToonRenderer scene;
  scene.set_surface(s, s.curvature({}));
  const BoundingBox box = bounding_box(s.mesh());
  apply_camera(scene.renderer(), CameraSetup::orthographic({0.2f, 0.3f, 1.f}), box);
  const Light light = Light::directional({0.5f, 0.7f, 1.f});
  scene.set_light(light);
  MaximaFinder finder;
  ProjectorBuilder builder(s, s.curvature({}));
  ProjectorOptions options;
  options.radius = 0.05 * box.diagonal();
  const Image star = make_builtin_texture("star");
  std::vector<RenderLayer> layers;
  for (const IntensityMaximum& m : finder.find(s, {light, scene.viewer()})) {
    if (layers.size() == 2) break;
    RenderLayer layer;
    layer.projector = builder.build(m, options);
    layer.texture = &star;
    layers.push_back(layer);
  }
  while (layers.size() < 2)
    layers.push_back(layers.empty() ? RenderLayer{} : layers.back());
  if (config == 1 || config == 2) layers.clear();
  scene.set_layers(layers);
  SilhouetteStyle style;
  style.enabled = config == 0 || config == 2;
  scene.set_silhouettes(style);
  window.add_renderer(scene.renderer());
  window.window()->Render();  // shaders compile on the first frame
  for (auto _ : state) {
    scene.camera()->Azimuth(2.0);  // a new camera each frame: silhouettes are extracted again
    window.window()->Render();
    window.window()->WaitForCompletion();
  }
  state.counters["silhouette_edges"] = double(scene.silhouette_edge_count());
  state.counters["segments"] = double(scene.silhouette_segment_count());
  state.counters["faces"] = double(s.mesh().face_count());
}

void BM_FrameVtkPhong(benchmark::State& state) {
  const Surface& s = surface_for(state.range(0));
  OffscreenWindow window(kWidth, kHeight, "the render benchmarks");
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(plain_polydata(s.mesh(), s.vertex_normals()));
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(30);
  renderer->AddActor(actor);
  apply_camera(renderer, CameraSetup::orthographic({0.2f, 0.3f, 1.f}), bounding_box(s.mesh()));
  window.add_renderer(renderer);
  window.window()->Render();
  for (auto _ : state) {
    renderer->GetActiveCamera()->Azimuth(2.0);
    window.window()->Render();
    window.window()->WaitForCompletion();
  }
  state.counters["faces"] = double(s.mesh().face_count());
}

glm::vec3 orbit(std::int64_t frame, const BoundingBox& box) {
  const double a = 0.05 * double(frame);
  return 0.5f * (box.min + box.max)
         + 2.f * box.diagonal() * glm::vec3(std::cos(a), 0.3f, std::sin(a));
}

void BM_SilhouetteGlint(benchmark::State& state) {
  const Surface& s = surface_for(state.range(0));
  SilhouetteExtractor extractor(s.mesh(), s.topology(), s.face_normals(), {}, &s.clusters());
  const BoundingBox box = bounding_box(s.mesh());
  std::int64_t frame = 0;
  std::size_t edges = 0;
  for (auto _ : state)
    edges = extractor.extract(Viewer::perspective(orbit(frame++, box))).size();
  state.counters["edges"] = double(edges);
}

// The extracted edges joined into chains and simplified to a quarter pixel, as the renderer
// draws them at 1280×720 (the model filling about two thirds of the height), the camera
// orbiting; the extraction is outside the timing.
void BM_SilhouetteChains(benchmark::State& state) {
  const Surface& s = surface_for(state.range(0));
  SilhouetteExtractor extractor(s.mesh(), s.topology(), s.face_normals(), {}, &s.clusters());
  SilhouetteChains chains;
  const BoundingBox box = bounding_box(s.mesh());
  std::int64_t frame = 0;
  std::size_t edges = 0, segments = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const glm::vec3 eye = orbit(frame++, box);
    const Array<glm::uvec2>& extracted = extractor.extract(Viewer::perspective(eye));
    ScreenMapping mapping;
    mapping.world_to_eye =
        glm::lookAt(glm::dvec3(eye), glm::dvec3(0.5f * (box.min + box.max)), glm::dvec3(0, 1, 0));
    mapping.perspective = true;
    // 2 diagonals away, the model's diagonal over about 0.7 of 720 pixels.
    mapping.pixels_per_unit = 2.0 * 0.7 * kHeight;
    state.ResumeTiming();
    edges = extracted.size();
    segments = chains.simplify(extracted, extractor.positions(), mapping).size();
  }
  state.counters["edges"] = double(edges);
  state.counters["segments"] = double(segments);
}

void BM_SilhouetteVtk(benchmark::State& state) {
  const Surface& s = surface_for(state.range(0));
  const auto pd = plain_polydata(s.mesh(), s.vertex_normals());
  vtkNew<vtkPolyDataSilhouette> filter;
  filter->SetInputData(pd);
  filter->SetEnableFeatureAngle(0);
  filter->SetBorderEdges(0);
  filter->SetDirectionToSpecifiedOrigin();
  const BoundingBox box = bounding_box(s.mesh());
  filter->SetOrigin(orbit(0, box).x, orbit(0, box).y, orbit(0, box).z);
  filter->Update();  // builds its edge map once, like Glint's extractor
  std::int64_t frame = 1;
  for (auto _ : state) {
    const glm::vec3 eye = orbit(frame++, box);
    filter->SetOrigin(eye.x, eye.y, eye.z);
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput()->GetNumberOfLines());
  }
  state.counters["edges"] = double(filter->GetOutput()->GetNumberOfLines());
}

// Playing a skinned clip as Studio draws it, at 1280×720: the Irrlicht ninja (1007 triangles,
// 21 bones) through its clip at 24 frames/s, one projected layer over the whole body. Each
// iteration is the next frame: the shot solved on its pose (skinning, normals, clusters,
// curvature, the tracked search: ShotScene::prepare), the pose handed to the renderer
// (positions, normals, directions, silhouettes: update_pose) and the frame drawn. The counters
// split the time per frame.
void BM_PlayNinja(benchmark::State& state) {
  static const LoadedMesh ninja =
      load_mesh(std::filesystem::path(GLINT_MODELS_DIR) / "irrlicht/ninja.b3d");
  Surface surface(ninja.mesh);
  OffscreenWindow window(kWidth, kHeight, "the render benchmarks");
  ToonRenderer scene;
  scene.set_surface(surface, surface.curvature({}));
  ShotScene shot(surface, ninja.scene);
  HighlightDocument d;
  d.light = Light::directional({0.4f, 0.6f, 1.f});
  d.camera.position = {0, 5, 30};
  d.camera.focal_point = {0, 5, 0};
  d.camera.parallel_scale = 6;
  d.timeline = timeline_for_clip(ninja.scene.clips.at(0), Timeline{});
  d.layers.resize(1);
  d.layers[0].id = 1;
  const Image star = make_builtin_texture("star");
  const TextureLookup lookup = [&](const std::string&) { return TextureRef{&star, 0}; };
  apply_camera_state(scene.camera(), d.camera);
  scene.set_light(d.light);
  window.add_renderer(scene.renderer());
  window.window()->Render();  // shaders compile on the first frame
  int frame = d.timeline.first;
  double solve_ms = 0, upload_ms = 0, render_ms = 0;
  HighlightDocument at;
  for (auto _ : state) {
    frame = frame >= d.timeline.last ? d.timeline.first : frame + 1;
    auto t = std::chrono::steady_clock::now();
    at = document_at_frame(d, frame);
    const ShotScene::Frame& f = shot.prepare(d, at, frame, at.camera, viewer_of(at.camera), lookup);
    solve_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    scene.update_pose();
    scene.set_layers(f.layers.layers);
    upload_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    window.window()->Render();
    window.window()->WaitForCompletion();
    render_ms += ms_since(t);
  }
  const double n = double(state.iterations());
  state.counters["pose_and_solve_ms"] = solve_ms / n;
  state.counters["upload_ms"] = upload_ms / n;
  state.counters["render_ms"] = render_ms / n;
  state.counters["faces"] = double(surface.mesh().face_count());
}

BENCHMARK(BM_PlayNinja)->Unit(benchmark::kMillisecond)->MinTime(3.0);

BENCHMARK(BM_FrameGlint)
    ->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3}})
    ->ArgNames({"mesh", "config"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_FrameVtkPhong)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SilhouetteGlint)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SilhouetteVtk)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SilhouetteChains)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glint::bench
