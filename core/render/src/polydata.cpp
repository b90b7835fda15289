#include "polydata.hpp"

#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "glint/highlights/anjyo.hpp"

namespace glint::detail {

namespace {

vtkSmartPointer<vtkFloatArray> float3_array(const char* name, std::size_t n) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(vtkIdType(n));
  return array;
}

}  // namespace

vtkSmartPointer<vtkPolyData> make_polydata(const TriangleMesh& mesh,
                                           const Array<glm::vec3>& normals,
                                           const glm::dvec3& origin) {
  const std::size_t nv = mesh.vertex_count(), nf = mesh.face_count();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(vtkIdType(nv));
  auto normal_array = float3_array("Normals", nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const glm::dvec3 p = glm::dvec3(mesh.positions[i]) - origin;
    points->SetPoint(vtkIdType(i), p.x, p.y, p.z);
    normal_array->SetTypedTuple(vtkIdType(i), &normals[i].x);
  }
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(vtkIdType(nf + 1));
  connectivity->SetNumberOfValues(vtkIdType(3 * nf));
  for (std::size_t f = 0; f < nf; ++f) {
    offsets->SetValue(vtkIdType(f), vtkIdType(3 * f));
    for (int k = 0; k < 3; ++k)
      connectivity->SetValue(vtkIdType(3 * f + k), mesh.triangles[f][k]);
  }
  offsets->SetValue(vtkIdType(nf), vtkIdType(3 * nf));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);

  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetPolys(polys);
  polydata->GetPointData()->SetNormals(normal_array);
  Array<glm::vec3> none(nv, glm::vec3(0.f));
  set_tangent_arrays(polydata, none);
  return polydata;
}

void set_points(vtkPolyData* polydata, const TriangleMesh& mesh, const Array<glm::vec3>& normals,
                const glm::dvec3& origin) {
  vtkPoints* points = polydata->GetPoints();
  auto* normal_array = vtkFloatArray::SafeDownCast(polydata->GetPointData()->GetNormals());
  const std::size_t nv = mesh.vertex_count();
  if (!points || !normal_array || std::size_t(points->GetNumberOfPoints()) != nv)
    throw std::invalid_argument("a pose must keep the polydata's vertices");
  for (std::size_t i = 0; i < nv; ++i) {
    const glm::dvec3 p = glm::dvec3(mesh.positions[i]) - origin;
    points->SetPoint(vtkIdType(i), p.x, p.y, p.z);
    normal_array->SetTypedTuple(vtkIdType(i), &normals[i].x);
  }
  points->Modified();
  normal_array->Modified();
  polydata->Modified();
}

void set_tangent_arrays(vtkPolyData* polydata, const Array<glm::vec3>& directions) {
  const std::size_t n = directions.size();
  auto diag = float3_array(kTensorDiagArray, n);
  auto off = float3_array(kTensorOffArray, n);
  auto tangent = float3_array(kTangentArray, n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3& d = directions[i];
    const SymmetricTensor t = direction_tensor(d);
    const float a[3] = {t.xx, t.yy, t.zz}, b[3] = {t.xy, t.xz, t.yz};
    diag->SetTypedTuple(vtkIdType(i), a);
    off->SetTypedTuple(vtkIdType(i), b);
    tangent->SetTypedTuple(vtkIdType(i), &d.x);
  }
  vtkPointData* pd = polydata->GetPointData();
  pd->RemoveArray(kTensorDiagArray);
  pd->RemoveArray(kTensorOffArray);
  pd->RemoveArray(kTangentArray);
  pd->AddArray(diag);
  pd->AddArray(off);
  pd->AddArray(tangent);
  polydata->Modified();
}

}  // namespace glint::detail
