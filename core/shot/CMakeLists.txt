# glint_shot: a highlight document over a shot — its animatable channels, editing keys,
# evaluation at a frame, and the solve tracked along the timeline, on a character's poses.
# Needs glint_highlights and glint_character; a character's shot may be tracked on a thread.
find_package(Threads REQUIRED)

glint_core_room(shot
  SOURCES
    src/document_at_frame.cpp
    src/document_channels.cpp
    src/document_keys.cpp
    src/background_shot.cpp
    src/shot_solver.cpp
  LINKS PUBLIC glint::highlights glint::character Threads::Threads)
