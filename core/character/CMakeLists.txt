# glint_character: what a character file holds beyond its triangles — the parts its faces come
# from (mesh, material, node), its skeleton and morph targets, its animation clips. Needs
# glint_mesh and glint_animation. No Qt, no VTK, no file formats (the importers are in core/io).
glint_core_room(character
  SOURCES
    src/scene_contents.cpp
  LINKS PUBLIC glint::mesh glint::animation)
