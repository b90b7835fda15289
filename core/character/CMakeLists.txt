# glint_character: what a character file holds beyond its triangles — the parts its faces come
# from (mesh, material, node), its skeleton and morph targets, its animation clips — and posing
# it at a time of a clip (node transforms, linear blend skinning). Needs
# glint_mesh and glint_animation. No Qt, no VTK, no file formats (the importers are in core/io).
find_package(OpenMP REQUIRED)

glint_core_room(character
  SOURCES
    src/clip_poses.cpp
    src/rig.cpp
    src/scene_contents.cpp
  LINKS PUBLIC glint::mesh glint::animation PRIVATE OpenMP::OpenMP_CXX)
