#!/usr/bin/env bash
# Rewrites the Studio screenshots in docs/images by driving the real window the way an artist
# would (tests/ui/test_studio.cpp, documentationScreenshots). Look at every image before
# committing it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default --target glint_ui_tests
run=()
[ -n "${DISPLAY:-}" ] || run=(xvfb-run -a -s "-screen 0 1920x1080x24")
GLINT_DOC_SCREENSHOTS="$root/docs/images" QT_QPA_PLATFORM=xcb \
  "${run[@]}" build/bin/glint_ui_tests documentationScreenshots
echo "make-screenshots.sh: wrote docs/images/studio-*.png"
