#pragma once
// The toon scene: the character drawn with a 1-D toon ramp (Lake et al. 2000), up to four
// highlight layers (projected textures or Anjyo & Hiramitsu halfway-vector highlights) and
// object-space silhouette lines, all in VTK 9.1 shader replacements. The polydata is built once
// per mesh; light, camera, layers and ramp reach the shaders as uniforms and textures, updated
// just before each render (an observer on the renderer's StartEvent), so the same object serves
// offscreen rendering and an interactive viewport.

#include <memory>
#include <span>

#include <vtkSmartPointer.h>

#include "glint/highlights/halfway.hpp"
#include "glint/highlights/silhouette_edges.hpp"
#include "glint/highlights/toon_ramp.hpp"
#include "glint/mesh/parallel.hpp"
#include "glint/mesh/surface.hpp"
#include "glint/render/render_layer.hpp"

class vtkCamera;
class vtkRenderer;

namespace glint {

struct SilhouetteStyle {
  bool enabled = true;
  float width = 2.f;  // pixels
  glm::vec3 color{0.09f, 0.07f, 0.08f};
  bool border_edges = true;
  float crease_angle_degrees = 0.f;  // 0: no creases
  // Runs of edges drawn as one segment where it passes this close to them on screen (pixels);
  // 0 draws every edge (silhouette_chains.hpp).
  float simplify_px = 0.25f;
};

enum class TangentSource {
  PrincipalDirections,  // e_min from the curvature; sign from the tangent reference
  Given,                // tangents passed to set_tangents() (UV tangents); their sign counts
};

class ToonRenderer {
 public:
  ToonRenderer();
  ~ToonRenderer();
  ToonRenderer(const ToonRenderer&) = delete;
  ToonRenderer& operator=(const ToonRenderer&) = delete;

  vtkRenderer* renderer();
  vtkCamera* camera();

  // The character; the surface must outlive the renderer (or the next set_surface call). The
  // principal directions that frame halfway-vector highlights are smoothed over
  // `direction_smoothing` rings (see direction_field.hpp).
  static constexpr int kDefaultDirectionSmoothing = 24;
  void set_surface(const Surface& surface, const CurvatureField& curvature,
                   int direction_smoothing = kDefaultDirectionSmoothing);
  // The surface given to set_surface() in a new pose (Surface::set_positions(): a character's
  // frame): positions, normals, principal directions and silhouettes follow it; the regions,
  // layers, light and camera stay. Nothing when the surface has not moved since. The principal
  // directions are made only while a halfway-vector layer is drawn, from the surface's curvature
  // with the options of the field given to set_surface().
  void update_pose(int direction_smoothing = kDefaultDirectionSmoothing);
  // The per-vertex tangent directions the shader interpolates (smoothed principal directions of
  // the pose drawn, made once a halfway-vector layer is set and zero until then; or the tangents
  // given to set_tangents()).
  const Array<glm::vec3>& tangent_directions() const;
  void set_tangents(const Array<glm::vec3>& tangents);  // switches to TangentSource::Given
  // The direction principal tangents are turned towards (Anjyo translation needs a sign);
  // default: the camera's right vector at each frame.
  void set_tangent_reference(const glm::vec3& reference);

  void set_light(const Light& light);
  void set_base_color(const glm::vec3& color);
  void set_ramp(const ToonRamp& ramp);
  void set_background(const glm::vec3& color);
  void set_layers(std::span<const RenderLayer> layers);  // at most kMaxRenderLayers
  void set_silhouettes(const SilhouetteStyle& style);
  // White where a highlight covers the surface, black elsewhere (no silhouettes, black
  // background): the coverage mask.
  void set_mask_mode(bool mask);
  // Back faces of a closed surface are hidden behind front ones whenever the eye is outside it,
  // and skipping them roughly halves llvmpipe's cost of a dense mesh. They are culled when the
  // surface is closed, manifold and oriented outward, and the whole surface lies beyond the near
  // plane (a camera inside it or a plane cutting it shows its inside as before). Allowed by
  // default; the picture is the same either way, less the specks where the lines' depth step
  // let a back face through at the rim.
  void set_back_face_culling(bool allowed);
  // Whether the last frame culled back faces.
  bool culls_back_faces() const;

  // The viewer the camera defines: an eye position (perspective) or the direction towards it.
  Viewer viewer() const;
  // Silhouette edges shown in the last frame, and the segments that drew them.
  std::size_t silhouette_edge_count() const;
  std::size_t silhouette_segment_count() const;
  // Milliseconds the last frame that found new silhouettes spent finding them, and how long its
  // render then waited for a worker that found them beside other work (prefetch_silhouettes).
  struct SilhouetteTiming {
    double find_ms = 0, wait_ms = 0;
    std::size_t helped_chunks = 0;  // of the caller's loops, run by the worker once it was done
  };
  SilhouetteTiming silhouette_timing() const;
  // Uniforms and silhouettes for the current camera; runs automatically before each render.
  void prepare_frame();
  // Starts finding the current camera's silhouettes on a worker thread, so that they are found
  // while the caller does other work for the frame (the highlight search); the next render
  // waits for them, or finds them again if the camera moved meanwhile. The caller must not
  // change the surface's pose before that render (the renderer's own setters wait first).
  // Returns the worker's loan (null when nothing was started): done with the silhouettes, it
  // helps with the caller's loops under a ThreadLoan::Use until the Use ends or the renderer
  // waits for it.
  ThreadLoan* prefetch_silhouettes();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace glint
