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
