#!/usr/bin/env bash
# The solver and its unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (no ParaView):
# RelWithDebInfo into build-sanitize, then every test labelled "solver", halting on the first
# finding. Usage: scripts/sanitize.sh [build-dir] [jobs]   (default: build-sanitize, nproc)
# Tests labelled "sanitize-skip" (none today) would be left out: they are too slow under ASan.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build-sanitize}"
jobs="${2:-$(nproc)}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DJOINTMESH_ENABLE_PARAVIEW=OFF -DJOINTMESH_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" --parallel "$jobs"
# detect_leaks=0: leak checking is not part of this job (not yet run clean); halt on the rest.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=0:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir "$build" --output-on-failure -L solver -LE sanitize-skip -j "$jobs" --timeout 1800
