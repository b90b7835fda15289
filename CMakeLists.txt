cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's MPI target fails to configure without it.
project(glint VERSION 0.1.0 DESCRIPTION "Stylized highlight authoring" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GLINT_BUILD_TESTS "Build the test suite" ON)
option(GLINT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GLINT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in the CI presets)" OFF)
option(GLINT_FUZZ "Build the fuzz harnesses for libFuzzer (clang); see docs/fuzzing.md" OFF)
option(GLINT_CORE_ONLY "Build only the geometry core, the CLI and their unit tests" OFF)
set(GLINT_SANITIZERS "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GlintCompileOptions)

# Third-party test models live in a git-ignored cache filled by scripts/fetch-models.sh.
set(GLINT_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/.cache/models" CACHE PATH
    "Folder with the third-party test models")

add_subdirectory(core/animation)
add_subdirectory(core/mesh)
add_subdirectory(core/character)
add_subdirectory(core/highlights)
add_subdirectory(core/shot)
add_subdirectory(core/io)
if(NOT GLINT_CORE_ONLY)
  # Components must be listed: without a list, Debian's VTK drags in its Qt5 module.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonMath
    FiltersHybrid IOGeometry IOImage ImagingCore
    RenderingCore RenderingOpenGL2 RenderingUI)
  add_subdirectory(core/render)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(GLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
