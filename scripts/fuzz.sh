#!/usr/bin/env bash
# Builds the libFuzzer targets (Testing/Fuzz: each reader entry point, and validation +
# splitting of decoded polygons) with clang and ASan + UBSan in a build of their own (solver
# only, build-fuzz/), and runs each for a bounded time.
# Usage: scripts/fuzz.sh [seconds per target, default 60] [build-dir, default build-fuzz]
# Seeds: Examples/Data, Testing/Data and Testing/BadInput/files (the readers); the example
# networks encoded as polygons (the splitter). The corpus grows in <build>/corpus/<target>; a
# crash, sanitizer report, leak or hang (60 s for one input: the sanitizers slow the solver 3-4
# times) is saved in <build>/findings/ and the script fails naming the target. Each finding
# becomes a Testing/BadInput entry once fixed (Testing/Fuzz/findings/ keeps the open ones).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="${2:-$here/build-fuzz}"

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DJOINTMESH_ENABLE_PARAVIEW=OFF -DJOINTMESH_BUILD_TESTING=OFF -DJOINTMESH_BUILD_BENCHMARKS=OFF \
  -DJOINTMESH_BUILD_FUZZERS=ON \
  -DCMAKE_CXX_FLAGS="$sanitize -fsanitize=fuzzer-no-link" -DCMAKE_C_FLAGS="$sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitize" >/dev/null
cmake --build "$build" --parallel 2

seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds/read" "$seeds/split" "$build/findings"
for f in "$here"/Examples/Data/*.csv "$here"/Testing/Data/* "$here"/Testing/BadInput/files/*; do
  [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 65536 ] && cp "$f" "$seeds/read/"
done
# The splitter's seeds: each project CSV of Examples/Data as polygons of raw doubles (the
# decoder of FuzzSplit.cpp: a flags byte, then per joint a mode byte 1 + 2 (n - 3), n vertices).
/usr/bin/python3 - "$seeds/split" "$here"/Examples/Data/*.csv <<'PY'
import os, struct, sys
out = sys.argv[1]
for path in sys.argv[2:]:
    rows = [l.split(",") for l in open(path) if l[0].isdigit()]
    for flags in (0, 1, 9):
        data = bytes([flags])
        for r in rows[:12]:
            xyz = [float(v) for v in r[2:]]
            n = min(len(xyz) // 3, 10)
            data += bytes([1 + 2 * (n - 3)]) + b"".join(struct.pack("<d", v) for v in xyz[:3 * n])
        open(os.path.join(out, "%s.%d" % (os.path.basename(path), flags)), "wb").write(data)
PY

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
failed=()
for exe in "$build"/Testing/Fuzz/fuzz_*; do
  name="$(basename "$exe")"
  corpus="$build/corpus/$name"
  mkdir -p "$corpus" "$build/findings/$name"
  seed="$seeds/read"
  [ "$name" = fuzz_split ] && seed="$seeds/split"
  echo "fuzz: $name for $seconds s"
  if ! "$exe" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build/findings/$name/" "$corpus" "$seed" \
      >"$build/findings/$name.log" 2>&1; then
    failed+=("$name")
    tail -40 "$build/findings/$name.log"
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build/findings/$name.log" |
    sed "s/^/fuzz: $name: /" || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FINDINGS in ${failed[*]} (inputs in $build/findings/)"
  exit 1
fi
echo "fuzz: no finding in $(ls "$build"/Testing/Fuzz/fuzz_* | wc -l) targets, $seconds s each"
