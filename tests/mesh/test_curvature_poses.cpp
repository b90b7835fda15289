// Curvature of a mesh's later poses, evaluated on the neighbourhoods found on its rest pose
// (CurvatureStencil). Truths: on the pose it was found on, the stencil is compute_curvature() to
// the last bit; a rigid motion changes nothing but the directions; a uniform scale divides the
// curvatures by the scale; a flat sheet bent without stretching into a half cylinder of radius R
// has curvature 1/R across and 0 along its axis, as a cylinder made so from the start.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "glint/mesh/bounds.hpp"
#include "glint/mesh/normals.hpp"
#include "glint/mesh/surface.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

// A flat nx × ny grid of L × W in the z = 0 plane, each cell cut along alternating diagonals.
TriangleMesh make_sheet(double L, double W, int nx, int ny) {
  TriangleMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.positions.emplace_back(float(L * i / nx), float(W * j / ny), 0.f);
  auto at = [&](int i, int j) { return Index(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Index a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.triangles.emplace_back(a, b, c);
        m.triangles.emplace_back(a, c, d);
      } else {
        m.triangles.emplace_back(a, b, d);
        m.triangles.emplace_back(b, c, d);
      }
    }
  return m;
}

// The sheet rolled about the line x = 0, z = R without stretching: x is arc length.
Array<glm::vec3> rolled(const Array<glm::vec3>& sheet, double R) {
  Array<glm::vec3> out(sheet.size());
  for (std::size_t v = 0; v < sheet.size(); ++v) {
    const double a = sheet[v].x / R;
    out[v] = glm::vec3(float(R * std::sin(a)), sheet[v].y, float(R - R * std::cos(a)));
  }
  return out;
}

CurvatureField fresh_curvature(const TriangleMesh& mesh, const CurvatureOptions& options) {
  const MeshTopology topology = build_topology(mesh);
  Array<glm::vec3> face_normals, vertex_normals;
  compute_face_normals(mesh, face_normals);
  compute_vertex_normals(mesh, topology, face_normals, vertex_normals);
  return compute_curvature(mesh, topology, face_normals, vertex_normals, options,
                           mean_edge_length(mesh, topology));
}

TEST(CurvaturePoses, TheStencilOnItsOwnPoseIsTheBallToTheLastBit) {
  for (const CurvatureEstimator estimator :
       {CurvatureEstimator::SmoothBall, CurvatureEstimator::ClippedEdges,
        CurvatureEstimator::WholeEdges}) {
    const TriangleMesh mesh = test::make_ellipsoid(4, 1.0, 0.6, 0.3);
    const MeshTopology topology = build_topology(mesh);
    Array<glm::vec3> fn, vn;
    compute_face_normals(mesh, fn);
    compute_vertex_normals(mesh, topology, fn, vn);
    CurvatureOptions options;
    options.estimator = estimator;
    const double h = mean_edge_length(mesh, topology);
    const CurvatureField ball = compute_curvature(mesh, topology, fn, vn, options, h);
    const CurvatureStencil stencil = build_curvature_stencil(mesh.positions, topology, options, h);
    CurvatureField field;
    evaluate_curvature(stencil, mesh, topology, fn, vn, field);
    EXPECT_EQ(field.radius, ball.radius);
    ASSERT_EQ(field.principal.size(), ball.principal.size());
    for (std::size_t v = 0; v < ball.principal.size(); ++v) {
      ASSERT_EQ(field.principal[v].kmin, ball.principal[v].kmin) << v;
      ASSERT_EQ(field.principal[v].kmax, ball.principal[v].kmax) << v;
      ASSERT_EQ(field.principal[v].emin, ball.principal[v].emin) << v;
    }
  }
}

TEST(CurvaturePoses, ARigidMotionTurnsTheDirectionsAndKeepsTheCurvatures) {
  Surface s(test::make_ellipsoid(4, 1.0, 0.6, 0.3));
  const CurvatureField rest = s.curvature({});  // a copy: the next pose replaces the field
  const glm::mat4 motion = glm::rotate(glm::translate(glm::mat4(1.f), glm::vec3(3.f, -2.f, 1.f)),
                                       0.7f, glm::normalize(glm::vec3(1.f, 2.f, 0.5f)));
  Array<glm::vec3> moved(s.mesh().positions.size());
  for (std::size_t v = 0; v < moved.size(); ++v)
    moved[v] = glm::vec3(motion * glm::vec4(s.mesh().positions[v], 1.f));
  s.set_positions(moved);
  ASSERT_TRUE(s.posed());
  const CurvatureField& posed = s.curvature({});
  EXPECT_EQ(posed.radius, rest.radius);
  const glm::mat3 turn(motion);
  for (std::size_t v = 0; v < moved.size(); ++v) {
    const PrincipalCurvature& a = rest.principal[v];
    const PrincipalCurvature& b = posed.principal[v];
    // Float rounding of positions near 4 units and of normals: relative 1e-4 of the largest
    // curvature (the ellipsoid's 1/0.3²·… ≈ 11).
    ASSERT_NEAR(b.kmax, a.kmax, 2e-3f) << v;
    ASSERT_NEAR(b.kmin, a.kmin, 2e-3f) << v;
    if (a.kmax - a.kmin > 0.05f * a.kmax) {  // directions are meaningless near umbilics
      ASSERT_GT(std::abs(glm::dot(b.emin, turn * a.emin)), 0.999f) << v;
    }
  }
}

TEST(CurvaturePoses, AUniformScaleDividesTheCurvatures) {
  Surface s(test::make_icosphere(4, 1.0));
  const CurvatureField rest = s.curvature({});
  Array<glm::vec3> scaled = s.mesh().positions;
  for (glm::vec3& p : scaled) {
    p *= 3.f;
  }
  s.set_positions(scaled);
  const CurvatureField& posed = s.curvature({});
  for (std::size_t v = 0; v < scaled.size(); ++v) {
    // The same edges with the same shares, every length ×3: the tensor's β·|e|/|B| ÷ 3.
    ASSERT_NEAR(posed.principal[v].kmax, rest.principal[v].kmax / 3.f, 1e-5f) << v;
    ASSERT_NEAR(posed.principal[v].kmin, rest.principal[v].kmin / 3.f, 1e-5f) << v;
  }
}

TEST(CurvaturePoses, AFlatSheetRolledIntoAHalfCylinderHasItsCurvature) {
  const double R = 0.5, L = std::numbers::pi * R, W = 2.0;
  Surface s(make_sheet(L, W, 48, 80));  // edges about 0.03, as the cylinder test's mesh
  CurvatureOptions o;
  o.radius = 0.12;
  for (const PrincipalCurvature& p : s.curvature(o).principal) {
    ASSERT_NEAR(p.kmax, 0.f, 1e-6f);
  }
  const Array<glm::vec3> sheet = s.mesh().positions;
  s.set_positions(rolled(sheet, R));
  const CurvatureField& posed = s.curvature(o);
  const CurvatureField fresh = fresh_curvature(s.mesh(), o);
  int checked = 0;
  for (std::size_t v = 0; v < sheet.size(); ++v) {
    const glm::vec3 p = sheet[v];
    // Away from the sheet's rim by more than a ball.
    if (p.x < 0.2f || p.x > float(L) - 0.2f || p.y < 0.2f || p.y > float(W) - 0.2f) continue;
    ++checked;
    const PrincipalCurvature& pc = posed.principal[v];
    // The cylinder test's tolerances: its mesh and ball are the same size.
    EXPECT_NEAR(pc.kmax, 1 / R, 0.04 / R) << v;
    EXPECT_NEAR(pc.kmin, 0.0, 0.03 / R) << v;
    EXPECT_GT(std::abs(pc.emin.y), 0.999f) << "e_min must run along the axis";
    // Rolling keeps every edge's length to within (h/R)²/24 ≈ 1e-4: the rest pose's balls are
    // the rolled mesh's own, up to the vertices on their rims.
    EXPECT_NEAR(pc.kmax, fresh.principal[v].kmax, 0.02 / R) << v;
  }
  EXPECT_GT(checked, 1000);
}

TEST(CurvaturePoses, TheRestPoseComesBackExactly) {
  Surface s(test::make_torus(1.0, 0.3, 64, 24));
  const CurvatureField rest = s.curvature({});
  const Array<glm::vec3> positions = s.mesh().positions;
  s.set_positions(rolled(positions, 2.0));
  s.set_positions(positions);
  const CurvatureField& back = s.curvature({});
  for (std::size_t v = 0; v < positions.size(); ++v) {
    ASSERT_EQ(back.principal[v].kmax, rest.principal[v].kmax) << v;
    ASSERT_EQ(back.principal[v].kmin, rest.principal[v].kmin) << v;
  }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

TEST(CurvaturePoses, OnDemandGivesTheWholeFieldsBitsWhereverItIsRead) {
  const double R = 0.5;
  CurvatureOptions o;
  o.radius = 0.12;
  Surface lazy(make_sheet(std::numbers::pi * R, 2.0, 48, 80)),
      eager(make_sheet(std::numbers::pi * R, 2.0, 48, 80));
  lazy.curvature(o);
  eager.curvature(o);
  const Array<glm::vec3> pose = rolled(lazy.mesh().positions, R);
  lazy.set_positions(pose);
  eager.set_positions(pose);
  const CurvatureField& whole = eager.curvature(o);
  const CurvatureField& some = lazy.curvature_on_demand(o);
  ASSERT_TRUE(some.on_demand) << "a pose's field is evaluated where it is read";
  for (Index v = 0; v < Index(pose.size()); v += 97) {
    ASSERT_EQ(some.at(v).kmax, whole.principal[v].kmax) << v;
    ASSERT_EQ(some.at(v).emin, whole.principal[v].emin) << v;
  }
  // Interpolated at a point, as the projector reads it.
  const PrincipalCurvature a =
      principal_curvature_at(some, lazy.mesh(), lazy.vertex_normals(), 1234, 0.2, 0.3);
  const PrincipalCurvature b =
      principal_curvature_at(whole, eager.mesh(), eager.vertex_normals(), 1234, 0.2, 0.3);
  EXPECT_EQ(a.kmax, b.kmax);
  EXPECT_EQ(a.emin, b.emin);
  // A copy is complete; so is the field curvature() gives, the same object, to the bit.
  const CurvatureField copy = some;
  EXPECT_FALSE(copy.on_demand);
  const CurvatureField& completed = lazy.curvature(o);
  EXPECT_EQ(&completed, &some);
  EXPECT_FALSE(completed.on_demand);
  for (std::size_t v = 0; v < pose.size(); ++v) {
    ASSERT_EQ(completed.principal[v].kmax, whole.principal[v].kmax) << v;
    ASSERT_EQ(completed.principal[v].kmin, whole.principal[v].kmin) << v;
    ASSERT_EQ(copy.principal[v].kmin, whole.principal[v].kmin) << v;
  }
  // On the rest pose each vertex's ball is walked when it is read: compute_curvature()'s bits.
  const TriangleMesh torus = test::make_torus(1.0, 0.3, 64, 24);
  Surface still(torus);
  const CurvatureField expected = fresh_curvature(still.mesh(), o);
  const CurvatureField& read = still.curvature_on_demand(o);
  ASSERT_TRUE(read.on_demand);
  for (Index v = 0; v < Index(torus.positions.size()); v += 53) {
    ASSERT_EQ(read.at(v).kmin, expected.principal[v].kmin) << v;
    ASSERT_EQ(read.at(v).emax, expected.principal[v].emax) << v;
  }
  const CurvatureField& whole_rest = still.curvature(o);
  EXPECT_EQ(&whole_rest, &read);
  EXPECT_FALSE(whole_rest.on_demand);
  for (std::size_t v = 0; v < torus.positions.size(); ++v)
    ASSERT_EQ(whole_rest.principal[v].kmax, expected.principal[v].kmax) << v;
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// The positions waved along x: a pose that bends every part of a torus.
Array<glm::vec3> bent_along_x(Array<glm::vec3> positions) {
  for (glm::vec3& p : positions)
    p.z += 0.3f * std::sin(2.f * p.x);
  return positions;
}

// A pose handed from one surface to another of the same mesh (a thread that poses its own
// surface gives the pose to the one a view draws): the receiving surface answers with the
// giver's bits, and computes nothing.
TEST(CurvaturePoses, AnAdoptedPoseIsTheGiversToTheBit) {
  const TriangleMesh torus = test::make_torus(1.0, 0.3, 64, 24);
  Surface giver(torus), taker(torus);
  const Array<glm::vec3> bent = bent_along_x(torus.positions);
  giver.set_positions(bent, 42);
  giver.curvature({});
  Surface::PoseArrays pose = giver.copy_pose({CurvatureOptions{}});
  const std::uint64_t before = taker.pose_id();
  taker.adopt_pose(std::move(pose));
  EXPECT_EQ(taker.pose_tag(), 42u);
  EXPECT_GT(taker.pose_id(), before) << "views that follow the pose id see a new pose";
  EXPECT_TRUE(taker.posed());
  EXPECT_EQ(taker.rest_positions(), torus.positions);
  EXPECT_EQ(taker.mesh().positions, giver.mesh().positions);
  EXPECT_EQ(taker.face_normals(), giver.face_normals());
  EXPECT_EQ(taker.vertex_normals(), giver.vertex_normals());
  const FaceClusters &a = giver.clusters(), &b = taker.clusters();
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.face_normals, b.face_normals);
  ASSERT_EQ(a.clusters.size(), b.clusters.size());
  for (std::size_t c = 0; c < a.clusters.size(); ++c) {
    ASSERT_EQ(a.clusters[c].radius, b.clusters[c].radius) << c;
    ASSERT_EQ(a.clusters[c].bounds.direction_cos, b.clusters[c].bounds.direction_cos) << c;
    ASSERT_EQ(a.clusters[c].bounds.vertex_normals.axis, b.clusters[c].bounds.vertex_normals.axis);
  }
  // The curvature came with it, complete: asked for on demand, it is the same field.
  const CurvatureField& on_demand = taker.curvature_on_demand({});
  EXPECT_FALSE(on_demand.on_demand);
  const CurvatureField& expected = giver.curvature({});
  for (std::size_t v = 0; v < bent.size(); ++v) {
    ASSERT_EQ(on_demand.principal[v].kmax, expected.principal[v].kmax) << v;
    ASSERT_EQ(on_demand.principal[v].emin, expected.principal[v].emin) << v;
  }
  // A later pose of its own is evaluated on the rest pose's neighbourhoods, as the giver's.
  taker.set_positions(torus.positions);
  giver.set_positions(torus.positions);
  for (std::size_t v = 0; v < bent.size(); v += 37)
    ASSERT_EQ(taker.curvature({}).principal[v].kmin, giver.curvature({}).principal[v].kmin) << v;

  // A pose of another mesh is refused, and the surface keeps its own.
  Surface other(test::make_torus(1.0, 0.3, 32, 12));
  other.set_positions(other.mesh().positions, 7);
  EXPECT_THROW(taker.adopt_pose(other.copy_pose({})), std::invalid_argument);
  EXPECT_EQ(taker.mesh().positions, torus.positions);
}

// A pose handed over without its curvature (a shot with projected layers only) brings the rest
// pose's neighbourhoods: the view that adopted it evaluates a few vertices of the pose's field
// on demand with the giver's stencil, to the giver's bits, instead of walking every vertex's
// ball again (seconds on a character of half a million triangles).
TEST(CurvaturePoses, AnAdoptedPoseSharesTheStencilItsCurvatureIsEvaluatedOn) {
  const TriangleMesh torus = test::make_torus(1.0, 0.3, 64, 24);
  Surface giver(torus), taker(torus);
  const Array<glm::vec3> bent = bent_along_x(torus.positions);
  giver.set_positions(bent, 42);
  const CurvatureField& given = giver.curvature_on_demand({});
  EXPECT_TRUE(given.on_demand);
  const std::shared_ptr<const CurvatureStencil> stencil = giver.curvature_stencil({});
  ASSERT_TRUE(stencil);
  EXPECT_FALSE(taker.curvature_stencil({}));
  taker.adopt_pose(giver.copy_pose({}));
  EXPECT_EQ(taker.curvature_stencil({}), stencil) << "the same stencil, not a copy or a new one";
  const CurvatureField& read = taker.curvature_on_demand({});
  EXPECT_TRUE(read.on_demand) << "no curvature came with the pose";
  for (Index v = 0; v < Index(bent.size()); v += 29) {
    ASSERT_EQ(read.at(v).kmax, given.at(v).kmax) << v;
    ASSERT_EQ(read.at(v).kmin, given.at(v).kmin) << v;
    ASSERT_EQ(read.at(v).emax, given.at(v).emax) << v;
  }
  // Options it has no stencil for are built as before.
  CurvatureOptions wider;
  wider.radius = 0.2;
  EXPECT_FALSE(taker.curvature_stencil(wider));
  EXPECT_EQ(taker.curvature_on_demand(wider).at(5).kmax,
            giver.curvature_on_demand(wider).at(5).kmax);
  EXPECT_NE(taker.curvature_stencil(wider), giver.curvature_stencil(wider));

  // A stencil of another mesh is refused.
  Surface other(test::make_torus(1.0, 0.3, 32, 12));
  other.set_positions(other.mesh().positions, 7);
  other.curvature_on_demand({});
  Surface::PoseArrays foreign = taker.copy_pose({});
  foreign.stencils = {other.curvature_stencil({})};
  EXPECT_THROW(taker.adopt_pose(std::move(foreign)), std::invalid_argument);
}

}  // namespace
}  // namespace glint
