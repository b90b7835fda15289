# What a character holds beside its triangles, on its own: glint_character and GoogleTest.
add_executable(glint_character_tests
  test_clip_poses.cpp
  test_scene_contents.cpp
)
target_link_libraries(glint_character_tests PRIVATE glint::character GTest::gtest_main)
glint_target_defaults(glint_character_tests)
gtest_discover_tests(glint_character_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
