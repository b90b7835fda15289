# glint_io: files — the mesh readers and their byte checks, the sidecar, atomic saves of file
# sets, checks of a document against its files, and opening a model with everything computed
# from it; scenes (glTF, FBX, Collada, B3D) through assimp. Needs glint_shot and glint_character;
# OpenMesh (polygon helpers), nlohmann-json and assimp. No Qt, no VTK.
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)

glint_core_room(io
  SOURCES
    src/atomic_file.cpp
    src/document_check.cpp
    src/file_set.cpp
    src/mesh_io.cpp
    src/mesh_report.cpp
    src/mesh_sequence.cpp
    src/obj_parse.cpp
    src/off_parse.cpp
    src/open_model.cpp
    src/ply_parse.cpp
    src/polygon_soup.cpp
    src/polygon_triangulation.cpp
    src/reader_errors.cpp
    src/scene_import.cpp
    src/sha256.cpp
    src/sidecar.cpp
    src/stl_parse.cpp
    src/text_scan.cpp
  LINKS PUBLIC glint::shot glint::character
  PRIVATE OpenMeshCore nlohmann_json::nlohmann_json assimp::assimp)

# glint::core: every room of the core, for the renderer, Studio, the CLI and the tests.
add_library(glint_core INTERFACE)
add_library(glint::core ALIAS glint_core)
target_link_libraries(glint_core INTERFACE glint::io)
