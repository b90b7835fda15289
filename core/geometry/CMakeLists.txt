# glint_core: the geometry core. OpenMesh, GLM, OpenMP, nlohmann-json and glint_animation (the
# document's keys) only: no Qt, no VTK.
find_package(OpenMesh REQUIRED)
find_package(glm REQUIRED)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(glint_core STATIC
  src/anjyo.cpp
  src/atomic_file.cpp
  src/closest_point.cpp
  src/curvature.cpp
  src/direction_field.cpp
  src/document_at_frame.cpp
  src/document_channels.cpp
  src/document_check.cpp
  src/document_keys.cpp
  src/error.cpp
  src/face_clusters.cpp
  src/file_set.cpp
  src/halfway.cpp
  src/highlight_solver.cpp
  src/maximal_intensity.cpp
  src/maximum_face_solve.cpp
  src/mesh_io.cpp
  src/mesh_report.cpp
  src/mesh_topology.cpp
  src/morton_order.cpp
  src/normals.cpp
  src/open_model.cpp
  src/orientation.cpp
  src/obj_parse.cpp
  src/off_parse.cpp
  src/ply_parse.cpp
  src/polygon_soup.cpp
  src/polygon_triangulation.cpp
  src/projector.cpp
  src/sha256.cpp
  src/shot_solver.cpp
  src/sidecar.cpp
  src/silhouette_edges.cpp
  src/stl_parse.cpp
  src/subdivision.cpp
  src/surface.cpp
  src/surface_pick.cpp
  src/text_scan.cpp
  src/toon_ramp.cpp
)
add_library(glint::core ALIAS glint_core)
target_include_directories(glint_core PUBLIC include PRIVATE src)
target_link_libraries(glint_core PUBLIC glm::glm glint::animation PRIVATE OpenMeshCore OpenMeshTools OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
glint_target_defaults(glint_core)
