# glint_animation: keys, tracks and their interpolation, the timeline. GLM only: no mesh, no Qt,
# no VTK. The document (core/geometry) holds its tracks; evaluation of a track lives here.
find_package(glm REQUIRED)

add_library(glint_animation STATIC
  src/interpolation.cpp
  src/orbit.cpp
  src/track.cpp
)
add_library(glint::animation ALIAS glint_animation)
target_include_directories(glint_animation PUBLIC include PRIVATE src)
target_link_libraries(glint_animation PUBLIC glm::glm)
glint_target_defaults(glint_animation)
