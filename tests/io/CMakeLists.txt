# core/io: the readers (against OpenMesh's), their findings, the sidecar, atomic file sets,
# opening a model.
glint_core_tests(glint_io_tests
  test_atomic_file.cpp
  test_bad_input.cpp
  test_character_shots.cpp
  test_mesh_sequences.cpp
  test_fbx_conversion.cpp
  test_file_set.cpp
  test_mesh_io.cpp
  test_open_model.cpp
  test_parser_findings.cpp
  test_part_regions.cpp
  test_parsers_match_openmesh.cpp
  test_scene_import.cpp
  test_sidecar.cpp
  test_sidecar_findings.cpp
  test_sidecar_keys.cpp
  test_every_model.cpp
)
# OpenMesh's readers are the independent reference the parsers are compared with; assimp's
# exporter writes a real character as FBX.
find_package(assimp REQUIRED)
target_link_libraries(glint_io_tests PRIVATE OpenMeshCore nlohmann_json::nlohmann_json
                                             assimp::assimp)
