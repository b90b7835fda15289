#include "glint/render/toon_renderer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <malloc.h>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkTexture.h>
#include <vtkUniforms.h>

#include "glint/highlights/direction_field.hpp"
#include "glint/highlights/silhouette_chains.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/mesh/parallel.hpp"
#include "glint/mesh/vertex_numbering.hpp"
#include "glint/render/highlight_textures.hpp"

#include "polydata.hpp"

namespace glint {

namespace shaders {
extern const char* const toon_vertex_dec;
extern const char* const toon_vertex_impl;
extern const char* const toon_fragment_dec;
extern const char* const toon_fragment_impl;
extern const char* const silhouette_line_geometry;
extern const char* const silhouette_line_fragment_dec;
extern const char* const silhouette_line_fragment_impl;
}  // namespace shaders

namespace {

vtkSmartPointer<vtkImageData> image_data(const Image& image) {
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)  // texture row 0 (v = 0) is the picture's bottom
    std::memcpy(out + std::size_t(image.height - 1 - y) * image.width * 4, image.pixel(0, y),
                std::size_t(image.width) * 4);
  return data;
}

vtkSmartPointer<vtkTexture> make_texture(bool interpolate, bool transparent_border = false) {
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInterpolate(interpolate);
  if (transparent_border) {
    texture->SetWrap(vtkTexture::ClampToBorder);
    texture->SetBorderColor(0.f, 0.f, 0.f, 0.f);
  } else {
    texture->SetWrap(vtkTexture::ClampToEdge);
  }
  texture->MipmapOff();
  texture->SetColorModeToDirectScalars();
  return texture;
}

// What a projected layer shows when it has no texture of its own.
const Image& default_disc() {
  static const Image disc = make_builtin_texture("disc");
  return disc;
}

// World to the renderer's pixels, as silhouette chains are simplified in.
ScreenMapping screen_mapping(vtkRenderer* renderer) {
  vtkCamera* camera = renderer->GetActiveCamera();
  const int* size = renderer->GetSize();
  const double height = std::max(1, size[1]), width = std::max(1, size[0]);
  ScreenMapping m;
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m.world_to_eye[c][r] = view->GetElement(r, c);
  m.perspective = !camera->GetParallelProjection();
  if (m.perspective) {
    const double half_angle = 0.5 * camera->GetViewAngle() * 3.14159265358979323846 / 180.0;
    const double across = camera->GetUseHorizontalViewAngle() ? width : height;
    m.pixels_per_unit = 0.5 * across / std::tan(half_angle);
  } else {
    m.pixels_per_unit = 0.5 * height / std::max(camera->GetParallelScale(), 1e-300);
  }
  return m;
}

// The viewer a VTK camera defines: the eye for perspective, the direction towards it for
// parallel projection.
Viewer viewer_of(vtkCamera* camera) {
  double p[3], f[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  if (camera->GetParallelProjection())
    return Viewer::orthographic(
        glm::vec3(float(p[0] - f[0]), float(p[1] - f[1]), float(p[2] - f[2])));
  return Viewer::perspective(glm::vec3(float(p[0]), float(p[1]), float(p[2])));
}

}  // namespace

struct ToonRenderer::State {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkActor> surface_actor;
  vtkNew<vtkOpenGLPolyDataMapper> surface_mapper;
  vtkSmartPointer<vtkPolyData> polydata;
  vtkNew<vtkActor> lines_actor;
  // Drawn as capsules (silhouette_line_geometry.glsl): GL wide lines are rectangles, and where
  // two meet at an angle their outer corners leave a notch (a background speck at 4K).
  vtkNew<vtkOpenGLPolyDataMapper> lines_mapper;
  vtkNew<vtkPolyData> lines;
  vtkSmartPointer<vtkTexture> ramp_texture = make_texture(false);
  std::array<vtkSmartPointer<vtkTexture>, kMaxRenderLayers> layer_textures;
  std::array<const Image*, kMaxRenderLayers> uploaded{};
  std::array<std::uint64_t, kMaxRenderLayers> uploaded_version{};
  vtkNew<vtkCallbackCommand> before_render;

  const Surface* surface = nullptr;
  // Render origin: the mesh's bounding-box centre. The polydata holds positions relative to it
  // and both actors translate by it, so the shaders' vertexMC is "model position − origin" and
  // every position uniform is given in that frame (to_render_frame()). VTK's own vertex-buffer
  // shift/scale is off: left on, it silently rescales vertexMC for models far from the origin
  // or outside about 0.1–1000 units, and the projector uniforms missed the surface.
  glm::dvec3 origin{0.0};
  double size = 0;            // the surface's diagonal when it was set
  std::uint64_t pose_id = 0;  // the surface's pose uploaded
  // Smoothed principal directions, which only halfway-vector layers read: made for a pose when
  // such a layer is drawn on it (at a million triangles they cost a quarter of a second).
  Array<glm::vec3> directions;
  static constexpr std::uint64_t kNoPose = ~std::uint64_t{0};
  std::uint64_t directions_pose = kNoPose;  // the pose `directions` belong to
  CurvatureOptions curvature_options;       // of the field given with the surface
  int direction_smoothing = ToonRenderer::kDefaultDirectionSmoothing;
  std::unique_ptr<SilhouetteExtractor> silhouettes;
  std::shared_ptr<const SilhouetteExtractor::Layout> silhouette_layout;  // of `surface`
  SilhouetteStyle style;
  bool silhouettes_dirty = true;
  // The extractor's edges, for chain_key.viewer (unless dirty).
  const Array<glm::uvec2>* silhouette_edges = nullptr;
  std::size_t silhouette_count = 0;
  // What the drawn segments depend on beyond the viewer: the view direction (perspective) and
  // the size of a pixel. Panning and rolling move the picture rigidly and keep them; a style
  // change marks the silhouettes dirty.
  struct ChainKey {
    Viewer viewer;
    glm::dvec3 direction{0.0};
    double pixels_per_unit = 0;
    bool operator==(const ChainKey&) const = default;
  };
  ChainKey chain_key;
  SilhouetteChains chains;
  std::size_t segment_count = 0;
  VertexNumbering line_points;  // the lines' own points: the mesh vertices the segments use

  // What one frame's silhouettes are found for, read from the camera on the UI thread.
  struct SilhouetteRequest {
    ChainKey key;
    ScreenMapping mapping;
    double simplify_px = 0;
    const float* mesh_points = nullptr;  // the polydata's, relative to the render origin
  };
  // The lines' points and segments, made off the UI thread and handed to `lines` on it.
  struct SilhouetteLines {
    vtkSmartPointer<vtkPoints> points;
    vtkSmartPointer<vtkCellArray> cells;
    std::size_t segments = 0;
  };
  SilhouetteRequest silhouette_request();
  bool silhouettes_visible() const { return style.enabled && !mask && silhouettes; }
  // Whether the lines drawn last answer the request (a pan or a roll keeps them).
  bool silhouettes_answer(const SilhouetteRequest& r) const {
    return !silhouettes_dirty && r.key == chain_key && r.simplify_px == style.simplify_px;
  }
  // Extraction and chains for the request: touches only the extractor, the chains and the
  // bookkeeping above, so that it may run beside the highlight search (prefetch_silhouettes).
  SilhouetteLines find_silhouettes(const SilhouetteRequest& r);  // timed
  SilhouetteLines find_silhouette_lines(const SilhouetteRequest& r);
  SilhouetteLines make_lines(const Array<glm::uvec2>& edges, const float* mesh_points);
  // Silhouettes being found on a worker for `prefetched_for`; the render waits for them.
  std::future<SilhouetteLines> prefetched;
  SilhouetteRequest prefetched_for;
  // The worker, once done, lends itself to the caller's loops until released (join_prefetched).
  std::unique_ptr<ThreadLoan> loan;
  SilhouetteLines join_prefetched() {
    loan->release();
    return prefetched.get();
  }
  void wait_prefetched() const {
    if (!prefetched.valid()) return;
    loan->release();
    prefetched.wait();
  }
  ToonRenderer::SilhouetteTiming silhouette_timing;  // written by whoever finds them
  // Waits for a worker still running and drops what it found (the surface, its pose or the
  // style is about to change).
  void discard_prefetched() {
    if (prefetched.valid()) join_prefetched();
    prefetched = {};
    silhouettes_dirty = true;
  }

  Light light = Light::directional({0.4f, 0.6f, 1.f});
  glm::vec3 base_color{0.93f, 0.78f, 0.66f};
  float shadow_band_end = 0.f;  // of the ramp: projected highlights only above it
  glm::vec3 background{0.17f, 0.18f, 0.21f};
  std::vector<RenderLayer> layers;
  bool mask = false;
  TangentSource tangent_source = TangentSource::PrincipalDirections;
  bool fixed_reference = false;
  glm::vec3 reference{1.f, 0.f, 0.f};

  bool draws_halfway_layers() const {
    for (const RenderLayer& l : layers)
      if (l.method != HighlightMethod::ProjectedTexture) return true;
    return false;
  }
  // The direction field of the current pose (`curvature` its field, or the surface's).
  void refresh_directions(const CurvatureField* curvature = nullptr) {
    if (!surface || tangent_source != TangentSource::PrincipalDirections
        || directions_pose == surface->pose_id())
      return;
    const CurvatureField& field = curvature ? *curvature : surface->curvature(curvature_options);
    field.complete();
    directions = smooth_directions(surface->topology(), weighted_principal_directions(field, size),
                                   surface->vertex_normals(), direction_smoothing);
    detail::set_tangent_arrays(polydata, directions);
    map_tangent_attributes();
    directions_pose = surface->pose_id();
  }

  // Which faces each slot's halfway-vector layer may light: one texel per face (RGBA: a channel
  // per slot), read in the fragment shader at gl_PrimitiveID.
  vtkSmartPointer<vtkTexture> region_texture;
  std::array<LayerRegion, kMaxRenderLayers> uploaded_regions{};
  bool regions_uploaded = false;
  bool any_region = false;
  void upload_regions();
  // The silhouette extractor of the surface in its current pose, with the style's options.
  void make_silhouettes() {
    discard_prefetched();
    SilhouetteOptions options;
    options.border_edges = style.border_edges;
    options.crease_angle_degrees = style.crease_angle_degrees;
    // In the face clusters' order (the search builds them anyway): a large mesh's vertices may
    // lie scattered in memory, the clusters' copies of the pose do not. A new pose or style of
    // the same surface keeps the edges' layout (silhouette_layout).
    silhouettes = std::make_unique<SilhouetteExtractor>(surface->mesh(), surface->topology(),
                                                        surface->face_normals(), options,
                                                        &surface->clusters(), silhouette_layout);
    silhouette_layout = silhouettes->layout();
    silhouette_edges = nullptr;  // the old extractor's
    silhouettes_dirty = true;
  }

  std::array<int, kMaxRenderLayers> installed_methods{};
  std::array<int, kMaxRenderLayers> installed_blends{};
  bool installed_regions = false;
  bool shaders_installed = false;
  std::array<int, kMaxRenderLayers> layer_methods() const;
  std::array<int, kMaxRenderLayers> layer_blends() const;
  void install_shaders();
  void map_tangent_attributes();
  void upload_layer_textures();
  void update_silhouettes();
  void update_uniforms();
  void update_culling();
  // Closed, manifold and oriented outward: from outside, every line of sight meets a front face
  // before any back face.
  bool closed = false;
  bool culling_allowed = true;
  glm::vec3 to_render_frame(const glm::dvec3& world) const { return glm::vec3(world - origin); }
};

// Each layer slot's method is compiled in (GLINT_METHOD_k): a variant carries only the code its
// layers use, since a shader running every method for every slot costs several times a plain
// one in Mesa's llvmpipe. Changing methods rebuilds the shader; everything else is uniforms.
std::array<int, kMaxRenderLayers> ToonRenderer::State::layer_methods() const {
  std::array<int, kMaxRenderLayers> methods{};
  for (std::size_t i = 0; i < layers.size() && i < methods.size(); ++i)
    methods[i] = layers[i].method == HighlightMethod::ProjectedTexture ? 1 : 2;
  return methods;
}

// The blend mode of each slot, compiled in like the method: llvmpipe would otherwise evaluate
// all three blends for every layer at every fragment.
std::array<int, kMaxRenderLayers> ToonRenderer::State::layer_blends() const {
  std::array<int, kMaxRenderLayers> blends{};
  for (std::size_t i = 0; i < layers.size() && i < blends.size(); ++i)
    blends[i] = int(layers[i].blend);
  return blends;
}

void ToonRenderer::State::install_shaders() {
  const std::array<int, kMaxRenderLayers> methods = layer_methods();
  const std::array<int, kMaxRenderLayers> blends = layer_blends();
  if (shaders_installed && methods == installed_methods && blends == installed_blends
      && installed_regions == any_region)
    return;
  std::string defines;
  bool halfway = false;
  for (int k = 0; k < kMaxRenderLayers; ++k) {
    defines += "#define GLINT_METHOD_" + std::to_string(k) + " "
               + std::to_string(methods[std::size_t(k)]) + "\n";
    defines += "#define GLINT_BLEND_" + std::to_string(k) + " "
               + std::to_string(blends[std::size_t(k)]) + "\n";
    halfway |= methods[std::size_t(k)] == 2;
  }
  defines += std::string("#define GLINT_HALFWAY ") + (halfway ? "1" : "0") + "\n";
  defines += std::string("#define GLINT_REGIONS ") + (halfway && any_region ? "1" : "0") + "\n";
  vtkShaderProperty* sp = surface_actor->GetShaderProperty();
  sp->ClearAllShaderReplacements();
  sp->AddVertexShaderReplacement("//VTK::Normal::Dec", true,
                                 "//VTK::Normal::Dec\n" + defines + shaders::toon_vertex_dec,
                                 false);
  sp->AddVertexShaderReplacement("//VTK::Normal::Impl", true,
                                 std::string("//VTK::Normal::Impl\n") + shaders::toon_vertex_impl,
                                 false);
  // The fragment declarations go last (before main): they use the texture samplers, which VTK
  // declares at its texture-coordinate tag.
  sp->AddFragmentShaderReplacement("//VTK::ValuePass::Dec", true,
                                   "//VTK::ValuePass::Dec\n" + defines + shaders::toon_fragment_dec,
                                   false);
  sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true, shaders::toon_fragment_impl, false);
  installed_methods = methods;
  installed_blends = blends;
  installed_regions = any_region;
  shaders_installed = true;
  map_tangent_attributes();
}

// The tangent arrays reach the shader only in variants that declare them: VTK otherwise looks
// for attributes the program lacks.
void ToonRenderer::State::map_tangent_attributes() {
  surface_mapper->RemoveAllVertexAttributeMappings();
  bool halfway = false;
  for (int m : installed_methods)
    halfway |= m == 2;
  if (!halfway || !polydata) return;
  surface_mapper->MapDataArrayToVertexAttribute("glintTensorDiagMC", detail::kTensorDiagArray,
                                                vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  surface_mapper->MapDataArrayToVertexAttribute("glintTensorOffMC", detail::kTensorOffArray,
                                                vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  surface_mapper->MapDataArrayToVertexAttribute("glintTangentMC", detail::kTangentArray,
                                                vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
}

void ToonRenderer::State::upload_layer_textures() {
  static const Image transparent = make_image(1, 1, 0, 0, 0, 0);
  for (int i = 0; i < kMaxRenderLayers; ++i) {
    const Image* wanted = &transparent;
    std::uint64_t version = 0;
    if (i < int(layers.size())
        && layers[std::size_t(i)].method == HighlightMethod::ProjectedTexture) {
      wanted = layers[std::size_t(i)].texture ? layers[std::size_t(i)].texture : &default_disc();
      version = layers[std::size_t(i)].texture_version;
    }
    if (uploaded[std::size_t(i)] == wanted && uploaded_version[std::size_t(i)] == version) continue;
    const bool large = std::max(wanted->width, wanted->height) > kMaxDisplayTextureSide;
    layer_textures[std::size_t(i)]->SetInputData(
        image_data(large ? reduced_copy(*wanted, kMaxDisplayTextureSide) : *wanted));
    uploaded[std::size_t(i)] = wanted;
    uploaded_version[std::size_t(i)] = version;
  }
}

// Texel (f mod W, f / W) holds face f; W = kRegionTextureWidth. A slot without a region (or
// whose layer is not a halfway-vector one) is 255 everywhere.
constexpr int kRegionTextureWidth = 4096;

void ToonRenderer::State::upload_regions() {
  // Called every frame (set_layers): compared in place, copied only when something changed.
  static const LayerRegion whole;
  std::array<const LayerRegion*, kMaxRenderLayers> wanted;
  wanted.fill(&whole);
  bool any = false, same = regions_uploaded;
  for (std::size_t i = 0; i < layers.size() && i < wanted.size(); ++i)
    if (layers[i].method == HighlightMethod::HalfwayVector && layers[i].region
        && layers[i].region->kind != LayerRegion::Kind::Whole) {
      wanted[i] = layers[i].region;
      any = true;
    }
  for (std::size_t i = 0; i < wanted.size() && same; ++i)
    same = *wanted[i] == uploaded_regions[i];
  any_region = any;
  if (same) return;
  const std::size_t nf = surface ? surface->mesh().face_count() : 0;
  const int width = int(std::clamp<std::size_t>(nf, 1, kRegionTextureWidth));
  const int height = int(std::max<std::size_t>(1, (nf + width - 1) / std::size_t(width)));
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(width, height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* texels = static_cast<unsigned char*>(data->GetScalarPointer());
  std::memset(texels, 255, std::size_t(width) * std::size_t(height) * 4);
  for (std::size_t k = 0; k < wanted.size() && surface; ++k) {
    const LayerRegion& region = *wanted[k];
    if (region.kind == LayerRegion::Kind::Whole) continue;
    for (std::size_t f = 0; f < nf; ++f)
      texels[f * 4 + k] = 0;
    if (region.kind == LayerRegion::Kind::Component) {
      const auto& component = surface->topology().face_component;
      for (std::size_t f = 0; f < nf; ++f)
        if (component[f] == region.component) texels[f * 4 + k] = 255;
    } else {
      for (const std::uint32_t f : region.faces)
        if (f < nf) texels[std::size_t(f) * 4 + k] = 255;
    }
  }
  region_texture->SetInputData(data);
  for (std::size_t k = 0; k < wanted.size(); ++k)
    uploaded_regions[k] = *wanted[k];
  regions_uploaded = true;
}

ToonRenderer::State::SilhouetteRequest ToonRenderer::State::silhouette_request() {
  vtkCamera* camera = renderer->GetActiveCamera();
  SilhouetteRequest r;
  r.mapping = screen_mapping(renderer);
  // Keyed on the viewer, not the camera's modification time: zooming, the clipping planes
  // and the view angle change the camera but not which edges are silhouettes.
  r.key = ChainKey{viewer_of(camera), glm::dvec3(0.0), r.mapping.pixels_per_unit};
  if (r.mapping.perspective) camera->GetDirectionOfProjection(&r.key.direction.x);
  r.simplify_px = style.simplify_px;
  r.mesh_points = static_cast<const float*>(polydata->GetPoints()->GetVoidPointer(0));
  return r;
}

ToonRenderer::State::SilhouetteLines ToonRenderer::State::find_silhouettes(
    const SilhouetteRequest& r) {
  const auto start = std::chrono::steady_clock::now();
  SilhouetteLines found = find_silhouette_lines(r);
  silhouette_timing.find_ms = ms_since(start);
  return found;
}

ToonRenderer::State::SilhouetteLines ToonRenderer::State::find_silhouette_lines(
    const SilhouetteRequest& r) {
  if (silhouettes_dirty || !(r.key.viewer == chain_key.viewer)) {
    silhouette_edges = &silhouettes->extract(r.key.viewer);
    silhouette_count = silhouette_edges->size();
  }
  silhouettes_dirty = false;
  chain_key = r.key;
  if (!(r.simplify_px > 0)) return make_lines(*silhouette_edges, r.mesh_points);
  ChainSimplification simplification;
  simplification.tolerance_px = r.simplify_px;
  return make_lines(
      chains.simplify(*silhouette_edges, silhouettes->positions(), r.mapping, simplification),
      r.mesh_points);
}

void ToonRenderer::State::update_silhouettes() {
  const bool visible = silhouettes_visible();
  lines_actor->SetVisibility(visible);
  if (!visible) {
    if (prefetched.valid()) discard_prefetched();
    return;
  }
  const SilhouetteRequest r = silhouette_request();
  std::optional<SilhouetteLines> found;
  if (prefetched.valid()) {
    const auto start = std::chrono::steady_clock::now();
    found = join_prefetched();
    silhouette_timing.wait_ms = ms_since(start);
    prefetched = {};
    // The camera moved between the prefetch and the render: find them again.
    if (!(prefetched_for.key == r.key) || prefetched_for.simplify_px != r.simplify_px)
      found.reset();
  }
  if (!found) {
    if (silhouettes_answer(r)) return;
    silhouette_timing.wait_ms = 0;
    silhouette_timing.helped_chunks = 0;
    found = find_silhouettes(r);
  }
  lines->SetPoints(found->points);
  lines->SetLines(found->cells);
  segment_count = found->segments;
}

ToonRenderer::State::SilhouetteLines ToonRenderer::State::make_lines(const Array<glm::uvec2>& edges,
                                                                     const float* mesh_points) {
  // The lines carry only the vertices they use: llvmpipe's vertex stage runs over an indexed
  // draw's whole index range, which the mesh's points would make every vertex of the mesh.
  // The edges are in the extractor's numbering; the points come from the mesh's.
  line_points.start(silhouettes->positions().size());
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(vtkIdType(edges.size() + 1));
  connectivity->SetNumberOfValues(vtkIdType(2 * edges.size()));
  for (std::size_t e = 0; e < edges.size(); ++e) {
    offsets->SetValue(vtkIdType(e), vtkIdType(2 * e));
    connectivity->SetValue(vtkIdType(2 * e), line_points(edges[e].x));
    connectivity->SetValue(vtkIdType(2 * e + 1), line_points(edges[e].y));
  }
  offsets->SetValue(vtkIdType(edges.size()), vtkIdType(2 * edges.size()));
  const std::vector<Index>& used = line_points.vertices();
  SilhouetteLines out;
  out.points = vtkSmartPointer<vtkPoints>::New();
  vtkPoints* points = out.points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(vtkIdType(used.size()));
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  const Array<Index>* to_mesh = silhouettes->mesh_vertices();
  for (std::size_t k = 0; k < used.size(); ++k) {
    const std::size_t v = to_mesh ? (*to_mesh)[used[k]] : used[k];
    std::copy_n(mesh_points + 3 * v, 3, xyz + 3 * k);
  }
  out.cells = vtkSmartPointer<vtkCellArray>::New();
  out.cells->SetData(offsets, connectivity);
  out.segments = edges.size();
  return out;
}

void ToonRenderer::State::update_culling() {
  bool cull = closed && culling_allowed && surface_actor->GetVisibility();
  if (cull) {
    // Every corner of the surface's box beyond the near plane: the eye, and every ray's start
    // on the near plane, lies outside the closed surface.
    vtkCamera* camera = renderer->GetActiveCamera();
    double bounds[6], eye[3], dop[3], range[2];
    surface_actor->GetBounds(bounds);
    camera->GetPosition(eye);
    camera->GetDirectionOfProjection(dop);
    camera->GetClippingRange(range);
    double nearest = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
      const double c[3] = {bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
                           bounds[4 + ((corner >> 2) & 1)]};
      nearest = std::min(
          nearest, (c[0] - eye[0]) * dop[0] + (c[1] - eye[1]) * dop[1] + (c[2] - eye[2]) * dop[2]);
    }
    cull = nearest > range[0];
  }
  surface_actor->GetProperty()->SetBackfaceCulling(cull);
}

void ToonRenderer::State::update_uniforms() {
  vtkUniforms* u = surface_actor->GetShaderProperty()->GetFragmentCustomUniforms();
  vtkUniforms* vu = surface_actor->GetShaderProperty()->GetVertexCustomUniforms();
  vtkCamera* camera = renderer->GetActiveCamera();
  const bool point_light = light.kind == Light::Kind::Point;
  const glm::vec3 lv = point_light ? to_render_frame(glm::dvec3(light.vector)) : light.vector;
  const bool perspective = !camera->GetParallelProjection();
  const glm::vec3 vv = perspective ? to_render_frame(glm::make_vec3(camera->GetPosition()))
                                   : viewer_of(camera).vector;
  const float light4[4] = {lv.x, lv.y, lv.z, point_light ? 1.f : 0.f};
  const float viewer4[4] = {vv.x, vv.y, vv.z, perspective ? 1.f : 0.f};
  u->SetUniform4f("glintLight", light4);
  u->SetUniform4f("glintViewer", viewer4);
  u->SetUniform3f("glintBaseColor", &base_color.x);
  u->SetUniformi("glintMaskMode", mask ? 1 : 0);
  // How many depth slopes the surface steps back for the silhouette lines (the shader's end
  // says why w + 1).
  u->SetUniformf("glintLineReach", style.enabled ? style.width + 1.f : 0.f);
  u->SetUniformi("glintTangentMode", tangent_source == TangentSource::Given ? 1 : 0);
  // The silhouette capsules are laid out in pixels of the viewport this frame draws into.
  vtkUniforms* lines_u = lines_actor->GetShaderProperty()->GetGeometryCustomUniforms();
  const int* viewport = renderer->GetSize();
  const float half_viewport[2] = {0.5f * float(std::max(1, viewport[0])),
                                  0.5f * float(std::max(1, viewport[1]))};
  lines_u->SetUniform2f("glintViewportHalf", half_viewport);
  lines_u->SetUniformf("glintLineRadius", 0.5f * style.width);
  glm::vec3 ref = reference;
  if (!fixed_reference) {
    double dop[3], up[3];
    camera->GetDirectionOfProjection(dop);
    camera->GetViewUp(up);
    ref = glm::normalize(
        glm::cross(glm::vec3(dop[0], dop[1], dop[2]), glm::vec3(up[0], up[1], up[2])));
  }
  u->SetUniform3f("glintTangentReference", &ref.x);
  u->SetUniformf("glintTangentFallback", kTangentFallbackWeight);
  u->SetUniformf("glintShadowBandEnd", shadow_band_end);

  float color[kMaxRenderLayers][4] = {}, centre[kMaxRenderLayers][4] = {},
        right[kMaxRenderLayers][4] = {}, upv[kMaxRenderLayers][4] = {},
        look[kMaxRenderLayers][4] = {}, a[kMaxRenderLayers][4] = {}, b[kMaxRenderLayers][4] = {},
        c[kMaxRenderLayers][4] = {};
  for (std::size_t i = 0; i < layers.size() && i < std::size_t(kMaxRenderLayers); ++i) {
    const RenderLayer& l = layers[i];
    const float col[4] = {l.color.x, l.color.y, l.color.z, l.intensity};
    std::copy(col, col + 4, color[i]);
    const ProjectorFrame& p = l.projector;
    const glm::vec3 pc = to_render_frame(glm::dvec3(p.center));
    const float ce[4] = {pc.x, pc.y, pc.z, p.depth_range};
    const float ri[4] = {p.right.x, p.right.y, p.right.z, 1.f / p.size.x};
    const float uu[4] = {p.up.x, p.up.y, p.up.z, 1.f / p.size.y};
    const float lo[4] = {p.look.x, p.look.y, p.look.z, 0.f};
    std::copy(ce, ce + 4, centre[i]);
    std::copy(ri, ri + 4, right[i]);
    std::copy(uu, uu + 4, upv[i]);
    std::copy(lo, lo + 4, look[i]);
    const AnjyoParams& q = l.anjyo;
    const float aa[4] = {q.translate_u, q.translate_v, q.rotation, q.square_sigma};
    const float bb[4] = {q.scale_u, q.scale_v, q.split_u, q.split_v};
    const float cc[4] = {float(std::max(1, q.square_n)), l.threshold, l.softness, 0.f};
    std::copy(aa, aa + 4, a[i]);
    std::copy(bb, bb + 4, b[i]);
    std::copy(cc, cc + 4, c[i]);
  }
  u->SetUniform4fv("glintLayerColor", kMaxRenderLayers, color);
  vu->SetUniform4fv("glintProjCenter", kMaxRenderLayers, centre);
  vu->SetUniform4fv("glintProjRight", kMaxRenderLayers, right);
  vu->SetUniform4fv("glintProjUp", kMaxRenderLayers, upv);
  vu->SetUniform4fv("glintProjLook", kMaxRenderLayers, look);
  u->SetUniform4fv("glintAnjyoA", kMaxRenderLayers, a);
  u->SetUniform4fv("glintAnjyoB", kMaxRenderLayers, b);
  u->SetUniform4fv("glintAnjyoC", kMaxRenderLayers, c);
  renderer->SetBackground(mask ? 0.0 : background.x, mask ? 0.0 : background.y,
                          mask ? 0.0 : background.z);
}

namespace {

// Mesa's llvmpipe allocates its vertex buffers afresh for every draw. With glibc's defaults a
// block that size may be mapped and unmapped each frame, or trimmed off the heap, and its first
// touch then costs page faults that doubled frame times here, in some processes and not others.
// Keeping freed memory in the heap makes every frame reuse the same pages.
void keep_freed_memory_for_reuse() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
}

}  // namespace

ToonRenderer::ToonRenderer() : state_(std::make_unique<State>()) {
  keep_freed_memory_for_reuse();
  State& s = *state_;
  for (auto& t : s.layer_textures)
    t = make_texture(true);  // the shader masks the footprint (projector_covers())
  s.surface_actor->SetMapper(s.surface_mapper);
  s.surface_mapper->ScalarVisibilityOff();
  s.surface_mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  s.surface_mapper->SetResolveCoincidentTopologyToPolygonOffset();
  s.surface_mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(1.0, 2.0);
  s.surface_actor->GetProperty()->SetTexture("glintRamp", s.ramp_texture);
  s.region_texture = make_texture(false);
  s.surface_actor->GetProperty()->SetTexture("glintRegionMask", s.region_texture);
  for (int i = 0; i < kMaxRenderLayers; ++i)
    s.surface_actor->GetProperty()->SetTexture(("glintHighlight" + std::to_string(i)).c_str(),
                                               s.layer_textures[std::size_t(i)]);
  s.install_shaders();
  s.lines_actor->SetMapper(s.lines_mapper);
  s.lines_mapper->ScalarVisibilityOff();
  s.lines_mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  s.lines_mapper->SetInputData(s.lines);
  s.lines_actor->GetProperty()->LightingOff();
  s.lines_actor->SetVisibility(false);
  vtkShaderProperty* lines_shaders = s.lines_actor->GetShaderProperty();
  lines_shaders->SetGeometryShaderCode(shaders::silhouette_line_geometry);
  lines_shaders->AddFragmentShaderReplacement(
      "//VTK::Clip::Dec", true,
      std::string("//VTK::Clip::Dec\n") + shaders::silhouette_line_fragment_dec, false);
  lines_shaders->AddFragmentShaderReplacement(
      "//VTK::Clip::Impl", true,
      std::string("//VTK::Clip::Impl\n") + shaders::silhouette_line_fragment_impl, false);
  s.renderer->SetBackgroundAlpha(1.0);
  s.renderer->AddActor(s.surface_actor);
  s.renderer->AddActor(s.lines_actor);
  s.surface_actor->SetVisibility(false);
  set_ramp(builtin_ramp("two-band"));
  set_silhouettes(s.style);
  s.upload_layer_textures();
  s.upload_regions();
  s.update_uniforms();
  s.before_render->SetClientData(this);
  s.before_render->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<ToonRenderer*>(self)->prepare_frame();
  });
  s.renderer->AddObserver(vtkCommand::StartEvent, s.before_render);
}

ToonRenderer::~ToonRenderer() {
  state_->discard_prefetched();
  state_->renderer->RemoveObserver(state_->before_render);
}

vtkRenderer* ToonRenderer::renderer() {
  return state_->renderer;
}
vtkCamera* ToonRenderer::camera() {
  return state_->renderer->GetActiveCamera();
}

void ToonRenderer::set_surface(const Surface& surface, const CurvatureField& curvature,
                               int direction_smoothing) {
  State& s = *state_;
  s.discard_prefetched();
  s.surface = &surface;
  const BoundingBox box = bounding_box(surface.mesh());
  s.origin = 0.5 * (glm::dvec3(box.min) + glm::dvec3(box.max));
  s.polydata = detail::make_polydata(surface.mesh(), surface.vertex_normals(), s.origin);
  s.surface_actor->SetPosition(s.origin.x, s.origin.y, s.origin.z);
  s.lines_actor->SetPosition(s.origin.x, s.origin.y, s.origin.z);
  s.size = glm::length(glm::dvec3(box.max) - glm::dvec3(box.min));
  s.pose_id = surface.pose_id();
  s.curvature_options = curvature.options;
  s.direction_smoothing = direction_smoothing;
  // No direction field until a halfway-vector layer needs one; the shader's tangent attribute
  // exists from the start.
  s.directions.assign(surface.mesh().vertex_count(), glm::vec3(0.f));
  detail::set_tangent_arrays(s.polydata, s.directions);
  s.directions_pose = State::kNoPose;
  s.tangent_source = TangentSource::PrincipalDirections;
  s.surface_mapper->SetInputData(s.polydata);
  s.map_tangent_attributes();
  if (s.draws_halfway_layers()) s.refresh_directions(&curvature);
  s.surface_actor->SetVisibility(true);
  const MeshTopology& topology = surface.topology();
  s.closed = topology.boundary_edges == 0 && topology.non_manifold_edges == 0
             && surface.orientation().non_orientable_patches == 0;
  s.lines->SetPoints(vtkNew<vtkPoints>());
  // The previous mesh's edges index into points that are gone: no lines until the next frame
  // extracts this mesh's (VTK's bounds of the lines would read and write past the new points).
  s.lines->SetLines(vtkNew<vtkCellArray>());
  s.silhouette_count = s.segment_count = 0;
  s.silhouette_layout.reset();  // another mesh's
  s.make_silhouettes();
  s.regions_uploaded = false;  // one texel per face of this mesh
  s.upload_regions();
}

void ToonRenderer::update_pose(int direction_smoothing) {
  State& s = *state_;
  if (!s.surface || !s.polydata || s.pose_id == s.surface->pose_id()) return;
  s.discard_prefetched();
  const Surface& surface = *s.surface;
  s.pose_id = surface.pose_id();
  detail::set_points(s.polydata, surface.mesh(), surface.vertex_normals(), s.origin);
  s.direction_smoothing = direction_smoothing;
  if (s.draws_halfway_layers()) s.refresh_directions();
  s.make_silhouettes();  // the extractor holds the face normals of the pose it was made on
}

void ToonRenderer::set_tangents(const Array<glm::vec3>& tangents) {
  State& s = *state_;
  if (!s.polydata || tangents.size() != s.surface->mesh().vertex_count())
    throw std::invalid_argument("tangents need one vector per vertex of the current surface");
  s.directions = tangents;
  detail::set_tangent_arrays(s.polydata, tangents);
  s.tangent_source = TangentSource::Given;
}

const Array<glm::vec3>& ToonRenderer::tangent_directions() const {
  return state_->directions;
}

void ToonRenderer::set_tangent_reference(const glm::vec3& reference) {
  state_->fixed_reference = true;
  state_->reference = reference;
}

void ToonRenderer::set_light(const Light& light) {
  state_->light = light;
}
void ToonRenderer::set_base_color(const glm::vec3& color) {
  state_->base_color = color;
}
void ToonRenderer::set_background(const glm::vec3& color) {
  state_->background = color;
}

void ToonRenderer::set_ramp(const ToonRamp& ramp) {
  constexpr int kWidth = 256;
  Image image = make_image(kWidth, 1);
  for (int x = 0; x < kWidth; ++x) {
    const glm::vec3 c = ramp_color(ramp, (float(x) + 0.5f) / float(kWidth));
    std::uint8_t* p = image.pixel(x, 0);
    for (int k = 0; k < 3; ++k)
      p[k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.f, 1.f) * 255.f));
  }
  state_->ramp_texture->SetInputData(image_data(image));
  state_->shadow_band_end = glint::shadow_band_end(ramp);
}

void ToonRenderer::set_layers(std::span<const RenderLayer> layers) {
  if (layers.size() > std::size_t(kMaxRenderLayers))
    throw std::invalid_argument("at most " + std::to_string(kMaxRenderLayers)
                                + " highlight layers");
  state_->layers.assign(layers.begin(), layers.end());
  if (state_->draws_halfway_layers()) state_->refresh_directions();
  state_->upload_regions();
  state_->install_shaders();
  state_->upload_layer_textures();
}

void ToonRenderer::set_silhouettes(const SilhouetteStyle& style) {
  State& s = *state_;
  s.discard_prefetched();
  const bool topology_changed = style.border_edges != s.style.border_edges
                                || style.crease_angle_degrees != s.style.crease_angle_degrees;
  s.style = style;
  s.lines_actor->GetProperty()->SetColor(style.color.x, style.color.y, style.color.z);
  // The width is the capsules' (a uniform); a GL line width above one would only make VTK
  // look for wide-line support it does not need here.
  s.lines_actor->GetProperty()->SetLineWidth(1.f);

  if (topology_changed && s.surface) s.make_silhouettes();
  s.silhouettes_dirty = true;
}

void ToonRenderer::set_mask_mode(bool mask) {
  state_->mask = mask;
}

void ToonRenderer::set_back_face_culling(bool allowed) {
  state_->culling_allowed = allowed;
}

bool ToonRenderer::culls_back_faces() const {
  return state_->surface_actor->GetProperty()->GetBackfaceCulling();
}

Viewer ToonRenderer::viewer() const {
  return viewer_of(state_->renderer->GetActiveCamera());
}

std::size_t ToonRenderer::silhouette_edge_count() const {
  state_->wait_prefetched();
  return state_->lines_actor->GetVisibility() ? state_->silhouette_count : 0;
}

std::size_t ToonRenderer::silhouette_segment_count() const {
  state_->wait_prefetched();
  return state_->lines_actor->GetVisibility() ? state_->segment_count : 0;
}

ToonRenderer::SilhouetteTiming ToonRenderer::silhouette_timing() const {
  state_->wait_prefetched();
  return state_->silhouette_timing;
}

ThreadLoan* ToonRenderer::prefetch_silhouettes() {
  State& s = *state_;
  if (s.prefetched.valid() || !s.silhouettes_visible() || !s.surface
      || s.pose_id != s.surface->pose_id())
    return nullptr;
  const State::SilhouetteRequest r = s.silhouette_request();
  if (s.silhouettes_answer(r)) return nullptr;
  s.prefetched_for = r;
  s.loan = std::make_unique<ThreadLoan>();
  s.prefetched = std::async(std::launch::async, [&s, r, loan = s.loan.get()] {
    // One core: the caller's search takes the other meanwhile (see prefetch_silhouettes()).
    const OneThreadScope one_thread;
    State::SilhouetteLines found = s.find_silhouettes(r);
    loan->help();
    s.silhouette_timing.helped_chunks = loan->chunks_helped();
    return found;
  });
  return s.loan.get();
}

void ToonRenderer::prepare_frame() {
  // Near and far planes follow the camera at every frame: zooming or orbiting after framing
  // must never slice the model (the planes are set only by ResetCamera otherwise).
  state_->renderer->ResetCameraClippingRange();
  state_->update_culling();
  state_->update_uniforms();
  state_->update_silhouettes();
}

}  // namespace glint
