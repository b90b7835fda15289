#!/usr/bin/env bash
# Sets up the machine, checks the formatting, builds Glint (warnings are errors) and runs the
# whole test suite; then builds everything under AddressSanitizer + UndefinedBehaviorSanitizer and
# runs the whole suite again.
#   GLINT_SKIP_SANITIZERS=1   skip the sanitizer pass (a quicker local run)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

scripts/setup.sh

# Render and UI tests need an X display; without one they run under Xvfb (Mesa's llvmpipe).
with_display() {
  if [ -n "${DISPLAY:-}" ]; then
    "$@"
  else
    # -noreset: Xvfb otherwise resets when its last client leaves, and a test starting in that
    # moment is refused ("could not connect to display") while tests come and go two at a time.
    xvfb-run -a -s "-screen 0 1920x1080x24 -nolisten tcp -noreset" "$@"
  fi
}

# CTest runs the tests two at a time; failures are re-run alone with full output.
run_tests() { # preset
  if ! with_display ctest --preset "$1"; then
    echo "test.sh: re-running the failed tests of '$1' one at a time" >&2
    with_display ctest --preset "$1" --rerun-failed -j1 -V
  fi
}

# Formatting: every C++ file as the checked-in .clang-format has it.
if [ -d .git ] || git rev-parse --git-dir >/dev/null 2>&1; then
  git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
else
  find app core tests ui \( -name '*.cpp' -o -name '*.hpp' \) -print0 |
    xargs -0 clang-format --dry-run --Werror
fi

cmake --preset default >/dev/null
cmake --build --preset default
run_tests default

if [ "${GLINT_SKIP_SANITIZERS:-0}" != 1 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  run_tests asan
fi
echo "test.sh: all tests passed"
