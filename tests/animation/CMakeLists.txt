# Keys, tracks and their interpolation, on their own: nothing but glint_animation and GoogleTest.
add_executable(glint_animation_tests
  test_interpolation.cpp
  test_paths_on_the_sphere.cpp
)
target_link_libraries(glint_animation_tests PRIVATE glint::animation GTest::gtest_main)
glint_target_defaults(glint_animation_tests)
gtest_discover_tests(glint_animation_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
