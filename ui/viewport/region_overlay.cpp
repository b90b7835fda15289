#include "viewport/region_overlay.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace glint::ui {

RegionOverlay::RegionOverlay(vtkRenderer* renderer)
    : renderer_(renderer),
      actor_(vtkSmartPointer<vtkActor>::New()),
      polydata_(vtkSmartPointer<vtkPolyData>::New()) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polydata_);
  mapper->ScalarVisibilityOff();
  actor_->SetMapper(mapper);
  vtkProperty* p = actor_->GetProperty();
  p->LightingOff();
  // Opaque edges of the region's faces, as a face selection shows in a modelling tool: a
  // translucent fill would need VTK's translucent pass over the toon colours.
  p->SetRepresentationToWireframe();
  p->SetColor(1.0, 0.58, 0.12);
  p->SetLineWidth(1.f);
  actor_->SetVisibility(false);
  actor_->SetPickable(false);
  renderer_->AddActor(actor_);
}

RegionOverlay::~RegionOverlay() {
  renderer_->RemoveActor(actor_);
}

bool RegionOverlay::actor_visible() const {
  return actor_->GetVisibility() != 0;
}

void RegionOverlay::forget() {
  surface_ = nullptr;
  shown_ = {};
  face_count_ = 0;
  actor_->SetVisibility(false);
}

void RegionOverlay::show(const Surface* surface, const LayerRegion* region) {
  const bool visible = surface && region && region->kind != LayerRegion::Kind::Whole;
  actor_->SetVisibility(visible);
  if (!visible) return;
  const bool moved = surface != surface_ || surface->pose_id() != pose_id_;
  if (!moved && *region == shown_) return;
  if (moved) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(vtkIdType(surface->mesh().vertex_count()));
    for (std::size_t v = 0; v < surface->mesh().vertex_count(); ++v) {
      const glm::vec3& p = surface->mesh().positions[v];
      points->SetPoint(vtkIdType(v), p.x, p.y, p.z);
    }
    polydata_->SetPoints(points);
    surface_ = surface;
    pose_id_ = surface->pose_id();
  }
  shown_ = *region;
  const auto& triangles = surface->mesh().triangles;
  std::vector<Index> faces;
  if (region->kind == LayerRegion::Kind::Faces || region->kind == LayerRegion::Kind::Part) {
    for (std::uint32_t f : region->faces)
      if (f < triangles.size()) faces.push_back(f);
  } else {
    const auto& component = surface->topology().face_component;
    for (Index f = 0; f < Index(triangles.size()); ++f)
      if (component[f] == region->component) faces.push_back(f);
  }
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(vtkIdType(faces.size() + 1));
  connectivity->SetNumberOfValues(vtkIdType(3 * faces.size()));
  for (std::size_t i = 0; i < faces.size(); ++i) {
    offsets->SetValue(vtkIdType(i), vtkIdType(3 * i));
    for (int k = 0; k < 3; ++k)
      connectivity->SetValue(vtkIdType(3 * i + std::size_t(k)), triangles[faces[i]][k]);
  }
  offsets->SetValue(vtkIdType(faces.size()), vtkIdType(3 * faces.size()));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  polydata_->SetPolys(cells);
  face_count_ = faces.size();
}

}  // namespace glint::ui
