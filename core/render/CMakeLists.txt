# glint_render: the VTK toon renderer (VTK + glint_core, no Qt).
find_package(X11 REQUIRED)
find_package(PNG REQUIRED)

# The GLSL snippets in resources/shaders become string constants compiled into the library.
set(GLINT_SHADERS
  ${PROJECT_SOURCE_DIR}/resources/shaders/toon_vertex_dec.glsl
  ${PROJECT_SOURCE_DIR}/resources/shaders/toon_vertex_impl.glsl
  ${PROJECT_SOURCE_DIR}/resources/shaders/toon_fragment_dec.glsl
  ${PROJECT_SOURCE_DIR}/resources/shaders/toon_fragment_impl.glsl
  ${PROJECT_SOURCE_DIR}/resources/shaders/silhouette_line_geometry.glsl
  ${PROJECT_SOURCE_DIR}/resources/shaders/silhouette_line_fragment_dec.glsl
  ${PROJECT_SOURCE_DIR}/resources/shaders/silhouette_line_fragment_impl.glsl)
set(GLINT_SHADER_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp)
string(REPLACE ";" "|" GLINT_SHADER_LIST "${GLINT_SHADERS}")
add_custom_command(
  OUTPUT ${GLINT_SHADER_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${GLINT_SHADER_SOURCE} "-DSHADERS=${GLINT_SHADER_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${GLINT_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(glint_render STATIC
  src/camera_navigation.cpp
  src/camera_setup.cpp
  src/display.cpp
  src/document_layers.cpp
  src/highlight_textures.cpp
  src/image.cpp
  src/offscreen_window.cpp
  src/polydata.cpp
  src/shot_scene.cpp
  src/toon_renderer.cpp
  ${GLINT_SHADER_SOURCE}
)
add_library(glint::render ALIAS glint_render)
target_include_directories(glint_render PUBLIC include PRIVATE src)
target_link_libraries(glint_render PUBLIC glint::core ${VTK_LIBRARIES} PRIVATE X11::X11 PNG::PNG)
glint_target_defaults(glint_render)
vtk_module_autoinit(TARGETS glint_render MODULES ${VTK_LIBRARIES})
