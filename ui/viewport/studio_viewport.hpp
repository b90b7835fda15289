#pragma once
// The 3-D view of Studio: the toon scene of a StudioDocument with the artist's tools on it.
//   Navigation   MMB or Alt+LMB orbit, Shift+MMB or Alt+MMB pan, RMB/Ctrl+MMB or wheel zoom;
//                LMB on empty space orbits too.
//   Highlights   drag the footprint to move it over the surface (it follows the surface point
//                under the cursor), the ring or Ctrl+drag to rotate it, the handles to scale it
//                along u, v or both; Shift+wheel scales both, Ctrl+wheel u, Alt+wheel v.
//   Light        drag the disc in the upper-right corner.
//   Regions      click a part (its connected component) or paint faces (Ctrl erases).
//   Texture      paint into the current layer's texture through its projector.
// Every edit goes through the document (undoable); the viewport only redraws on request.

#include <memory>
#include <optional>

#include <QPointF>

#include "glint/mesh/surface_pick.hpp"
#include "glint/render/camera_navigation.hpp"

#include "document/scene_controller.hpp"
#include "painter/brush.hpp"
#include "viewport/projector_gizmo.hpp"
#include "viewport/region_overlay.hpp"
#include "viewport/tools/interaction.hpp"
#include "viewport/viewport_overlay.hpp"
#include "viewport/vtk_viewport.hpp"

class vtkCamera;
class vtkRenderer;

namespace glint::ui {

class StudioDocument;

enum class Tool { Move, Rotate, Scale, PickRegion, PaintRegion, PaintTexture };
QString tool_name(Tool tool);

class StudioViewport : public VtkViewport {
  Q_OBJECT

 public:
  // With `camera`, the view shares that camera (linked views).
  StudioViewport(StudioDocument& document, BrushSettings& brush, QWidget* parent = nullptr,
                 vtkCamera* camera = nullptr);
  ~StudioViewport() override;

  SceneController& scene() { return *scene_; }
  vtkRenderer* renderer();
  vtkCamera* camera();

  void set_tool(Tool tool);
  Tool tool() const { return tool_; }
  void set_gizmos_visible(bool visible);
  void set_caption(const QString& caption);
  void set_outline(const QImage& outline);

  void frame_all();
  void standard_view(StandardView view);
  void set_perspective(bool perspective);
  // Tells every view showing this camera that it moved.
  void camera_moved();

  // Geometry helpers, in logical widget pixels (y down).
  glm::vec2 to_screen(const glm::vec3& world) const;
  Ray cursor_ray(const QPointF& p) const;
  std::optional<SurfaceHit> pick(const QPointF& p) const;
  // The on-screen handles of the current layer, as last drawn.
  const std::optional<ProjectorGizmo>& projector_gizmo() const { return overlay_state_.projector; }
  const LightGizmo& light_gizmo() const { return overlay_state_.light; }
  float brush_circle_radius() const { return overlay_state_.brush_radius; }  // screen pixels
  // Faces tinted as the current layer's region (shown while a region tool is active).
  std::size_t region_faces_shown() const { return region_->face_count(); }

  // The brush circle at its current size (after [ or ], or the painter's Size field).
  void refresh_brush();

  // For the interactions (tools/): the document, the brush, the view's axes and scale, and the
  // current layer's solved projector when it is a projected layer.
  StudioDocument& document() { return document_; }
  const BrushSettings& brush() const { return brush_; }
  CameraAxes camera_axes() const;
  float world_per_pixel(const glm::vec3& at) const;
  bool current_projected_layer(const SolvedLayer** solved) const;
  bool interacting() const { return interaction_ != nullptr; }
  // Esc: the gesture under way is cancelled and what it changed put back.
  void cancel_interaction();

 Q_SIGNALS:
  void camera_changed();
  void status_message(const QString& message);
  void brush_changed();  // the wheel resized the brush

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void leaveEvent(QEvent* event) override;
  bool event(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  std::unique_ptr<Interaction> start_interaction(const QPointF& p, Qt::MouseButton button,
                                                 Qt::KeyboardModifiers modifiers);
  void end_interaction(bool cancelled);
  void after_frame();
  void update_overlay();
  void update_region();
  void pick_region_at(const QPointF& p);

  StudioDocument& document_;
  BrushSettings& brush_;
  std::unique_ptr<SceneController> scene_;
  ViewportOverlay* overlay_ = nullptr;
  std::unique_ptr<RegionOverlay> region_;
  OverlayState overlay_state_;
  Tool tool_ = Tool::Move;
  bool gizmos_visible_ = true;

  // The gesture under way (tools/interaction.hpp), from press to release or Esc.
  std::unique_ptr<Interaction> interaction_;
};

}  // namespace glint::ui
