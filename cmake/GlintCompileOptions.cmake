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
