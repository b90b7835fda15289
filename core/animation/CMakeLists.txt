# glint_animation: keys, tracks and their interpolation, the timeline. GLM only: no mesh, no Qt,
# no VTK. The document (core/highlights) holds its tracks; evaluation of a track lives here.
find_package(glm REQUIRED)

glint_core_room(animation
  SOURCES
    src/interpolation.cpp
    src/orbit.cpp
    src/track.cpp
  LINKS PUBLIC glm::glm)
