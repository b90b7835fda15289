# core/mesh: topology, normals, orientation, curvature against closed forms, surface picking.
glint_core_tests(glint_mesh_tests
  test_curvature.cpp
  test_curvature_fidelity.cpp
  test_curvature_poses.cpp
  test_normals.cpp
  test_orientation.cpp
  test_topology.cpp
  test_surface_pick.cpp
)
