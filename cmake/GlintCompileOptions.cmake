# Warnings and sanitizers shared by every Glint target: call glint_target_defaults(TARGET).
function(glint_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  # Nothing reads errno after maths calls; without it sqrt compiles to one instruction.
  target_compile_options(${target} PRIVATE -fno-math-errno)
  if(GLINT_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GLINT_FUZZ)
    # Coverage instrumentation for libFuzzer in every target, so it sees the parsers' branches.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  if(GLINT_SANITIZERS)
    target_compile_options(${target} PRIVATE -fsanitize=${GLINT_SANITIZERS}
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${GLINT_SANITIZERS})
  endif()
endfunction()

# glint_core_room(NAME SOURCES... [LINKS link-args...]): one room of the core, a static library
# glint_NAME (alias glint::NAME) with its public headers in include/glint/NAME and its private
# ones in src; LINKS are passed to target_link_libraries (PUBLIC/PRIVATE keywords included).
function(glint_core_room name)
  cmake_parse_arguments(PARSE_ARGV 1 ROOM "" "" "SOURCES;LINKS")
  add_library(glint_${name} STATIC ${ROOM_SOURCES})
  add_library(glint::${name} ALIAS glint_${name})
  target_include_directories(glint_${name} PUBLIC include PRIVATE src)
  target_link_libraries(glint_${name} ${ROOM_LINKS})
  glint_target_defaults(glint_${name})
endfunction()
