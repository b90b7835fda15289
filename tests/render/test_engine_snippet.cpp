// The engine snippet (resources/shaders/engine_projected_highlight.glsl) proven against Glint: a
// minimal VTK program that knows nothing of Glint's renderer — the model's triangles and normals,
// the snippet, the built-in star texture and one frame's baked values from `glint keys export` —
// draws a highlight whose coverage matches `glint render --sidecar` of the same frame.

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkTexture.h>
#include <vtkUniforms.h>

#include "glint/io/sidecar.hpp"
#include "glint/mesh/surface.hpp"
#include "glint/render/camera_navigation.hpp"
#include "glint/render/highlight_textures.hpp"
#include "glint/render/image.hpp"
#include "glint/render/offscreen_window.hpp"

#include "image_compare.hpp"
#include "models.hpp"

namespace glint::test {
namespace {

int run(const std::string& arguments) {
  const std::string command = std::string(GLINT_CLI) + " " + arguments + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

float f(const nlohmann::json& j) {
  return j.get<float>();
}

// Renders the white coverage mask of one baked projected highlight, as an engine would.
Image engine_mask(const Surface& surface, const nlohmann::json& sample, const CameraState& camera,
                  int width, int height) {
  const TriangleMesh& mesh = surface.mesh();
  const Array<glm::vec3>& normals = surface.vertex_normals();
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normal_array;
  normal_array->SetNumberOfComponents(3);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    points->InsertNextPoint(mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z);
    normal_array->InsertNextTuple3(normals[v].x, normals[v].y, normals[v].z);
  }
  vtkNew<vtkCellArray> triangles;
  for (const glm::uvec3& t : mesh.triangles) {
    const vtkIdType ids[3] = {vtkIdType(t.x), vtkIdType(t.y), vtkIdType(t.z)};
    triangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> polydata;
  polydata->SetPoints(points);
  polydata->SetPolys(triangles);
  polydata->GetPointData()->SetNormals(normal_array);

  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(polydata);
  mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkShaderProperty* sp = actor->GetShaderProperty();
  sp->AddVertexShaderReplacement(
      "//VTK::Normal::Dec", true,
      "//VTK::Normal::Dec\nout vec3 enginePosition;\nout vec3 engineNormal;\n", false);
  sp->AddVertexShaderReplacement("//VTK::Normal::Impl", true,
                                 "//VTK::Normal::Impl\n  enginePosition = vertexMC.xyz;\n"
                                 "  engineNormal = normalMC;\n",
                                 false);
  sp->AddFragmentShaderReplacement(
      "//VTK::ValuePass::Dec", true,
      "//VTK::ValuePass::Dec\nin vec3 enginePosition;\nin vec3 engineNormal;\n"
          + text_of(GLINT_ENGINE_SNIPPET),
      false);
  sp->AddFragmentShaderReplacement(
      "//VTK::Light::Impl", true,
      "  vec3 h = glint_projected_highlight(enginePosition, normalize(engineNormal), center, "
      "right, up, look, size, depthRange);\n"
      "  float a = h.z * texture(highlight, clamp(h.xy, 0.0, 1.0)).a;\n"
      "  gl_FragData[0] = vec4(vec3(a > 0.5 ? 1.0 : 0.0), 1.0);\n",
      false);
  vtkUniforms* u = sp->GetFragmentCustomUniforms();
  const auto set3 = [&](const char* name, const nlohmann::json& v) {
    const float x[3] = {f(v[0]), f(v[1]), f(v[2])};
    u->SetUniform3f(name, x);
  };
  set3("center", sample["center"]);
  set3("right", sample["right"]);
  set3("up", sample["up"]);
  set3("look", sample["look"]);
  const float size[2] = {f(sample["size"][0]), f(sample["size"][1])};
  u->SetUniform2f("size", size);
  u->SetUniformf("depthRange", f(sample["depth_range"]));

  // The texture, bottom row first (v = 0 at the picture's bottom).
  const Image star = make_builtin_texture("star");
  vtkNew<vtkImageData> data;
  data->SetDimensions(star.width, star.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < star.height; ++y)
    std::memcpy(out + std::size_t(star.height - 1 - y) * star.width * 4, star.pixel(0, y),
                std::size_t(star.width) * 4);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(data);
  texture->SetInterpolate(true);
  texture->SetWrap(vtkTexture::ClampToEdge);
  texture->SetColorModeToDirectScalars();
  actor->GetProperty()->SetTexture("highlight", texture);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  OffscreenWindow window(width, height, "engine snippet test");
  window.add_renderer(renderer);
  apply_camera_state(renderer->GetActiveCamera(), camera);
  renderer->ResetCameraClippingRange();
  return window.render();
}

double iou(const Image& a, const Image& b, std::size_t& white) {
  std::size_t both = 0, either = 0;
  white = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool p = a.pixel(x, y)[0] > 127, q = b.pixel(x, y)[0] > 127;
      both += p && q;
      either += p || q;
      white += q;
    }
  return either ? double(both) / double(either) : 0.0;
}

// docs/engine-snippet.md shows the snippet the test runs, not an older copy.
TEST(EngineSnippet, TheGuideShowsTheTestedFunction) {
  const std::string guide = text_of(GLINT_ENGINE_GUIDE);
  const std::size_t start = guide.find("```glsl\n");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = guide.find("```", start + 8);
  EXPECT_EQ(guide.substr(start + 8, end - start - 8), text_of(GLINT_ENGINE_SNIPPET));
}

TEST(EngineSnippet, DrawsTheBakedHighlightAsGlintRenderDoes) {
  const std::filesystem::path dir =
      test_output_path("engine-snippet-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(model_path("cgal/bear.off"), dir / "bear.off",
                             std::filesystem::copy_options::overwrite_existing);
  // The example shot with its star alone (the halfway-vector layer has no projector to bake).
  HighlightDocument shot =
      load_sidecar(std::filesystem::path(GLINT_EXAMPLES_DIR) / "bear-turntable.glint.json");
  shot.layers.resize(1);
  const std::filesystem::path sidecar = dir / "shot.glint.json";
  save_sidecar(shot, sidecar);
  const int width = 480, height = 360;
  for (int frame : {30, 60}) {
    SCOPED_TRACE(frame);
    const std::string track = (dir / "track.json").string();
    const std::string mask = (dir / ("glint-mask-" + std::to_string(frame) + ".png")).string();
    ASSERT_EQ(run("keys export '" + sidecar.string() + "' --frames " + std::to_string(frame)
                  + " --format json --out '" + track + "'"),
              0);
    ASSERT_EQ(run("render --sidecar '" + sidecar.string() + "' --frame " + std::to_string(frame)
                  + " --size " + std::to_string(width) + "," + std::to_string(height) + " --out '"
                  + (dir / "frame.png").string() + "' --mask-out '" + mask + "'"),
              0);
    std::ifstream in(track);
    const auto baked = nlohmann::json::parse(in);
    const auto& sample = baked["samples"][0]["layers"][0];
    ASSERT_TRUE(sample["found"].get<bool>());
    const Surface surface(load_mesh(dir / "bear.off").mesh);
    const Image engine = engine_mask(surface, sample, shot.camera, width, height);
    write_png(engine, dir / ("engine-mask-" + std::to_string(frame) + ".png"));
    std::size_t white = 0;
    const double overlap = iou(read_png(mask), engine, white);
    std::printf("frame %d: engine %zu px, IoU with glint render %.4f\n", frame, white, overlap);
    EXPECT_GT(white, 200u) << "the star covers a visible area";
    EXPECT_GE(overlap, 0.98) << "masks in " << dir;
  }
}

}  // namespace
}  // namespace glint::test
