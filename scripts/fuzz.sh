#!/usr/bin/env bash
# Builds the libFuzzer targets (Testing/Fuzz: each reader entry point, and validation +
# splitting of decoded polygons) with clang and ASan + UBSan in a build of their own (solver
# only, build-fuzz/), replays every past finding (Testing/Fuzz/regressions/<target>/), then
# fuzzes each target for a fixed number of inputs from a fixed seed (-seed=1, a fresh corpus):
# the same inputs on every machine, so a CI run is reproducible and a machine that is faster or
# slower neither finds more nor less. A time cap of 10 minutes per target stops a slow machine.
# Usage: scripts/fuzz.sh [scale, default 1: multiplies the number of inputs] [build-dir]
# Seeds: Examples/Data, Testing/Data and Testing/BadInput/files (the readers); the example
# networks encoded as polygons (the splitter). A crash, sanitizer report, leak or hang (60 s for
# one input: the sanitizers slow the solver 3-4 times) is saved in <build>/findings/ and the
# script fails naming the target. Once fixed, a finding goes to Testing/Fuzz/regressions/<target>/
# and, where a user could meet it, to the Testing/BadInput catalogue.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scale="${1:-1}"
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
# Inputs per target, about a minute each on a 2-core 2 GHz machine under the sanitizers (the
# file target writes a file per input, the splitter meshes: both are slower).
runs_of() {
  case "$1" in
    fuzz_read_file) echo $((120000 * scale)) ;;
    fuzz_split) echo $((100000 * scale)) ;;
    *) echo $((500000 * scale)) ;;
  esac
}
failed=()
for exe in "$build"/Testing/Fuzz/fuzz_*; do
  name="$(basename "$exe")"
  corpus="$build/corpus/$name"
  rm -rf "$corpus"
  mkdir -p "$corpus" "$build/findings/$name"
  options=(-timeout=60 -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$build/findings/$name/")
  regressions=("$here/Testing/Fuzz/regressions/$name"/*)
  if [ -e "${regressions[0]}" ]; then
    echo "fuzz: $name replays ${#regressions[@]} past finding(s)"
    if ! "$exe" "${options[@]}" "${regressions[@]}" >"$build/findings/$name.replay.log" 2>&1; then
      failed+=("$name")
      tail -40 "$build/findings/$name.replay.log"
      continue
    fi
  fi
  seed="$seeds/read"
  [ "$name" = fuzz_split ] && seed="$seeds/split"
  runs="$(runs_of "$name")"
  echo "fuzz: $name for $runs inputs"
  if ! "$exe" "${options[@]}" -seed=1 -runs="$runs" -max_total_time=600 -print_final_stats=1 \
      "$corpus" "$seed" >"$build/findings/$name.log" 2>&1; then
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
echo "fuzz: no finding in $(ls "$build"/Testing/Fuzz/fuzz_* | wc -l) targets (seed 1, scale $scale)"
