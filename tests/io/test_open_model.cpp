// Opening a character as Studio does, off the calling thread, with progress and Cancel: the
// model a background open hands over is the one a direct open gives, two opens at once share
// nothing, and Cancel from another thread stops the work. Run under the tsan preset, these are
// the checks that the loading path has no data race.

#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "glint/io/open_model.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"

#include "models.hpp"

namespace glint {
namespace {

void expect_same_model(const LoadedModel& a, const LoadedModel& b) {
  ASSERT_EQ(a.surface->mesh().face_count(), b.surface->mesh().face_count());
  ASSERT_EQ(a.curvature->principal.size(), b.curvature->principal.size());
  EXPECT_EQ(a.sha256, b.sha256);
  EXPECT_EQ(a.report.warnings, b.report.warnings);
  // Same input, same arithmetic: the curvature is bit for bit the same on any thread.
  for (std::size_t v = 0; v < a.curvature->principal.size(); ++v) {
    ASSERT_EQ(a.curvature->principal[v].kmax, b.curvature->principal[v].kmax) << "vertex " << v;
    ASSERT_EQ(a.curvature->principal[v].kmin, b.curvature->principal[v].kmin) << "vertex " << v;
  }
}

TEST(OpenModel, OnAnotherThreadGivesTheModelOfADirectOpen) {
  const auto bear = test::model_path("cgal/bear.off");
  const auto direct = open_model(bear);
  std::unique_ptr<LoadedModel> background;
  std::atomic<int> reports{0};
  std::thread worker([&] {
    background = open_model(bear, {}, [&](const char*, double) {
      reports.fetch_add(1);
      return true;
    });
  });
  worker.join();
  ASSERT_TRUE(background);
  EXPECT_GT(reports.load(), 5);
  expect_same_model(*direct, *background);
  EXPECT_TRUE(background->path.is_absolute());
  EXPECT_EQ(background->sidecar, sidecar_path_for(background->path));
}

// Opened on another thread with the curvature left to be read (as Studio opens), the field
// read on this thread afterwards is the whole field's, vertex for vertex, and it completes.
TEST(OpenModel, CurvatureOnDemandIsTheWholeFieldWhereverItIsRead) {
  const auto bear = test::model_path("cgal/bear.off");
  const auto whole = open_model(bear);
  std::unique_ptr<LoadedModel> lazy;
  std::thread worker([&] { lazy = open_model(bear, {}, {}, CurvatureAtOpen::OnDemand); });
  worker.join();
  ASSERT_TRUE(lazy && lazy->curvature);
  EXPECT_TRUE(lazy->curvature->on_demand);
  for (Index v = 0; v < Index(whole->curvature->principal.size()); v += 101) {
    ASSERT_EQ(lazy->curvature->at(v).kmax, whole->curvature->principal[v].kmax) << v;
    ASSERT_EQ(lazy->curvature->at(v).emin, whole->curvature->principal[v].emin) << v;
  }
  lazy->curvature->complete();
  expect_same_model(*whole, *lazy);
}

TEST(OpenModel, TwoOpensAtOnceShareNothing) {
  const auto bear = test::model_path("cgal/bear.off");
  std::unique_ptr<LoadedModel> first, second;
  std::thread a([&] { first = open_model(bear); });
  std::thread b([&] { second = open_model(bear); });
  a.join();
  b.join();
  ASSERT_TRUE(first && second);
  EXPECT_NE(first->surface.get(), second->surface.get());
  expect_same_model(*first, *second);
}

TEST(OpenModel, CancelFromTheUiThreadStopsTheWork) {
  const auto bear = test::model_path("cgal/bear.off");
  std::atomic<bool> cancel{false}, started_curvature{false}, cancelled{false};
  std::atomic<double> last_fraction{0.0};
  std::thread worker([&] {
    try {
      open_model(bear, {}, [&](const char* stage, double fraction) {
        if (std::string(stage) == "Estimating the curvature") started_curvature = true;
        last_fraction = fraction;
        return !cancel.load();
      });
    } catch (const Cancelled&) {
      cancelled = true;
    }
  });
  while (!started_curvature.load() && !cancelled.load())
    std::this_thread::yield();
  cancel = true;
  worker.join();
  EXPECT_TRUE(cancelled.load());
  EXPECT_LT(last_fraction.load(), 1.0);  // it never reached "Ready"
}

TEST(OpenModel, ASidecarOpensItsModelAndItsLayers) {
  const auto direct = open_model(test::model_path("cgal/bear.off"));
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "glint-open-model-test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(test::model_path("cgal/bear.off"), folder / "bear.off");
  HighlightDocument document;
  document.model_file = "bear.off";
  document.layers.emplace_back();
  document.layers.back().name = "Cheek";
  save_sidecar(document, folder / "bear.glint.json");

  std::unique_ptr<LoadedModel> opened;
  std::thread worker([&] { opened = open_model(folder / "bear.glint.json"); });
  worker.join();
  ASSERT_TRUE(opened && opened->highlights);
  EXPECT_EQ(opened->path, folder / "bear.off");
  EXPECT_EQ(opened->sidecar, folder / "bear.glint.json");
  ASSERT_EQ(opened->highlights->layers.size(), 1u);
  EXPECT_EQ(opened->highlights->layers[0].name, "Cheek");
  expect_same_model(*direct, *opened);
  std::filesystem::remove_all(folder);
}

TEST(OpenModel, ASidecarWithoutAModelIsAnInputErrorNamingTheField) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "glint-open-model-no-model.glint.json";
  HighlightDocument document;
  save_sidecar(document, file);
  try {
    open_model(file);
    FAIL() << "a document naming no model opened";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.place(), "/model/file");
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace glint
