// The time axis: evaluating a keyed document at a frame, and baking a whole shot (evaluation,
// tracked per-frame search and projector for every frame), as `glint keys export` does, without
// the file. Figures in docs/performance.md.

#include <cmath>

#include <benchmark/benchmark.h>

#include "glint/mesh/surface.hpp"
#include "glint/shot/document_at_frame.hpp"
#include "glint/shot/shot_solver.hpp"

#include "bench_models.hpp"

namespace glint {
namespace {

// 4 layers with 100 keys each (20 on each of five channels), a light swept by 100 keys.
HighlightDocument keyed_document(int frames) {
  HighlightDocument d;
  d.timeline.last = frames;
  const LayerChannel channels[] = {LayerChannel::TranslateU, LayerChannel::TranslateV,
                                   LayerChannel::Rotation, LayerChannel::ScaleU,
                                   LayerChannel::Intensity};
  for (int l = 0; l < 4; ++l) {
    HighlightLayer layer;
    layer.id = std::uint32_t(l + 1);
    for (LayerChannel c : channels)
      for (int k = 0; k < 20; ++k)
        layer.keys[c].push_back({1 + k * (frames - 1) / 19, 0.1 * ((k * 7 + l) % 5) + 0.5});
    d.layers.push_back(layer);
  }
  for (int k = 0; k < 100; ++k) {
    const double a = 0.02 * k;
    d.light_keys.push_back(
        {1 + k * (frames - 1) / 99, {std::cos(a), 0.5, std::sin(a) + 1.5}, Interpolation::Smooth});
  }
  return d;
}

void BM_EvaluateDocument(benchmark::State& state) {
  const HighlightDocument d = keyed_document(1000);
  double frame = 1;
  for (auto _ : state) {
    HighlightDocument at = document_at_frame(d, frame);
    benchmark::DoNotOptimize(at);
    frame = frame >= 999 ? 1 : frame + 1.37;
  }
}
BENCHMARK(BM_EvaluateDocument);

// Baseline: copying the same document, what any evaluation returning a document pays.
void BM_CopyDocument(benchmark::State& state) {
  const HighlightDocument d = keyed_document(1000);
  for (auto _ : state) {
    HighlightDocument copy = d;
    benchmark::DoNotOptimize(copy);
  }
}
BENCHMARK(BM_CopyDocument);

// 1,000 frames × 4 layers on the bear: every frame's light differs, so every frame searches.
void BM_BakeShot(benchmark::State& state) {
  const Surface surface(bench::real_model("cgal/bear.off"));
  const CurvatureField& curvature = surface.curvature(CurvatureOptions{});
  const HighlightDocument d = keyed_document(1000);
  for (auto _ : state) {
    ShotSolver solver(surface, curvature);
    std::size_t found = 0;
    for (int f = 1; f <= 1000; ++f)
      for (const TrackedLayer& t : solver.solve(d, f).layers)
        found += t.solved.found;
    benchmark::DoNotOptimize(found);
  }
  state.counters["frames"] = 1000;
}
BENCHMARK(BM_BakeShot)->Unit(benchmark::kMillisecond);

// What a jump to frame 100 costs right after an edit that changed what is tracked: the shot is
// tracked from its first frame (a light sweeping 1° a frame, two layers on the whole model).
// 0: the bear; 1: a raw scan of 1.2M triangles (bench_models.hpp).
void BM_TrackShot(benchmark::State& state) {
  const Surface surface(state.range(0) == 0 ? bench::real_model("cgal/bear.off")
                                            : bench::million_triangle_raw_scan());
  const CurvatureField& curvature = surface.curvature(CurvatureOptions{});
  surface.clusters();
  HighlightDocument d;
  d.timeline.last = 100;
  for (std::uint32_t id : {1u, 2u}) {
    HighlightLayer layer;
    layer.id = id;
    d.layers.push_back(layer);
  }
  for (int f : {1, 100}) {
    const double a = (40.0 + (f - 1)) * 3.14159265358979 / 180;
    d.light_keys.push_back({f, {std::cos(a), 0.4, std::sin(a)}, Interpolation::Linear});
  }
  double searched = 0;
  for (auto _ : state) {
    ShotSolver solver(surface, curvature);
    benchmark::DoNotOptimize(solver.solve(d, 100));
    searched += double(solver.frames_solved());
  }
  state.counters["frames"] = searched / double(state.iterations());
}
BENCHMARK(BM_TrackShot)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glint
