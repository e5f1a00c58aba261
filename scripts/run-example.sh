#!/usr/bin/env bash
# The main job: installs the dependencies, builds JointMesh if needed, meshes the bundled dfn128
# network (128 joints) with the ParaView plugin under pvbatch, with its default method
# (Conforming: one node shared on every intersection), and writes out/Mesh.vtp, out/Nodes.vtp,
# out/Intersections.vtp and the picture out/dfn128.png, printing where they are. Extra
# arguments after the two go to Examples/mesh_network.py (e.g. --method paper).
# Usage: scripts/run-example.sh [network.vtp|network.csv] [outdir]   (defaults: dfn128, out/)
# Environment: JOINTMESH_BUILD_DIR (default build/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JOINTMESH_BUILD_DIR:-$here/build}"
network="${1:-$here/Examples/Data/dfn128.vtp}"
outdir="${2:-$here/out}"

bash "$here/scripts/install-deps.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" --target JointMesh --parallel "$(nproc)"
plugin="$(cat "$build/jointmesh-plugin-path.txt")"

# Debian's pvbatch renders through X only (no EGL/OSMesa build): without a display, the
# picture is drawn on a virtual one (Xvfb).
run=()
if [ -z "${DISPLAY:-}" ]; then run=(xvfb-run -a -s "-screen 0 1400x1000x24 -noreset"); fi
# -noreset: by default Xvfb resets when a client leaves and drops one that connects meanwhile
# ("bad X server connection", see Testing/Python/RunOnXvfb.py). Should it still happen, that
# failure only is retried, twice.
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3; do
  if "${run[@]}" pvbatch "$here/Examples/mesh_network.py" --plugin "$plugin" "${@:3}" "$network" "$outdir" \
      2>&1 | tee "$log"; then
    exit 0
  fi
  grep -q "bad X server connection" "$log" || exit 1
  echo "run-example: the X server refused pvbatch (attempt $attempt of 3), retrying" >&2
done
exit 1
