add_library(glint_test_support STATIC ../support/shapes.cpp ../support/models.cpp)
target_include_directories(glint_test_support PUBLIC ../support)
target_link_libraries(glint_test_support PUBLIC glint::core GTest::gtest)
target_compile_definitions(glint_test_support PUBLIC
  GLINT_MODELS_DIR="${GLINT_MODELS_DIR}"
  GLINT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
glint_target_defaults(glint_test_support)

add_executable(glint_unit_tests
  test_anjyo.cpp
  test_atomic_file.cpp
  test_bad_input.cpp
  test_curvature.cpp
  test_curvature_fidelity.cpp
  test_document_at_frame.cpp
  test_document_keys.cpp
  test_every_model.cpp
  test_file_set.cpp
  test_halfway.cpp
  test_highlight_solver.cpp
  test_maximal_intensity.cpp
  test_maxima_nearest.cpp
  test_maxima_lit_and_seen.cpp
  test_parser_findings.cpp
  test_parsers_match_openmesh.cpp
  test_mesh_io.cpp
  test_normals.cpp
  test_open_model.cpp
  test_orientation.cpp
  test_projector.cpp
  test_sidecar.cpp
  test_sidecar_findings.cpp
  test_sidecar_keys.cpp
  test_shot_solver.cpp
  test_surface_pick.cpp
  test_topology.cpp
)
# OpenMesh's readers are the independent reference the parsers are compared with.
target_link_libraries(glint_unit_tests PRIVATE glint_test_support GTest::gtest_main OpenMeshCore
                                               nlohmann_json::nlohmann_json)
target_compile_definitions(glint_unit_tests PRIVATE
  GLINT_SCHEMA_VALIDATOR="${PROJECT_SOURCE_DIR}/tests/schema/validate_sidecars.py"
  GLINT_SIDECAR_SCHEMA="${PROJECT_SOURCE_DIR}/docs/sidecar.schema.json"
  GLINT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
glint_target_defaults(glint_unit_tests)
gtest_discover_tests(glint_unit_tests
  PROPERTIES LABELS unit TIMEOUT 600
  DISCOVERY_TIMEOUT 60)

# The CLI, run as a user runs it: output, exit codes, and one error line for bad input.
add_executable(glint_cli_tests test_cli.cpp)
target_link_libraries(glint_cli_tests PRIVATE glint_test_support GTest::gtest_main
                                              nlohmann_json::nlohmann_json)
target_compile_definitions(glint_cli_tests PRIVATE GLINT_CLI="$<TARGET_FILE:glint>"
  GLINT_SCHEMA_VALIDATOR="${PROJECT_SOURCE_DIR}/tests/schema/validate_sidecars.py"
  GLINT_TRACK_SCHEMA="${PROJECT_SOURCE_DIR}/docs/key-track.schema.json")
add_dependencies(glint_cli_tests glint)
glint_target_defaults(glint_cli_tests)
gtest_discover_tests(glint_cli_tests PROPERTIES LABELS unit TIMEOUT 600 DISCOVERY_TIMEOUT 60)
