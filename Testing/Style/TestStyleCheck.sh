#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# StyleCheckCatchesViolations: scripts/check-style.sh on a small planted tree (a git work tree
# in a temporary directory) reports each planted violation and nothing else, passes once they
# are gone, honours a size exception and skips the size check on request.
# Usage: TestStyleCheck.sh SOURCE_DIR
set -euo pipefail
src="$(cd "${1:?usage: TestStyleCheck.sh SOURCE_DIR}" && pwd)"
check="$src/scripts/check-style.sh"
tree="$(mktemp -d)"
trap 'rm -rf "$tree"' EXIT
failed=0
expect() {  # expect <label> <extended regexp>: the last output has a matching line
  if grep -qE -- "$2" <<< "$out"; then echo "ok: $1"; else echo "FAIL: $1 (no line matching: $2)"; failed=1; fi
}
expect_not() {
  if grep -qE -- "$2" <<< "$out"; then echo "FAIL: $1 (unexpected line matching: $2)"; failed=1; else echo "ok: $1"; fi
}
run() {  # run <expected status> [env assignments...]
  local want="$1" rc=0
  shift
  out="$(env "$@" JOINTMESH_STYLE_ROOT="$tree" bash "$check" 2>&1)" || rc=$?
  printf '%s\n' "$out" | sed 's/^/    | /'
  if [[ "$want" == fail && $rc -eq 0 ]] || [[ "$want" == pass && $rc -ne 0 ]]; then
    echo "FAIL: check-style.sh exited with $rc, expected to $want"
    failed=1
  fi
}

cd "$tree"
cp "$src/.clang-format" .
mkdir -p Solver/src/mesh Solver/include/jointmesh Filters scripts
: > scripts/size-exceptions.txt

# Clean, formatted files: CGAL in the allowed places, a solver header, a
# filter including its own, public, VTK and export headers.
cat > Solver/src/mesh/Triangulate.cpp << 'CPP'
#include <CGAL/Delaunay_triangulation_2.h>

int Triangulate() { return 0; }
CPP
cat > Solver/src/mesh/Cdt.cpp << 'CPP'
#include <CGAL/Constrained_Delaunay_triangulation_2.h>

int Cdt() { return 0; }
CPP
cat > Solver/include/jointmesh/Api.h << 'CPP'
#pragma once
int Api(int a, int b, int c, int d, int e, int f, int g);
CPP
cat > Filters/vtkGood.h << 'CPP'
#pragma once
#include "JointMeshFiltersModule.h"
CPP
cat > Filters/vtkGood.cxx << 'CPP'
#include "vtkGood.h"

#include "jointmesh/Api.h"
#include "vtkPolyData.h"
CPP
printf 'vtk_module_add_module(JointMesh::Filters CLASSES vtkGood)\n' > Filters/CMakeLists.txt

# The planted violations.
cat > Solver/src/UsesVtk.cpp << 'CPP'
#include <vtkPolyData.h>

int UsesVtk() { return 1; }
CPP
cat > Solver/src/UsesCgal.cpp << 'CPP'
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

int UsesCgal() { return 2; }
CPP
mkdir -p Solver/src/paper Solver/src/core
printf '#include "conforming/MeshConforming.h"\n' > Solver/src/paper/UsesConforming.cpp
printf '#include "geometry/Grid2.h"\n' > Solver/src/core/UsesGeometry.h
printf 'int  Ugly( ){return 3;}\n' > Solver/src/Ugly.cpp
{
  echo 'int Long(int x) {'
  for i in $(seq 1 198); do echo "  x += $i;"; done
  echo '  return x;'
  echo '}'
} > Solver/src/Long.cpp
cat > Solver/src/Wide.cpp << 'CPP'
int Wide(int a, int b, int c, int d, int e, int f, int g, int h) { return a + b + c + d + e + f + g + h; }
CPP
cat > Filters/vtkPrivate.cxx << 'CPP'
#include "NeighbourList.h"

#include <CGAL/Polygon_2.h>
CPP
printf 'target_include_directories(Filters PRIVATE ../Solver/src)\n' > Filters/CMakeLists.txt
git init -q . && git add -A

run fail
expect "VTK include in Solver" '^check-style: vtk-include: Solver/src/UsesVtk.cpp:1: '
expect "CGAL include outside the allowed files" '^check-style: cgal-include: Solver/src/UsesCgal.cpp:1: '
expect "CGAL include in Filters" '^check-style: cgal-include: Filters/vtkPrivate.cxx:3: '
expect "private solver header in Filters" '^check-style: filters-include: Filters/vtkPrivate.cxx:1: "NeighbourList.h"'
expect "Filters/CMakeLists.txt names Solver/src" '^check-style: filters-cmake: Filters/CMakeLists.txt:1: '
expect "paper includes conforming" '^check-style: layers: Solver/src/paper/UsesConforming.cpp:1: the paper wing includes "conforming/MeshConforming.h"'
expect "core includes geometry" '^check-style: layers: Solver/src/core/UsesGeometry.h:1: the core wing includes "geometry/Grid2.h"'
expect "badly formatted file" '^check-style: clang-format: Solver/src/Ugly.cpp: not clang-formatted'
expect "200-line function" '^check-style: size: Solver/src/Long.cpp:1: function Long: 201 lines'
expect "8 parameters" '^check-style: size: Solver/src/Wide.cpp:1: function Wide: 8 parameters'
expect "summary" '^check-style: FAILED: 10 violation\(s\)'
expect_not "allowed CGAL includes" 'cgal-include: Solver/src/(mesh/Triangulate|mesh/Cdt)\.cpp'
expect_not "allowed Filters includes" 'filters-include: Filters/vtkGood'
expect_not "formatted files" 'clang-format: .*(Long|Wide|UsesVtk|UsesCgal|vtkPrivate|Triangulate|Cdt|Api|vtkGood)'
expect_not "7 parameters are allowed" 'function Api'

run fail JOINTMESH_SKIP_SIZE_CHECK=1
expect "size check skipped on request" '^check-style: warning: size check skipped'
expect_not "no size violation when skipped" '^check-style: size:'

# Remove the planted violations but the long function, and excuse it.
git rm -qf Solver/src/paper/UsesConforming.cpp Solver/src/core/UsesGeometry.h Solver/src/UsesVtk.cpp Solver/src/UsesCgal.cpp Solver/src/Ugly.cpp Solver/src/Wide.cpp Filters/vtkPrivate.cxx
printf 'vtk_module_add_module(JointMesh::Filters CLASSES vtkGood)\n' > Filters/CMakeLists.txt
printf 'Solver/src/Long.cpp:Long  planted by the test\n' > scripts/size-exceptions.txt
run pass
expect "exception honoured" '^check-style: size exception honoured: Solver/src/Long.cpp:Long'
expect "OK line" '^check-style: OK '

if [[ $failed -ne 0 ]]; then
  echo "StyleCheckCatchesViolations: FAILED"
  exit 1
fi
echo "StyleCheckCatchesViolations: every planted violation reported"
