#pragma once
// The character as vtkPolyData, built once per mesh: points, normals, triangles, and per vertex
// the tangent direction as a sign-free tensor (two float3 arrays) plus a signed tangent.

#include <glm/vec3.hpp>
#include <vtkSmartPointer.h>

#include "glint/mesh/array.hpp"
#include "glint/mesh/triangle_mesh.hpp"

class vtkPolyData;
class vtkPoints;

namespace glint::detail {

inline constexpr const char* kTensorDiagArray = "glintTensorDiag";
inline constexpr const char* kTensorOffArray = "glintTensorOff";
inline constexpr const char* kTangentArray = "glintTangent";

// Points are stored relative to `origin` (the renderer's render origin, see toon_renderer.cpp):
// small numbers whatever the model's units and placement.
vtkSmartPointer<vtkPolyData> make_polydata(const TriangleMesh& mesh,
                                           const Array<glm::vec3>& normals,
                                           const glm::dvec3& origin);
// Moves the points and normals of a polydata made by make_polydata() to a new pose of its mesh.
void set_points(vtkPolyData* polydata, const TriangleMesh& mesh, const Array<glm::vec3>& normals,
                const glm::dvec3& origin);
// Fills the tangent arrays from per-vertex directions (unit, tangent; sign used only by the
// signed array).
void set_tangent_arrays(vtkPolyData* polydata, const Array<glm::vec3>& directions);

}  // namespace glint::detail
