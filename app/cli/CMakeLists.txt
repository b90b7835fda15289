find_package(nlohmann_json 3 REQUIRED)

add_executable(glint
  arguments.cpp
  command_check.cpp
  command_curvature.cpp
  command_info.cpp
  command_pose.cpp
  command_probe.cpp
  json_output.cpp
  main.cpp
  usage.cpp
  view_options.cpp
)
target_link_libraries(glint PRIVATE glint::core nlohmann_json::nlohmann_json)
if(TARGET glint_render)
  target_sources(glint PRIVATE command_keys.cpp command_render.cpp command_render_shot.cpp shot.cpp)
  target_link_libraries(glint PRIVATE glint::render)
  target_compile_definitions(glint PRIVATE GLINT_WITH_RENDER=1)
  vtk_module_autoinit(TARGETS glint MODULES ${VTK_LIBRARIES})
endif()
target_compile_definitions(glint PRIVATE GLINT_VERSION="${PROJECT_VERSION}")
glint_target_defaults(glint)
