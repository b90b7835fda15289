# glint_shot: a highlight document over a shot — its animatable channels, editing keys,
# evaluation at a frame, and the solve tracked along the timeline, on a character's poses.
# Needs glint_highlights and glint_character.
glint_core_room(shot
  SOURCES
    src/document_at_frame.cpp
    src/document_channels.cpp
    src/document_keys.cpp
    src/shot_solver.cpp
  LINKS PUBLIC glint::highlights glint::character)
