#pragma once
// What the rendering benchmarks compare against: the mesh as plain vtkPolyData (points,
// triangles, normals), the way a stock VTK pipeline would draw it.

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "glint/mesh/array.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint::bench {

vtkSmartPointer<vtkPolyData> plain_polydata(const TriangleMesh& m, const Array<glm::vec3>& normals);

}  // namespace glint::bench
