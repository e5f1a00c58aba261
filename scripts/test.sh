#!/usr/bin/env bash
# Installs the dependencies, builds JointMesh and runs the whole test suite.
# Usage: scripts/test.sh [build-dir]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

bash "$here/scripts/install-deps.sh"
# Layering, clang-format and size rules (JOINTMESH_SKIP_SIZE_CHECK=1 skips the size limits).
bash "$here/scripts/check-style.sh"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --parallel "$(nproc)"
ctest --test-dir "$build" --output-on-failure --timeout 900
