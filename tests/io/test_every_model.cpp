// Every model the setup fetches (except the bad-input ones), meshes and scenes, loads, and
// curvature and the probe give finite values on it.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/projector.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/error.hpp"

#include "models.hpp"

namespace glint {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::vector<std::string> fetched_models() {
  std::vector<std::string> models;
  const std::filesystem::path root(GLINT_MODELS_DIR);
  if (!std::filesystem::exists(root)) return models;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string relative = std::filesystem::relative(entry.path(), root).string();
    if (relative.find("bad/") != std::string::npos || relative[0] == '.') continue;
    // A scene's buffers (.bin) load with it, not on their own.
    try {
      mesh_format_for(entry.path());
    } catch (const InputError&) {
      continue;
    }
    models.push_back(relative);
  }
  std::sort(models.begin(), models.end());
  return models;
}

TEST(EveryModel, TheCacheHoldsTheModelsTheTestsUse) {
  const std::vector<std::string> models = fetched_models();
  for (const std::string& m : test::real_models())
    EXPECT_NE(std::find(models.begin(), models.end(), m), models.end()) << m << " is not fetched";
}

TEST(EveryModel, LoadsAndGivesFiniteCurvatureAndProbe) {
  const std::vector<std::string> models = fetched_models();
  ASSERT_GE(models.size(), 20u) << "run scripts/fetch-models.sh";
  for (const std::string& name : models) {
    SCOPED_TRACE(name);
    const Surface s(load_mesh(std::filesystem::path(GLINT_MODELS_DIR) / name).mesh);
    for (const CurvatureOptions& o :
         {CurvatureOptions{}, CurvatureOptions{0.0, true, CurvatureEstimator::WholeEdges}}) {
      const CurvatureField& c = s.curvature(o);
      for (const PrincipalCurvature& p : c.principal) {
        ASSERT_TRUE(std::isfinite(p.kmin) && std::isfinite(p.kmax));
        ASSERT_LE(p.kmin, p.kmax);
        ASSERT_TRUE(finite(p.emin) && finite(p.emax));
      }
    }
    const BoundingBox box = bounding_box(s.mesh());
    const glm::vec3 centre = 0.5f * (box.min + box.max);
    const Illumination lights[] = {
        {Light::directional({0.3f, 0.5f, 1}), Viewer::orthographic({0, 0, 1})},
        {Light::point(centre + 2.f * box.diagonal() * glm::vec3(1, 1, 1)),
         Viewer::perspective(centre + 2.f * box.diagonal() * glm::vec3(0, 0.3f, 1))}};
    MaximaFinder finder;
    for (const Illumination& il : lights) {
      for (const IntensityMaximum& m : finder.find(s, il)) {
        ASSERT_TRUE(finite(m.position) && finite(m.normal) && std::isfinite(m.residual));
        const ProjectorFrame f = make_projector(m, s.curvature({}), s);
        ASSERT_TRUE(finite(f.center) && finite(f.right) && finite(f.up) && finite(f.look));
        ASSERT_TRUE(std::isfinite(f.size.x) && std::isfinite(f.size.y) && f.size.x > 0
                    && f.size.y > 0);
      }
    }
  }
}

}  // namespace
}  // namespace glint
