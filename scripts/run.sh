#!/usr/bin/env bash
# Sets up the machine, builds Glint and launches Glint Studio on the demo character (CGAL's
# teddy bear) with one highlight placed. Arguments are passed to glint-studio (a model or a
# highlight document to open, --help for the rest); the command-line tool is build/bin/glint.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default

if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run.sh: no display to show Studio on. On a desktop session run this again; on a" >&2
  echo "headless machine, 'xvfb-run -a scripts/run.sh --screenshot studio.png' renders the" >&2
  echo "window once into studio.png, and build/bin/glint is the command-line tool." >&2
  exit 2
fi
exec build/bin/glint-studio "$@"
