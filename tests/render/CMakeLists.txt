# Render tests: `render` needs an X display (Xvfb) and GL; `unit` ones here only link VTK.
add_library(glint_render_test_support STATIC image_compare.cpp reference_raster.cpp scene_fixture.cpp)
target_include_directories(glint_render_test_support PUBLIC .)
target_link_libraries(glint_render_test_support PUBLIC glint::render glint_test_support GTest::gtest)
target_compile_definitions(glint_render_test_support PUBLIC
  GLINT_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  GLINT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
glint_target_defaults(glint_render_test_support)

add_executable(glint_render_tests test_baselines.cpp test_cli_render.cpp test_highlights_on_gpu.cpp
                                  test_units_and_placement.cpp test_camera_clipping.cpp
                                  test_back_face_culling.cpp
                                  test_silhouette_width.cpp test_silhouette_simplification.cpp
                                  test_silhouette_prefetch.cpp
                                  test_anjyo_on_shapes.cpp
                                  test_engine_snippet.cpp test_character_shot_render.cpp)
target_link_libraries(glint_render_tests PRIVATE glint_render_test_support GTest::gtest_main
                                                 nlohmann_json::nlohmann_json)
target_compile_definitions(glint_render_tests PRIVATE GLINT_CLI="$<TARGET_FILE:glint>"
  GLINT_ENGINE_SNIPPET="${PROJECT_SOURCE_DIR}/resources/shaders/engine_projected_highlight.glsl"
  GLINT_ENGINE_GUIDE="${PROJECT_SOURCE_DIR}/docs/engine-snippet.md"
  GLINT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
add_dependencies(glint_render_tests glint)
glint_target_defaults(glint_render_tests)
vtk_module_autoinit(TARGETS glint_render_tests MODULES ${VTK_LIBRARIES})
# Leaks are the unit tests' business under the sanitizers: VTK and Mesa keep process-lifetime
# allocations that LeakSanitizer cannot tell from ours (see tests/ui/CMakeLists.txt).
set(glint_render_environment "")
if(GLINT_SANITIZERS)
  set(glint_render_environment "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1")
endif()
gtest_discover_tests(glint_render_tests PROPERTIES LABELS render TIMEOUT 600
                     ENVIRONMENT "${glint_render_environment}" DISCOVERY_TIMEOUT 60)

add_executable(glint_render_unit_tests test_camera_navigation.cpp test_render_core.cpp
  test_shot_scene.cpp test_scene_import_vs_vtk.cpp)
# vtkGLTFReader (VTK::IOGeometry, found at the top level): the independent reader scene
# flattening is compared with.
target_link_libraries(glint_render_unit_tests PRIVATE glint_render_test_support GTest::gtest_main
                                                      VTK::IOGeometry)
target_compile_definitions(glint_render_unit_tests PRIVATE
  GLINT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
glint_target_defaults(glint_render_unit_tests)
vtk_module_autoinit(TARGETS glint_render_unit_tests MODULES ${VTK_LIBRARIES})
gtest_discover_tests(glint_render_unit_tests PROPERTIES LABELS unit TIMEOUT 600 DISCOVERY_TIMEOUT 60)
