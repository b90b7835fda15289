# glint_ui: the Qt6 widgets of Glint Studio. Qt6 + glint_render + glint_core. Debian's VTK Qt
# module is built against Qt5 and is never linked: viewport/vtk_viewport.cpp is the bridge.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)

set(CMAKE_AUTOMOC ON)

add_library(glint_ui STATIC
  commands/document_commands.cpp
  compare/compare_view.cpp
  compare/coverage.cpp
  document/autosave.cpp
  document/mesh_loader.cpp
  document/scene_controller.cpp
  document/studio_document.cpp
  document/texture_store.cpp
  main_window.cpp
  painter/brush.cpp
  painter/texture_canvas.cpp
  painter/texture_painter.cpp
  panels/layers_panel.cpp
  panels/properties_panel.cpp
  panels/scene_panel.cpp
  panels/texture_library_panel.cpp
  panels/widgets.cpp
  theme.cpp
  timeline/curve_view.cpp
  timeline/dope_sheet.cpp
  timeline/key_context.cpp
  timeline/timeline_panel.cpp
  viewport/light_gizmo.cpp
  viewport/projector_gizmo.cpp
  viewport/region_overlay.cpp
  viewport/studio_viewport.cpp
  viewport/tools/camera_drag.cpp
  viewport/tools/document_edit.cpp
  viewport/tools/light_drag.cpp
  viewport/tools/projector_drag.cpp
  viewport/tools/region_stroke.cpp
  viewport/tools/texture_stroke.cpp
  viewport/viewport_overlay.cpp
  viewport/vtk_viewport.cpp
)
add_library(glint::ui ALIAS glint_ui)
target_include_directories(glint_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_ui PUBLIC glint::render glint::core
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
target_compile_definitions(glint_ui PUBLIC
  GLINT_VERSION="${PROJECT_VERSION}"
  GLINT_DEMO_MODEL="${GLINT_MODELS_DIR}/cgal/bear.off")
glint_target_defaults(glint_ui)
vtk_module_autoinit(TARGETS glint_ui MODULES ${VTK_LIBRARIES})

add_executable(glint-studio ${PROJECT_SOURCE_DIR}/app/studio/main.cpp)
target_link_libraries(glint-studio PRIVATE glint::ui)
glint_target_defaults(glint-studio)
vtk_module_autoinit(TARGETS glint-studio MODULES ${VTK_LIBRARIES})
