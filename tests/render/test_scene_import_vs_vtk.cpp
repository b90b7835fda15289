// Flattening a glTF scene against an independent reader: VTK 9.1's vtkGLTFReader places every
// primitive of every node in the world itself. A multi-node engine model (115 placed meshes,
// nested transforms) must give the same world positions and the same triangles, within
// 1e-5 × the bounding-box diagonal, as Glint's assimp path.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCompositeDataIterator.h>
#include <vtkGLTFReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "glint/character/rig.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/mesh/bounds.hpp"

#include "models.hpp"

namespace glint {
namespace {

// Positions snapped to a grid of the tolerance: equal keys, or keys one cell apart, are the same
// point. A key is compared with its 27 neighbours.
using Cell = std::array<long long, 3>;
Cell cell_of(const glm::dvec3& p, double tolerance) {
  return {std::llround(p.x / tolerance), std::llround(p.y / tolerance),
          std::llround(p.z / tolerance)};
}

struct PointGrid {
  double tolerance;
  std::map<Cell, std::vector<glm::dvec3>> cells;
  void add(const glm::dvec3& p) { cells[cell_of(p, tolerance)].push_back(p); }
  bool has_near(const glm::dvec3& p) const {
    const Cell c = cell_of(p, tolerance);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const glm::dvec3& q : it->second)
            if (glm::distance(p, q) <= tolerance) return true;
        }
    return false;
  }
};

struct VtkScene {
  std::vector<glm::dvec3> points;
  std::vector<std::array<glm::dvec3, 3>> triangles;
};

// The scene as vtkGLTFReader gives it; with `seconds`, posed at that time of animation 0.
VtkScene read_with_vtk(const std::filesystem::path& file, std::optional<double> seconds = {},
                       int animation = 0) {
  vtkNew<vtkGLTFReader> reader;
  reader->SetFileName(file.string().c_str());
  if (seconds) {
    reader->SetFrameRate(60);
    reader->ApplyDeformationsToGeometryOn();
    reader->UpdateInformation();
    reader->EnableAnimation(vtkIdType(animation));
    reader->UpdateTimeStep(*seconds);
  } else {
    reader->Update();
  }
  VtkScene out;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(reader->GetOutput()->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (!poly) continue;
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
      double p[3];
      poly->GetPoint(i, p);
      out.points.emplace_back(p[0], p[1], p[2]);
    }
    vtkCellArray* polys = poly->GetPolys();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
      if (n != 3) continue;
      std::array<glm::dvec3, 3> t;
      for (int c = 0; c < 3; ++c) {
        double p[3];
        poly->GetPoint(ids[c], p);
        t[std::size_t(c)] = glm::dvec3(p[0], p[1], p[2]);
      }
      out.triangles.push_back(t);
    }
  }
  return out;
}

// A triangle as its three corners' cells, in sorted order: the same triangle whatever the
// corner order.
std::array<Cell, 3> triangle_key(std::array<glm::dvec3, 3> t, double tolerance) {
  std::array<Cell, 3> k{cell_of(t[0], tolerance), cell_of(t[1], tolerance),
                        cell_of(t[2], tolerance)};
  std::sort(k.begin(), k.end());
  return k;
}

TEST(SceneImportAgainstVtk, AMultiNodeGltfFlattensToTheSameWorldGeometry) {
  const std::filesystem::path file =
      test::model_path("assimp/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  const LoadedMesh ours = load_mesh(file);
  const VtkScene theirs = read_with_vtk(file);
  ASSERT_GT(theirs.points.size(), 1000u);
  ASSERT_GT(ours.scene.parts.size(), 100u);

  const double tolerance = 1e-5 * bounding_box(ours.mesh).diagonal();
  PointGrid their_points{tolerance, {}};
  for (const glm::dvec3& p : theirs.points)
    their_points.add(p);
  PointGrid our_points{tolerance, {}};
  for (const glm::vec3& p : ours.mesh.positions)
    our_points.add(glm::dvec3(p));
  std::size_t ours_missing = 0, theirs_missing = 0;
  for (const glm::vec3& p : ours.mesh.positions)
    ours_missing += !their_points.has_near(glm::dvec3(p));
  for (const glm::dvec3& p : theirs.points)
    theirs_missing += !our_points.has_near(p);
  EXPECT_EQ(ours_missing, 0u) << "of " << ours.mesh.vertex_count() << " positions";
  EXPECT_EQ(theirs_missing, 0u) << "of " << theirs.points.size() << " positions";

  // Every triangle VTK reads is ours or one we dropped as degenerate. Keys are compared with
  // the cell size of the tolerance: corners within it of a cell boundary could round apart, so
  // a handful of misses would point at rounding, many at a wrong placement.
  EXPECT_EQ(theirs.triangles.size(), ours.mesh.face_count() + ours.report.degenerate_faces_removed);
  std::map<std::array<Cell, 3>, int> our_triangles;
  for (const glm::uvec3& t : ours.mesh.triangles)
    ++our_triangles[triangle_key(
        {glm::dvec3(ours.mesh.positions[t.x]), glm::dvec3(ours.mesh.positions[t.y]),
         glm::dvec3(ours.mesh.positions[t.z])},
        tolerance)];
  std::size_t matched = 0;
  for (const auto& t : theirs.triangles) {
    const auto it = our_triangles.find(triangle_key(t, tolerance));
    if (it != our_triangles.end() && it->second > 0) {
      --it->second;
      ++matched;
    }
  }
  EXPECT_GE(double(matched), 0.999 * double(ours.mesh.face_count()));
}

// Our pose of `file`'s clip `clip` against VTK's at each of `times` (seconds): every vertex of
// ours near one of theirs and back, within 1e-4 of the diagonal. Returns how far the clip moved
// a vertex from the mesh as loaded, at most.
double largest_motion_matching_vtk(const std::filesystem::path& file, const LoadedMesh& ours,
                                   std::initializer_list<double> times, int clip = 0) {
  const Rig& rig = ours.scene.rig;
  const double rate = ours.scene.clips.at(std::size_t(clip)).ticks_per_second;
  const double tolerance = 1e-4 * bounding_box(ours.mesh).diagonal();
  double largest_motion = 0;
  for (const double seconds : times) {
    SCOPED_TRACE(seconds);
    const Array<glm::vec3> posed = posed_positions(rig, clip, seconds * rate);
    const VtkScene theirs = read_with_vtk(file, seconds, clip);
    EXPECT_FALSE(theirs.points.empty());
    PointGrid their_points{tolerance, {}}, our_points{tolerance, {}};
    for (const glm::dvec3& p : theirs.points)
      their_points.add(p);
    for (const glm::vec3& p : posed)
      our_points.add(glm::dvec3(p));
    for (std::size_t v = 0; v < posed.size(); ++v) {
      EXPECT_TRUE(their_points.has_near(glm::dvec3(posed[v]))) << "vertex " << v;
      largest_motion =
          std::max(largest_motion, double(glm::distance(posed[v], ours.mesh.positions[v])));
    }
    for (const glm::dvec3& p : theirs.points)
      EXPECT_TRUE(our_points.has_near(p));
  }
  return largest_motion;
}

TEST(SkinningAgainstVtk, APosedGltfAgreesWithVtksSkinningAtEveryTime) {
  // assimp's simple_skin: a strip of 10 vertices on two joints, one 5.5 s rotation clip.
  const std::filesystem::path file = test::model_path("assimp/glTF2/simple_skin/simple_skin.gltf");
  const LoadedMesh ours = load_mesh(file);
  ASSERT_TRUE(ours.scene.rig.skinned());
  ASSERT_EQ(ours.scene.rig.mesh_position.size(), ours.mesh.vertex_count());
  ASSERT_EQ(ours.scene.clips.size(), 1u);
  const double moved = largest_motion_matching_vtk(file, ours, {0.0, 0.8, 1.7, 2.9, 4.1, 5.5});
  // Not a still figure: the clip moves vertices by a good part of the strip's size.
  EXPECT_GT(moved, 0.2 * bounding_box(ours.mesh).diagonal());
}

TEST(SkinningAgainstVtk, TheRiggedFigureAgreesWithVtkInEveryClip) {
  // Qt 3D's copy of the Khronos RiggedFigure: 370 vertices skinned to 19 joints; 19 clips of
  // 1.25 s, each turning one joint.
  const std::filesystem::path file = test::model_path("qt3d/RiggedFigure/RiggedFigure.gltf");
  const LoadedMesh ours = load_mesh(file);
  ASSERT_TRUE(ours.scene.rig.skinned());
  EXPECT_EQ(ours.scene.bones.size(), 19u);
  ASSERT_EQ(ours.scene.clips.size(), 19u);
  double moved = 0;
  for (int clip = 0; clip < 19; ++clip) {
    SCOPED_TRACE(clip);
    EXPECT_NEAR(ours.scene.clips[std::size_t(clip)].duration_seconds(), 1.25, 1e-6);
    moved = std::max(moved, largest_motion_matching_vtk(file, ours, {0.0, 0.4, 0.9, 1.25}, clip));
  }
  EXPECT_GT(moved, 0.05 * bounding_box(ours.mesh).diagonal());
}

TEST(SkinningAgainstVtk, AMorphedGltfAgreesWithVtksMorphingAtEveryTime) {
  // The glTF sample's AnimatedMorphCube: two morph targets whose weights one 4.2 s clip keys.
  const std::filesystem::path file = test::model_path(
      "assimp/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf");
  const LoadedMesh ours = load_mesh(file);
  const Rig& rig = ours.scene.rig;
  ASSERT_EQ(rig.morphs.size(), 1u);
  ASSERT_EQ(rig.morphs[0].deltas.size(), 2u);
  ASSERT_EQ(ours.scene.clips.size(), 1u);
  ASSERT_EQ(rig.clip_morph_tracks.at(0).size(), 1u);
  const double moved = largest_motion_matching_vtk(file, ours, {0.0, 0.6, 1.3, 2.1, 2.9, 3.6, 4.2});
  // The targets move the cube's vertices by a good part of its size.
  EXPECT_GT(moved, 0.2 * bounding_box(ours.mesh).diagonal());
}

TEST(SkinningAgainstVtk, TheRestPoseIsWhatVtkSkinsWithoutAClip) {
  // Skinned at the nodes' rest transforms. A file's rest pose need not be its bind pose (the
  // mesh as stored): simple_skin's is not, so the two readers must agree on it.
  const std::filesystem::path file = test::model_path("assimp/glTF2/simple_skin/simple_skin.gltf");
  const LoadedMesh ours = load_mesh(file);
  const Array<glm::vec3> rest =
      posed_positions(ours.scene.rig, node_transforms(ours.scene.rig, -1, 0));
  const VtkScene theirs = read_with_vtk(file);
  const double tolerance = 1e-4 * bounding_box(ours.mesh).diagonal();
  PointGrid their_points{tolerance, {}};
  for (const glm::dvec3& p : theirs.points)
    their_points.add(p);
  double moved = 0;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    EXPECT_TRUE(their_points.has_near(glm::dvec3(rest[v]))) << "vertex " << v;
    moved = std::max(moved, double(glm::distance(rest[v], ours.mesh.positions[v])));
  }
  EXPECT_GT(moved, 0.1);  // the rest pose bends the strip away from its bind pose
  // The ninja's rest pose is its bind pose: skinned at rest, every vertex stays put.
  const LoadedMesh ninja = load_mesh(test::model_path("irrlicht/ninja.b3d"));
  const Array<glm::vec3> still =
      posed_positions(ninja.scene.rig, node_transforms(ninja.scene.rig, -1, 0));
  for (std::size_t v = 0; v < still.size(); ++v)
    ASSERT_LT(glm::distance(still[v], ninja.mesh.positions[v]),
              1e-4 * bounding_box(ninja.mesh).diagonal());
}

}  // namespace
}  // namespace glint
