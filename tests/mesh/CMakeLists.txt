# core/mesh: topology, normals, orientation, curvature against closed forms, surface picking,
# loops shared with a lent thread.
glint_core_tests(glint_mesh_tests
  test_curvature.cpp
  test_curvature_fidelity.cpp
  test_curvature_poses.cpp
  test_normals.cpp
  test_orientation.cpp
  test_parallel.cpp
  test_topology.cpp
  test_surface_pick.cpp
)
find_package(OpenMP REQUIRED)
target_link_libraries(glint_mesh_tests PRIVATE OpenMP::OpenMP_CXX)  # for_each_chunk's team
