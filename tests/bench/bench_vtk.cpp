#include "bench_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

namespace glint::bench {

vtkSmartPointer<vtkPolyData> plain_polydata(const TriangleMesh& m,
                                            const Array<glm::vec3>& normals) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  for (const glm::vec3& p : m.positions)
    points->InsertNextPoint(p.x, p.y, p.z);
  vtkNew<vtkCellArray> polys;
  for (const glm::uvec3& t : m.triangles) {
    const vtkIdType ids[3] = {t.x, t.y, t.z};
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkFloatArray> n;
  n->SetNumberOfComponents(3);
  n->SetName("Normals");
  for (const glm::vec3& v : normals)
    n->InsertNextTuple3(v.x, v.y, v.z);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetPointData()->SetNormals(n);
  return pd;
}

}  // namespace glint::bench
