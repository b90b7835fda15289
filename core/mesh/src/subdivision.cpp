#include "glint/mesh/subdivision.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

namespace glint {

namespace {
using OpenMeshTriangles = OpenMesh::TriMesh_ArrayKernelT<>;
}

TriangleMesh subdivide_loop(const TriangleMesh& mesh, int steps) {
  OpenMeshTriangles om;
  std::vector<OpenMeshTriangles::VertexHandle> handles;
  handles.reserve(mesh.vertex_count());
  for (const glm::vec3& p : mesh.positions)
    handles.push_back(om.add_vertex({p.x, p.y, p.z}));
  for (const glm::uvec3& t : mesh.triangles)
    om.add_face(handles[t.x], handles[t.y], handles[t.z]);

  OpenMesh::Subdivider::Uniform::LoopT<OpenMeshTriangles> loop;
  loop.attach(om);
  loop(static_cast<std::size_t>(steps));
  loop.detach();

  TriangleMesh out;
  out.positions.reserve(om.n_vertices());
  for (const auto v : om.vertices()) {
    const auto& p = om.point(v);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  out.triangles.reserve(om.n_faces());
  for (const auto f : om.faces()) {
    glm::uvec3 t;
    int k = 0;
    for (const auto v : om.fv_range(f))
      t[k++] = static_cast<Index>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace glint
