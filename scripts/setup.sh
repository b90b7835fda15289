#!/usr/bin/env bash
# Installs every Debian package that Glint's build and tests need, then fetches the test models.
# Idempotent: quiet when everything is already present. Uses sudo when not run as root.
#   scripts/setup.sh [--no-models]
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  # toolchain
  g++ cmake ninja-build make pkg-config clang-format
  # libraries
  qt6-base-dev libqt6opengl6-dev qt6-qpa-plugins libvtk9-dev libopenmesh-dev libglm-dev
  nlohmann-json3-dev libassimp-dev libpng-dev libx11-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev python3-jsonschema
  # headless OpenGL for render and UI tests: Xvfb with Mesa's llvmpipe
  xvfb xauth libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# --no-models: packages only (the fuzzing script needs no test models).
if [ "${1:-}" != --no-models ]; then
  "$root/scripts/fetch-models.sh"
fi
