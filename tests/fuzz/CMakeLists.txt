# Fuzz harnesses, one per parser (docs/fuzzing.md). With GLINT_FUZZ=ON (the `fuzz` preset,
# clang) libFuzzer drives them: scripts/fuzz.sh. In every other build each harness is linked with
# replay_main.cpp, and the test suite replays its seed corpus, the reproducers of past findings
# and the bad-input files through it.
set(glint_data ${CMAKE_CURRENT_SOURCE_DIR}/../data)

function(glint_fuzz_target name)
  cmake_parse_arguments(FUZZ "" "SOURCE" "DEFINES;LIBRARIES;SOURCES;REPLAY" ${ARGN})
  add_executable(fuzz_${name} ${FUZZ_SOURCE} ${FUZZ_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE glint::core ${FUZZ_LIBRARIES})
  target_compile_definitions(fuzz_${name} PRIVATE ${FUZZ_DEFINES})
  glint_target_defaults(fuzz_${name})
  if(GLINT_FUZZ)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cpp)
    add_test(NAME FuzzReplay.${name}
             COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${FUZZ_REPLAY})
    set_tests_properties(FuzzReplay.${name} PROPERTIES LABELS unit TIMEOUT 120)
  endif()
endfunction()

foreach(format off obj ply stl)
  string(SUBSTRING ${format} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${format} 1 -1 rest)
  file(GLOB replay CONFIGURE_DEPENDS ${glint_data}/repro/*.${format} ${glint_data}/bad/*.${format})
  glint_fuzz_target(${format} SOURCE fuzz_mesh.cpp DEFINES GLINT_FUZZ_FORMAT=${first}${rest}
                    REPLAY ${replay})
endforeach()

file(GLOB sidecar_replay CONFIGURE_DEPENDS ${glint_data}/repro/*.json ${glint_data}/sidecar/*.json)
glint_fuzz_target(sidecar SOURCE fuzz_sidecar.cpp REPLAY ${sidecar_replay})

# Texture import. image.cpp needs only libpng, so it is compiled in here: the harness builds in
# core-only configurations (the fuzz and sanitizer presets) that have no VTK renderer.
find_package(PNG REQUIRED)
file(GLOB png_replay CONFIGURE_DEPENDS ${glint_data}/repro/*.png)
glint_fuzz_target(png SOURCE fuzz_png.cpp
                  SOURCES ${PROJECT_SOURCE_DIR}/core/render/src/image.cpp
                  LIBRARIES PNG::PNG
                  REPLAY ${PROJECT_SOURCE_DIR}/resources/textures ${png_replay})
target_include_directories(fuzz_png PRIVATE ${PROJECT_SOURCE_DIR}/core/render/include)
