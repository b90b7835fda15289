find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)
add_subdirectory(support)
add_subdirectory(animation)
add_subdirectory(mesh)
add_subdirectory(character)
add_subdirectory(highlights)
add_subdirectory(shot)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(fuzz)

# The core's rooms include one way (tests/architecture/check_rooms.py).
add_test(NAME CoreRooms.IncludesPointDown
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_rooms.py
                 ${PROJECT_SOURCE_DIR}/core)
add_test(NAME CoreRooms.TheCheckFindsBreaks
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_rooms.py --self-test)
# Every Studio test function is a CTest entry (tests/architecture/check_ui_tests_listed.py).
add_test(NAME StudioTests.EveryFunctionIsListed
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_ui_tests_listed.py)
set_tests_properties(CoreRooms.IncludesPointDown CoreRooms.TheCheckFindsBreaks
                     StudioTests.EveryFunctionIsListed PROPERTIES LABELS unit)
if(TARGET glint_render)
  add_subdirectory(render)
endif()
if(TARGET glint_ui)
  add_subdirectory(ui)
endif()
if(GLINT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
