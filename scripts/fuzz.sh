#!/usr/bin/env bash
# Runs the libFuzzer harnesses (Testing/Fuzz) for a bounded time each: scripts/fuzz.sh [SECONDS] (default 60),
# or for a fixed number of inputs from a fixed seed: scripts/fuzz.sh --runs N (repeatable for the LP reader).
# Builds the VTK-free core with clang (coverage + ASan + UBSan) in build-fuzz/, fuzzes from a copy of the
# committed seed corpus (Testing/Fuzz/corpus/<harness>), and, should a harness crash, copies the crashing
# input into Testing/Fuzz/regressions/<harness>/ and fails: fix the cause, keep the file (ctest replays it).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ "${1:-}" = "--runs" ]; then
  budget=(-runs="${2:?--runs needs a number}" -seed=1)
  what="${2} inputs (seed 1)"
else
  budget=(-max_total_time="${1:-60}")
  what="${1:-60} s"
fi
build_dir="${FUZZ_BUILD_DIR:-$here/build-fuzz}"
bash "$here/scripts/install-deps.sh"
if [ ! -f "$build_dir/build.ninja" ]; then
  CC=clang-14 CXX=clang++-14 cmake -G Ninja -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPOLYCUBE_CORE_ONLY=ON -DPOLYCUBE_FUZZ=ON
fi
cmake --build "$build_dir" --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for harness in SurfaceExtraction LPReader; do
  work="$build_dir/fuzz-work/$harness"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp "$here/Testing/Fuzz/corpus/$harness/"* "$work/corpus/"
  echo "fuzz: $harness for $what"
  # -timeout: one input taking over 10 s counts as a hang (a finding too); -rss_limit_mb: so does 4 GB.
  if ! "$build_dir/Testing/Fuzz/fuzz-$harness" "${budget[@]}" -timeout=10 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" > "$work/log.txt" 2>&1; then
    status=1
  fi
  tail -n 12 "$work/log.txt"
  if compgen -G "$work/artifacts/*" > /dev/null; then
    mkdir -p "$here/Testing/Fuzz/regressions/$harness"
    cp "$work/artifacts/"* "$here/Testing/Fuzz/regressions/$harness/"
    echo "fuzz: $harness found inputs it fails on; copied to Testing/Fuzz/regressions/$harness/ (see $work/log.txt)"
    status=1
  fi
done
exit $status
