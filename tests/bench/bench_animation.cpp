// The time axis: evaluating a keyed document at a frame, and baking a whole shot (evaluation,
// tracked per-frame search and projector for every frame), as `glint keys export` does, without
// the file. Figures in docs/performance.md.

#include <cmath>

#include <benchmark/benchmark.h>

#include "glint/geometry/document_at_frame.hpp"
#include "glint/geometry/shot_solver.hpp"
#include "glint/geometry/surface.hpp"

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
    HighlightSolver solver(surface, curvature);
    std::size_t found = 0;
    for (int f = 1; f <= 1000; ++f) {
      const HighlightDocument at = document_at_frame(d, f);
      for (const SolvedLayer& s : solver.solve(at, viewer_of(at.camera)))
        found += s.found;
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["frames"] = 1000;
}
BENCHMARK(BM_BakeShot)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glint
