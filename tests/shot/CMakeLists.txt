# core/shot: a document's keys, its evaluation at a frame, the tracked solve along a shot.
glint_core_tests(glint_shot_tests
  test_document_at_frame.cpp
  test_document_keys.cpp
  test_shot_solver.cpp
)
