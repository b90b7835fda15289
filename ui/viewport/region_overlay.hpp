#pragma once
// Shows the current layer's region on the model while the region tools are active: the edges of
// its faces in the accent colour over the toon shading. Rebuilt only when the region changes.

#include <cstdint>

#include <vtkSmartPointer.h>

#include "glint/highlights/highlight_document.hpp"
#include "glint/mesh/surface.hpp"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace glint::ui {

class RegionOverlay {
 public:
  explicit RegionOverlay(vtkRenderer* renderer);
  ~RegionOverlay();
  // `region` null or Whole hides the overlay.
  void show(const Surface* surface, const LayerRegion* region);
  std::size_t face_count() const { return actor_visible() ? face_count_ : 0; }
  // A new model: nothing shown is valid any more.
  void forget();

 private:
  bool actor_visible() const;
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyData> polydata_;
  const Surface* surface_ = nullptr;
  std::uint64_t pose_id_ = 0;  // the surface's pose the points are of
  LayerRegion shown_;
  std::size_t face_count_ = 0;
};

}  // namespace glint::ui
