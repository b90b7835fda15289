# glint_highlights: light and highlights on a mesh — halfway vectors, maximal-intensity points,
# projectors, Anjyo's operators, the toon ramp and silhouettes — the highlight document that
# describes them, and the solver that places a document's layers for one light and viewer.
# Needs glint_mesh and glint_animation (the document holds keys); no Qt, no VTK.
find_package(glm REQUIRED)
find_package(OpenMP REQUIRED)

glint_core_room(highlights
  SOURCES
    src/anjyo.cpp
    src/direction_field.cpp
    src/halfway.cpp
    src/highlight_document.cpp
    src/highlight_solver.cpp
    src/maximal_intensity.cpp
    src/maximum_face_solve.cpp
    src/projector.cpp
    src/silhouette_chains.cpp
    src/silhouette_edges.cpp
    src/toon_ramp.cpp
  LINKS PUBLIC glint::mesh glint::animation PRIVATE OpenMP::OpenMP_CXX)
