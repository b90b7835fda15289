# Google Benchmark programs: measured, not asserted (figures go to docs/performance.md).
find_package(benchmark REQUIRED)

add_library(glint_bench_models STATIC bench_models.cpp)
target_link_libraries(glint_bench_models PUBLIC glint::core)
target_compile_definitions(glint_bench_models PUBLIC GLINT_MODELS_DIR="${GLINT_MODELS_DIR}")
glint_target_defaults(glint_bench_models)

foreach(name bench_animation bench_character bench_geometry bench_probe)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE glint_bench_models benchmark::benchmark_main)
  glint_target_defaults(${name})
endforeach()

if(TARGET glint_render)
  add_executable(bench_render bench_render.cpp bench_vtk.cpp)
  target_link_libraries(bench_render PRIVATE glint_bench_models glint::render benchmark::benchmark_main)
  glint_target_defaults(bench_render)
  vtk_module_autoinit(TARGETS bench_render MODULES ${VTK_LIBRARIES})
endif()

if(TARGET glint_ui)
  add_executable(bench_studio bench_studio.cpp bench_vtk.cpp)
  target_link_libraries(bench_studio PRIVATE glint::ui glint_bench_models glint_test_support
    benchmark::benchmark)
  target_compile_definitions(bench_studio PRIVATE GLINT_MODELS_DIR="${GLINT_MODELS_DIR}"
    GLINT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
  glint_target_defaults(bench_studio)
  vtk_module_autoinit(TARGETS bench_studio MODULES ${VTK_LIBRARIES})
endif()
