# core/highlights: halfway vectors, maxima against closed forms and brute force, projectors,
# Anjyo's operators, the solver.
glint_core_tests(glint_highlights_tests
  test_anjyo.cpp
  test_halfway.cpp
  test_highlight_solver.cpp
  test_maximal_intensity.cpp
  test_maxima_nearest.cpp
  test_maxima_lit_and_seen.cpp
  test_projector.cpp
  test_silhouette_chains.cpp
)
