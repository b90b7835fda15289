# glint_mesh: a triangle mesh and what is computed from it once per pose — topology, normals,
# orientation, curvature, face clusters, closest points — plus the core's small foundations
# (arrays, errors, progress). GLM, OpenMP and OpenMesh (subdivision) only: no Qt, no VTK.
find_package(OpenMesh REQUIRED)
find_package(glm REQUIRED)
find_package(OpenMP REQUIRED)

glint_core_room(mesh
  SOURCES
    src/bounds.cpp
    src/closest_point.cpp
    src/curvature.cpp
    src/error.cpp
    src/face_clusters.cpp
    src/mesh_topology.cpp
    src/morton_order.cpp
    src/normals.cpp
    src/orientation.cpp
    src/parallel.cpp
    src/subdivision.cpp
    src/surface.cpp
    src/surface_pick.cpp
  LINKS PUBLIC glm::glm PRIVATE OpenMeshCore OpenMeshTools OpenMP::OpenMP_CXX)
