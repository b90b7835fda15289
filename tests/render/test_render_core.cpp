// Render-module pieces that need no GL context: silhouettes against vtkPolyDataSilhouette, PNG
// input, built-in textures.

#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataSilhouette.h>

#include "glint/highlights/silhouette_edges.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/error.hpp"
#include "glint/mesh/surface.hpp"
#include "glint/render/highlight_textures.hpp"

#include "image_compare.hpp"
#include "models.hpp"

namespace glint::test {
namespace {

vtkSmartPointer<vtkPolyData> to_polydata(const TriangleMesh& m) {
  vtkNew<vtkPoints> points;
  for (const glm::vec3& p : m.positions)
    points->InsertNextPoint(p.x, p.y, p.z);
  vtkNew<vtkCellArray> polys;
  for (const glm::uvec3& t : m.triangles) {
    const vtkIdType ids[3] = {t.x, t.y, t.z};
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

std::set<std::pair<Index, Index>> vtk_silhouette(vtkPolyData* pd, const Viewer& viewer) {
  vtkNew<vtkPolyDataSilhouette> s;
  s->SetInputData(pd);
  s->SetEnableFeatureAngle(0);
  s->SetBorderEdges(0);
  if (viewer.kind == Viewer::Kind::Perspective) {
    s->SetDirectionToSpecifiedOrigin();
    s->SetOrigin(viewer.vector.x, viewer.vector.y, viewer.vector.z);
  } else {
    s->SetDirectionToSpecifiedVector();
    s->SetVector(viewer.vector.x, viewer.vector.y, viewer.vector.z);
  }
  s->Update();
  std::set<std::pair<Index, Index>> edges;
  vtkCellArray* lines = s->GetOutput()->GetLines();
  lines->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  while (lines->GetNextCell(n, ids))
    edges.emplace(Index(std::min(ids[0], ids[1])), Index(std::max(ids[0], ids[1])));
  return edges;
}

// Glint's edges against vtkPolyDataSilhouette's for random viewers around the surface, every
// other one orthographic; at least `at_least` edges each. Both in the mesh's order and in the
// face clusters' (as the renderer extracts them), whose vertex numbers map back to the mesh's.
void expect_vtk_edge_sets(const Surface& s, unsigned seed, int viewers, std::size_t at_least,
                          const std::string& what) {
  const auto pd = to_polydata(s.mesh());
  SilhouetteExtractor ours(s.mesh(), s.topology(), s.face_normals());
  SilhouetteExtractor clustered(s.mesh(), s.topology(), s.face_normals(), {}, &s.clusters());
  ASSERT_NE(clustered.mesh_vertices(), nullptr);
  const Array<Index>& to_mesh = *clustered.mesh_vertices();
  const BoundingBox box = bounding_box(s.mesh());
  const glm::vec3 centre = 0.5f * (box.min + box.max);
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  for (int trial = 0; trial < viewers; ++trial) {
    const glm::vec3 d = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
    const Viewer viewer = trial % 2 ? Viewer::orthographic(d)
                                    : Viewer::perspective(centre + 1.5f * box.diagonal() * d);
    std::set<std::pair<Index, Index>> mine, in_cluster_order;
    for (const glm::uvec2& e : ours.extract(viewer))
      mine.emplace(e.x, e.y);
    for (const glm::uvec2& e : clustered.extract(viewer)) {
      const Index a = to_mesh[e.x], b = to_mesh[e.y];
      in_cluster_order.emplace(std::min(a, b), std::max(a, b));
    }
    const auto theirs = vtk_silhouette(pd, viewer);
    EXPECT_GE(theirs.size(), at_least) << what;
    EXPECT_EQ(mine, theirs) << what << " viewer " << trial;
    EXPECT_EQ(in_cluster_order, theirs) << what << " viewer " << trial << ", cluster order";
  }
}

class SilhouetteAgainstVtk : public ::testing::TestWithParam<std::string> {};

TEST_P(SilhouetteAgainstVtk, SameEdgeSetForManyViewers) {
  expect_vtk_edge_sets(Surface(load_mesh(model_path(GetParam())).mesh), 17, 8, 1, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Models, SilhouetteAgainstVtk,
                         ::testing::Values("cgal/bear.off", "cgal/cow.off", "cgal/armadillo.off",
                                           "cgal/man.off", "glmark2/bunny.obj",
                                           "cgal/elephant.off"),
                         [](const auto& model) { return test::model_test_name(model.param); });

// The facing test keeps plane offsets from the middle of the mesh: millimetres, kilometres and
// a model far from the origin must give VTK's edges too, in perspective and orthographic.
TEST(SilhouetteAgainstVtk, SameEdgeSetInOtherUnitsAndFarFromTheOrigin) {
  const TriangleMesh bear = load_mesh(model_path("cgal/bear.off")).mesh;
  struct Placement {
    float scale;
    glm::vec3 offset;
  };
  for (const Placement& placement :
       {Placement{0.001f, glm::vec3(0.f)}, Placement{1000.f, glm::vec3(0.f)},
        Placement{1.f, glm::vec3(1e4f, -5e3f, 2e3f)},
        Placement{100.f, glm::vec3(-2e5f, 3e4f, 1e5f)}}) {
    TriangleMesh moved = bear;
    for (glm::vec3& p : moved.positions)
      p = placement.scale * p + placement.offset;
    expect_vtk_edge_sets(Surface(std::move(moved)), 23, 6, 100,
                         "scale " + std::to_string(placement.scale) + " offset "
                             + std::to_string(placement.offset.x));
  }
}

// An extractor for a later pose or other options takes the last one's layout (edges, faces,
// borders in cluster order) and finds what a fresh extractor of that pose finds; one in the
// mesh's own order builds its own.
TEST(Silhouettes, ALaterPoseReusesTheLayoutAndFindsTheSameEdges) {
  const TriangleMesh devil = load_mesh(model_path("cgal/mannequin-devil.off")).mesh;
  Surface s(devil);
  SilhouetteOptions options;
  options.border_edges = true;
  options.crease_angle_degrees = 50.f;
  const SilhouetteExtractor rest(s.mesh(), s.topology(), s.face_normals(), options, &s.clusters());
  Array<glm::vec3> bent = devil.positions;
  const BoundingBox box = bounding_box(devil);
  for (glm::vec3& p : bent)
    p.y += 0.15f * box.diagonal() * std::sin(4.f * (p.x - box.min.x) / box.diagonal());
  s.set_positions(std::move(bent));
  SilhouetteExtractor reused(s.mesh(), s.topology(), s.face_normals(), options, &s.clusters(),
                             rest.layout());
  SilhouetteExtractor fresh(s.mesh(), s.topology(), s.face_normals(), options, &s.clusters());
  EXPECT_EQ(reused.layout(), rest.layout());
  EXPECT_NE(fresh.layout(), rest.layout());
  for (const Viewer& v : {Viewer::orthographic(glm::normalize(glm::vec3(0.3f, 0.2f, 1.f))),
                          Viewer::perspective(0.5f * (box.min + box.max)
                                              + box.diagonal() * glm::vec3(1.f, 0.5f, 1.5f))}) {
    const Array<glm::uvec2> expected = fresh.extract(v);
    EXPECT_GT(expected.size(), 100u);
    EXPECT_EQ(reused.extract(v), expected);
  }
  SilhouetteOptions no_borders = options;
  no_borders.border_edges = false;
  SilhouetteExtractor other(s.mesh(), s.topology(), s.face_normals(), no_borders, &s.clusters(),
                            rest.layout());
  SilhouetteExtractor other_fresh(s.mesh(), s.topology(), s.face_normals(), no_borders,
                                  &s.clusters());
  EXPECT_EQ(other.layout(), rest.layout());
  const Viewer front = Viewer::orthographic({0.f, 0.f, 1.f});
  const std::size_t without = other.extract(front).size();
  EXPECT_EQ(without, other_fresh.extract(front).size());
  EXPECT_EQ(reused.extract(front).size(), without + s.topology().boundary_edges);
  const SilhouetteExtractor unclustered(s.mesh(), s.topology(), s.face_normals(), options, nullptr,
                                        rest.layout());
  EXPECT_NE(unclustered.layout(), rest.layout()) << "nor one in cluster order the mesh's";
}

// Glint's edges in the clusters' numbering, mapped back to the mesh's and sorted.
std::set<std::pair<Index, Index>> mesh_edges(SilhouetteExtractor& e, const Viewer& v) {
  const Array<Index>& to_mesh = *e.mesh_vertices();
  std::set<std::pair<Index, Index>> out;
  for (const glm::uvec2& edge : e.extract(v)) {
    const Index a = to_mesh[edge.x], b = to_mesh[edge.y];
    out.emplace(std::min(a, b), std::max(a, b));
  }
  return out;
}

// Studio's posing thread poses a surface of its own and the drawn surface adopts each pose with
// that surface's clusters. Every surface of a mesh orders its clusters on the rest pose,
// whatever pose it met first, so an adopted pose keeps the drawn surface's order and its edges'
// layout. Clusters of another order (found on another pose) get a layout of their own, and the
// edges found are VTK's on the posed mesh either way.
TEST(Silhouettes, ALayoutFitsOnlyClustersOfItsOwnOrder) {
  const TriangleMesh devil = load_mesh(model_path("cgal/mannequin-devil.off")).mesh;
  Surface view(devil);
  const SilhouetteExtractor rest(view.mesh(), view.topology(), view.face_normals(), {},
                                 &view.clusters());
  const Array<Index> rest_order = view.clusters().faces;

  Array<glm::vec3> bent = devil.positions;
  const BoundingBox box = bounding_box(devil);
  for (glm::vec3& p : bent)
    p.y += 0.3f * box.diagonal() * std::sin(6.f * (p.x - box.min.x) / box.diagonal());
  TriangleMesh posed = devil;
  posed.positions = bent;
  const auto pd = to_polydata(posed);
  const std::array<Viewer, 2> viewers = {
      Viewer::orthographic(glm::normalize(glm::vec3(0.3f, 0.2f, 1.f))),
      Viewer::perspective(0.5f * (box.min + box.max)
                          + box.diagonal() * glm::vec3(1.f, 0.5f, 1.5f))};

  Surface posing(devil);
  posing.set_positions(Array<glm::vec3>(bent));  // its first clusters are made on this pose
  view.adopt_pose(posing.copy_pose({}));
  EXPECT_EQ(view.clusters().faces, rest_order);
  SilhouetteExtractor adopted(view.mesh(), view.topology(), view.face_normals(), {},
                              &view.clusters(), rest.layout());
  EXPECT_EQ(adopted.layout(), rest.layout());
  for (const Viewer& v : viewers) {
    const auto theirs = vtk_silhouette(pd, v);
    EXPECT_GT(theirs.size(), 100u);
    EXPECT_EQ(mesh_edges(adopted, v), theirs);
  }

  // Clusters ordered on the bent pose itself are another order: the rest layout does not fit.
  const Surface bent_surface(posed);
  const TriangleMesh& bent_mesh = bent_surface.mesh();
  const FaceClusters other =
      build_face_clusters(bent_mesh, bent_surface.face_normals(), bent_surface.vertex_normals());
  ASSERT_NE(other.faces, rest_order) << "the test needs clusters of another order";
  EXPECT_NE(other.order, view.clusters().order);
  SilhouetteExtractor foreign(bent_mesh, bent_surface.topology(), bent_surface.face_normals(), {},
                              &other, rest.layout());
  EXPECT_NE(foreign.layout(), rest.layout());
  for (const Viewer& v : viewers)
    EXPECT_EQ(mesh_edges(foreign, v), vtk_silhouette(pd, v));
  // The same order made again is known by its fingerprint.
  const FaceClusters again =
      build_face_clusters(bent_mesh, bent_surface.face_normals(), bent_surface.vertex_normals());
  EXPECT_EQ(again.order, other.order);
  SilhouetteExtractor same(bent_mesh, bent_surface.topology(), bent_surface.face_normals(), {},
                           &again, foreign.layout());
  EXPECT_EQ(same.layout(), foreign.layout());
}

TEST(Silhouettes, BordersAndCreasesAreAdded) {
  const Surface s(load_mesh(model_path("cgal/mannequin-devil.off")).mesh);
  SilhouetteOptions borders;
  borders.border_edges = true;
  SilhouetteExtractor plain(s.mesh(), s.topology(), s.face_normals());
  SilhouetteExtractor with_borders(s.mesh(), s.topology(), s.face_normals(), borders);
  SilhouetteExtractor clustered_borders(s.mesh(), s.topology(), s.face_normals(), borders,
                                        &s.clusters());
  const Viewer v = Viewer::orthographic({0, 0, 1});
  const std::size_t n = plain.extract(v).size();
  EXPECT_EQ(with_borders.extract(v).size(), n + s.topology().boundary_edges);
  EXPECT_EQ(clustered_borders.extract(v).size(), n + s.topology().boundary_edges);
  // A cube's twelve edges are all creases above 60°.
  const Surface cube(load_mesh(model_path("cgal/cube.off")).mesh);
  SilhouetteOptions creases;
  creases.crease_angle_degrees = 60.f;
  SilhouetteExtractor sharp(cube.mesh(), cube.topology(), cube.face_normals(), creases);
  std::set<std::pair<Index, Index>> edges;
  for (const glm::uvec2& e :
       sharp.extract(Viewer::orthographic(glm::normalize(glm::vec3(1, 2, 3)))))
    edges.emplace(e.x, e.y);
  EXPECT_EQ(edges.size(), 12u);
  SilhouetteExtractor clustered(cube.mesh(), cube.topology(), cube.face_normals(), creases,
                                &cube.clusters());
  std::set<std::pair<Index, Index>> in_cluster_order;
  for (const glm::uvec2& e :
       clustered.extract(Viewer::orthographic(glm::normalize(glm::vec3(1, 2, 3))))) {
    const Index a = (*clustered.mesh_vertices())[e.x], b = (*clustered.mesh_vertices())[e.y];
    in_cluster_order.emplace(std::min(a, b), std::max(a, b));
  }
  EXPECT_EQ(in_cluster_order, edges);
}

std::filesystem::path write_bytes(const std::string& name, const std::string& bytes) {
  const auto p = std::filesystem::temp_directory_path() / ("glint-png-" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string reason_reading(const std::filesystem::path& p) {
  try {
    read_png(p);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    return e.detail();
  }
  ADD_FAILURE() << p << " was read although it is broken";
  return {};
}

TEST(Png, RoundTripKeepsEveryPixel) {
  Image image = make_image(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = std::uint8_t(x * 30), p[1] = std::uint8_t(y * 50), p[2] = std::uint8_t(x * y),
      p[3] = std::uint8_t(255 - x);
    }
  const auto file = std::filesystem::temp_directory_path() / "glint-roundtrip.png";
  write_png(image, file);
  const Image back = read_png(file);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, image.rgba);  // including which row is on top
  std::filesystem::remove(file);
}

// Fast encoding (batch frames) is lossless too, and the same bytes every time.
TEST(Png, FastEncodingKeepsEveryPixel) {
  Image image = make_image(300, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = std::uint8_t(x), p[1] = std::uint8_t(y), p[2] = std::uint8_t((x * y) >> 4),
      p[3] = std::uint8_t(x ^ y);
    }
  const std::string fast = encode_png(image, "fast.png", PngEffort::Fast);
  const std::string small = encode_png(image, "small.png");
  EXPECT_EQ(decode_png(fast, "fast.png").rgba, image.rgba);
  EXPECT_EQ(decode_png(small, "small.png").rgba, image.rgba);
  EXPECT_EQ(encode_png(image, "fast.png", PngEffort::Fast), fast);
  EXPECT_NE(fast, small);  // another encoding, not the default one by another name
}

TEST(Png, BadFilesGiveReasons) {
  EXPECT_EQ(reason_reading("/nonexistent/texture.png"), "no such file");
  EXPECT_EQ(reason_reading(write_bytes("empty.png", "")), "file is empty");
  EXPECT_EQ(reason_reading(write_bytes("text.png", "this is not a picture at all, clearly")),
            "header: not a PNG file (wrong signature)");
  EXPECT_EQ(reason_reading(write_bytes("short.png", std::string("\x89PNG\r\n\x1a\n", 8))),
            "header: truncated PNG: no image header");
  // A valid header claiming a 100000-pixel-wide image.
  std::string huge("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\x86\xa0\0\0\0\x10\x08\x06\0\0\0\0\0\0\0",
                   33);
  EXPECT_NE(reason_reading(write_bytes("huge.png", huge)).find("image is 100000 × 16 pixels"),
            std::string::npos);
  // A real PNG cut in half.
  const auto good = std::filesystem::temp_directory_path() / "glint-good.png";
  write_png(make_builtin_texture("star", 64), good);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  EXPECT_NE(reason_reading(write_bytes("cut.png", bytes.substr(0, bytes.size() / 2)))
                .find("truncated PNG: chunk 'IDAT' claims"),
            std::string::npos);
  // Found by tests/fuzz: a 41-byte file whose text chunk claims 2 GB made libpng
  // allocate it.
  EXPECT_NE(reason_reading(std::filesystem::path(GLINT_TEST_DATA_DIR)
                           / "repro/fuzz_png_text_chunk_claims_2gb.png")
                .find("byte 33: truncated PNG: chunk 'zTXt' claims 2097152059 bytes"),
            std::string::npos);
}

// A highlight texture without an alpha channel takes its coverage from its luminance; one with
// alpha keeps it. The seed PNGs of tests/fuzz hold (37x + 11y + 53c) mod 256 in channel c.
TEST(Png, TexturesWithoutAlphaTakeCoverageFromLuminance) {
  const std::filesystem::path seeds =
      std::filesystem::path(GLINT_TEST_DATA_DIR) / "../fuzz/corpus/png";
  bool has_alpha = true;
  const Image grey_opaque = read_png(seeds / "grey_2x2.png", &has_alpha);
  EXPECT_FALSE(has_alpha);
  EXPECT_EQ(grey_opaque.pixel(1, 1)[3], 255);
  const Image grey = read_highlight_texture(seeds / "grey_2x2.png");
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      EXPECT_EQ(grey.pixel(x, y)[3], (37 * x + 11 * y) % 256);
  const Image rgb = read_highlight_texture(seeds / "rgb_3x5.png");
  const std::uint8_t* p = rgb.pixel(2, 4);  // r = 118, g = 171, b = 224
  EXPECT_EQ(p[0], 118);
  EXPECT_NEAR(p[3], 0.2126 * 118 + 0.7152 * 171 + 0.0722 * 224, 0.5);
  const Image rgba = read_highlight_texture(seeds / "rgba_4x3.png");
  EXPECT_EQ(rgba.pixel(1, 2)[3], (37 * 1 + 11 * 2 + 53 * 3) % 256);  // its own alpha
}

// Text chunks are dropped before libpng reads the file; the pixels are the same.
TEST(Png, TextChunksDoNotChangeThePixels) {
  const Image star = make_builtin_texture("star", 32);
  const auto file = std::filesystem::temp_directory_path() / "glint-text-chunks.png";
  write_png(star, file);
  std::ifstream in(file, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), {}};
  // A tEXt chunk after IHDR (8 + 25 bytes); its CRC is not checked once it is dropped.
  const std::string text = std::string("\0\0\0\x0btEXtComment\0Hi", 19) + std::string(4, '\0');
  bytes.insert(33, text);
  const Image back = decode_png(bytes, "with-text.png");
  EXPECT_EQ(back.rgba, star.rgba);
  std::filesystem::remove(file);
}

// The renderer's copy of a large texture: the smallest whole factor that fits, box averages
// with colour weighted by alpha, partial boxes at the right and bottom edges.
TEST(ReducedCopy, AveragesBoxesOfTheSmallestFactorThatFits) {
  Image image = make_image(4100, 7, 0, 0, 0, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = std::uint8_t(x % 3 == 0 ? 255 : 0);  // one red pixel in each box of three
      p[1] = std::uint8_t(30 * y);
      p[2] = 90;
      p[3] = 255;
    }
  const Image small = reduced_copy(image, 2048);
  // ⌈4100 / 2048⌉ = 3: 1367 × 3 pixels, the last column from 2 source columns, the last row
  // from 1 source row.
  ASSERT_EQ(small.width, 1367);
  ASSERT_EQ(small.height, 3);
  EXPECT_EQ(small.pixel(0, 0)[0], 85);  // 255 / 3
  EXPECT_EQ(small.pixel(0, 0)[1], 30);  // rows 0, 1, 2: (0 + 30 + 60) / 3
  EXPECT_EQ(small.pixel(0, 0)[2], 90);
  EXPECT_EQ(small.pixel(0, 0)[3], 255);
  EXPECT_EQ(small.pixel(1366, 0)[0], 128);  // columns 4098 (red) and 4099: 255 / 2, rounded
  EXPECT_EQ(small.pixel(5, 2)[1], 180);     // the last row alone: row 6
  // Already small enough: the same image.
  const Image same = reduced_copy(small, 2048);
  EXPECT_EQ(same.width, small.width);
  EXPECT_EQ(same.rgba, small.rgba);
}

TEST(ReducedCopy, TransparentPixelsLendNoColour) {
  Image image = make_image(4, 2, 0, 0, 0, 0);  // transparent black
  for (int y = 0; y < 2; ++y) {
    std::uint8_t* p = image.pixel(0, y);
    p[0] = p[1] = p[2] = p[3] = 255;  // opaque white in the first column
  }
  const Image small = reduced_copy(image, 2);  // factor 2: 2 × 1
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  const std::uint8_t* p = small.pixel(0, 0);
  EXPECT_EQ(p[0], 255);  // white at half coverage, not grey
  EXPECT_EQ(p[3], 128);
  EXPECT_EQ(small.pixel(1, 0)[3], 0);
}

TEST(BuiltinTextures, EveryShapeIsCrispAndCentred) {
  ASSERT_EQ(builtin_texture_names().size(), 11u);
  for (const std::string& name : builtin_texture_names()) {
    SCOPED_TRACE(name);
    const Image t = make_builtin_texture(name, 128);
    double covered = 0, partial = 0, mx = 0, my = 0;
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) {
        const int a = t.pixel(x, y)[3];
        covered += a / 255.0;
        partial += a > 10 && a < 245;
        mx += (x + 0.5 - 64) * a / 255.0;
        my += (y + 0.5 - 64) * a / 255.0;
        EXPECT_EQ(t.pixel(x, y)[0], 255);  // white; the colour comes from the layer
      }
    EXPECT_GT(covered, 0.02 * 128 * 128);
    EXPECT_LT(covered, 0.8 * 128 * 128);
    if (name != "soft-disc") {
      EXPECT_LT(partial, 0.06 * 128 * 128) << "edges are one pixel wide";
    }
    if (name != "crescent") {  // symmetric shapes: the alpha's centre of mass is the middle
      EXPECT_NEAR(mx / covered, 0.0, 0.5);
      EXPECT_NEAR(my / covered, 0.0, 1.5);
    }
  }
  // The disc covers π·0.8²/4 of the square.
  const Image disc = make_builtin_texture("disc", 256);
  double area = 0;
  for (std::size_t i = 3; i < disc.rgba.size(); i += 4)
    area += disc.rgba[i] / 255.0;
  EXPECT_NEAR(area / (256.0 * 256.0), std::numbers::pi * 0.64 / 4, 0.002);
  EXPECT_THROW(make_builtin_texture("comet"), std::invalid_argument);
}

}  // namespace
}  // namespace glint::test
