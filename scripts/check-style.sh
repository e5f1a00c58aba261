#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The layering and style rules of JointMesh; prints one line per violation and exits 1, or one
# OK line. Usage: scripts/check-style.sh   (from any directory)
#
#   - no VTK include in any file under Solver/ (the solver is VTK-free);
#   - CGAL included (by a C/C++ source or header) only in the files of CGAL_ALLOWED; TetGen
#     (tetgen.h) only in Solver/src/volume/;
#   - Filters/ includes only the solver's public headers ("jointmesh/..."), VTK headers, its
#     JointMesh*Module.h export headers and its own files; Filters/CMakeLists.txt does not name
#     Solver/src;
#   - the solver's wings include only their own and the wings below them (scripts/check-layers.py:
#     core <- geometry <- {inputs, relax, mesh} <- {paper, conforming} <- the entry);
#   - every git-tracked *.cpp, *.cxx, *.h is clang-formatted (.clang-format; clang-format 14);
#   - the size limits of scripts/check-size.py (files under Solver/ <= 500 lines, functions <=
#     150 lines and <= 7 parameters; exceptions in scripts/size-exceptions.txt).
#
# Environment: JOINTMESH_STYLE_ROOT checks that tree instead of this repository (the test
# StyleCheckCatchesViolations plants violations in one); JOINTMESH_SKIP_SIZE_CHECK=1 skips the
# size check with a warning (default: enforced).
set -euo pipefail

# Files that may include CGAL (globs from the root; `*` also matches `/`): CGAL compiles slowly
# and is GPL, so it stays in these corners.
CGAL_ALLOWED=(
  'Solver/src/geometry/ExactPredicates.cpp'
  'Solver/src/mesh/*'
  'bench/BenchCgalMesher.cpp'
)

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "${JOINTMESH_STYLE_ROOT:-$here/..}" && pwd)"
cd "$root"

failures=0
fail() {
  echo "check-style: $*"
  failures=$((failures + 1))
}

# The files of the tree, one per line, relative to the root: git's (tracked and new, not
# ignored) in a git work tree, else every file but .git and build directories.
list_files() {
  if git -C "$root" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    git -C "$root" ls-files --cached --others --exclude-standard
  else
    find . -type d \( -name .git -o -name 'build*' \) -prune -o -type f -print | sed 's|^\./||' | sort
  fi
}
mapfile -t files < <(list_files)
# git ls-files lists files deleted from the work tree but not from the index: skip those.
existing=()
for f in "${files[@]}"; do [[ -f "$f" ]] && existing+=("$f"); done
files=("${existing[@]}")

is_cgal_allowed() {
  local f="$1" pattern
  for pattern in "${CGAL_ALLOWED[@]}"; do
    # shellcheck disable=SC2053  # the pattern is a glob on purpose
    [[ "$f" == $pattern ]] && return 0
  done
  return 1
}

# Files that may include TetGen (tetgen.h, AGPL-3.0): the volume wing only.
TETGEN_ALLOWED='Solver/src/volume/*'

# --- includes -------------------------------------------------------------------------------
for f in "${files[@]}"; do
  case "$f" in
    Solver/*)
      while IFS=: read -r line text; do
        fail "vtk-include: $f:$line: the solver must not include VTK: $text"
      done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]vtk' "$f" || true)
      ;;
  esac
  case "$f" in
    *.cpp | *.cxx | *.cc | *.c | *.h | *.hpp | *.hxx | *.txx | *.inl) ;;
    *) continue ;;
  esac
  if ! is_cgal_allowed "$f"; then
    while IFS=: read -r line text; do
      fail "cgal-include: $f:$line: CGAL may be included only by ${CGAL_ALLOWED[*]}: $text"
    done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*<CGAL/' "$f" 2> /dev/null || true)
  fi
  # shellcheck disable=SC2053  # the pattern is a glob on purpose
  if [[ "$f" != $TETGEN_ALLOWED ]]; then
    while IFS=: read -r line text; do
      fail "tetgen-include: $f:$line: TetGen may be included only by $TETGEN_ALLOWED: $text"
    done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]tetgen\.h' "$f" 2> /dev/null || true)
  fi
done

for f in "${files[@]}"; do
  [[ "$f" == Filters/* ]] || continue
  while IFS=: read -r line text; do
    header="$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]*)".*/\1/' <<< "$text")"
    case "$header" in
      jointmesh/* | vtk* | JointMesh*Module.h) continue ;;
    esac
    [[ -f "Filters/$header" ]] && continue
    fail "filters-include: $f:$line: \"$header\" is not a public solver header (jointmesh/...), a VTK" \
      "header, a module export header or a file of Filters/"
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f" || true)
done
if [[ -f Filters/CMakeLists.txt ]]; then
  while IFS=: read -r line text; do
    fail "filters-cmake: Filters/CMakeLists.txt:$line: names the solver's private sources: $text"
  done < <(grep -n 'Solver/src' Filters/CMakeLists.txt || true)
fi

# --- the solver's layers -------------------------------------------------------------------
rc=0
out="$(python3 "$here/check-layers.py" --root "$root")" || rc=$?
before=$failures
while IFS= read -r text; do
  [[ -n "$text" ]] && fail "$text"
done <<< "$out"
if [[ $rc -ne 0 && $failures -eq $before ]]; then
  fail "layers: scripts/check-layers.py failed (exit status $rc)"
fi

# --- clang-format ---------------------------------------------------------------------------
sources=()
for f in "${files[@]}"; do
  case "$f" in *.cpp | *.cxx | *.h) sources+=("$f") ;; esac
done
if ! command -v clang-format > /dev/null; then
  fail "clang-format: clang-format is not installed (scripts/install-deps.sh installs it)"
elif [[ ${#sources[@]} -gt 0 ]]; then
  if ! out="$(clang-format --style=file --dry-run -Werror "${sources[@]}" 2>&1)"; then
    mapfile -t unformatted < <(sed -nE 's/^(.*):[0-9]+:[0-9]+: (error|warning): .*clang-format-violations.*/\1/p' \
      <<< "$out" | sort -u)
    if [[ ${#unformatted[@]} -eq 0 ]]; then
      fail "clang-format: failed: $out"
    fi
    for f in "${unformatted[@]}"; do
      fail "clang-format: $f: not clang-formatted (run: clang-format -i $f)"
    done
  fi
fi

# --- sizes ----------------------------------------------------------------------------------
if [[ "${JOINTMESH_SKIP_SIZE_CHECK:-0}" == 1 ]]; then
  echo "check-style: warning: size check skipped (JOINTMESH_SKIP_SIZE_CHECK=1)"
else
  rc=0
  out="$(python3 "$here/check-size.py" --root "$root")" || rc=$?
  before=$failures
  while IFS= read -r text; do
    case "$text" in
      "size: "*) fail "$text" ;;
      ?*) echo "check-style: $text" ;;
    esac
  done <<< "$out"
  if [[ $rc -ne 0 && $failures -eq $before ]]; then
    fail "size: scripts/check-size.py failed (exit status $rc)"
  fi
fi

if [[ $failures -gt 0 ]]; then
  echo "check-style: FAILED: $failures violation(s) in $root"
  exit 1
fi
echo "check-style: OK (${#files[@]} files, ${#sources[@]} C++ sources in $root)"
