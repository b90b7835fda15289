# What every test of the core shares: closed-form shapes, glTF scenes written by hand, the paths
# of the third-party models and of the project's test data, and one way to build a room's test
# executable.
add_library(glint_test_support STATIC shapes.cpp models.cpp command_run.cpp gltf_writer.cpp)
target_include_directories(glint_test_support PUBLIC .)
target_link_libraries(glint_test_support PUBLIC glint::core GTest::gtest
                                         PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(glint_test_support PUBLIC
  GLINT_MODELS_DIR="${GLINT_MODELS_DIR}"
  GLINT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
glint_target_defaults(glint_test_support)

# glint_core_tests(NAME SOURCES...): a GoogleTest executable of one room, labelled unit.
function(glint_core_tests name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE glint_test_support GTest::gtest_main
                                        nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    GLINT_SCHEMA_VALIDATOR="${PROJECT_SOURCE_DIR}/tests/schema/validate_sidecars.py"
    GLINT_SIDECAR_SCHEMA="${PROJECT_SOURCE_DIR}/docs/sidecar.schema.json"
    GLINT_TRACK_SCHEMA="${PROJECT_SOURCE_DIR}/docs/key-track.schema.json"
    GLINT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
  glint_target_defaults(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS unit TIMEOUT 600 DISCOVERY_TIMEOUT 60)
endfunction()
