#!/usr/bin/env bash
# Fuzzes Glint's parsers with libFuzzer under AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/fuzz.sh [TARGET|all] [SECONDS]     (default: all targets, 60 s each)
# Targets: off obj ply stl sidecar png. Inputs the fuzzer finds interesting go to
# build-fuzz/corpus/TARGET (seeded from tests/fuzz/corpus/TARGET, which stays as it is); a crash
# or a refused invariant writes build-fuzz/artifacts/TARGET/crash-* and stops with status 1.
# Copy a finding into tests/data/repro/ and fix it: the test suite replays that folder.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
target=${1:-all}
seconds=${2:-60}
targets=(off obj ply stl sidecar png)
if [ "$target" != all ]; then
  if [[ ! " ${targets[*]} " == *" $target "* ]]; then
    echo "fuzz.sh: unknown target '$target' (expected one of: ${targets[*]} all)" >&2
    exit 2
  fi
  targets=("$target")
fi

if ! command -v clang++ >/dev/null; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang libomp-dev >/dev/null
fi
scripts/setup.sh --no-models

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${targets[@]/#/fuzz_}"

status=0
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  artifacts=build-fuzz/artifacts/$t/
  mkdir -p "$corpus" "$artifacts"
  echo "fuzz.sh: $t for $seconds s"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    build-fuzz/bin/fuzz_"$t" "$corpus" "tests/fuzz/corpus/$t" \
      -dict="tests/fuzz/dict/$t.dict" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
      -timeout=10 -artifact_prefix="$artifacts" -print_final_stats=1 2>&1 |
    grep -E "^#[0-9]+ *DONE|stat::number_of_executed_units|stat::peak_rss|ERROR|SUMMARY|fuzz:|Test unit written"; then
    :
  fi
  if ls "$artifacts" 2>/dev/null | grep -q .; then
    echo "fuzz.sh: $t found something: $(ls "$artifacts")" >&2
    status=1
  fi
done
exit $status
