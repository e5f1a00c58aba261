#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The solver's dependency rule, checked on its #include lines.

    core <- geometry <- {inputs, relax, mesh} <- {paper, conforming} <- the entry
    core, geometry, mesh, the options and result headers <- outputs (file writers)
    core, geometry, mesh, the options and result headers <- volume (tetrahedra, TetGen)

A file of a wing (Solver/src/<wing>/ or Solver/include/jointmesh/<wing>/) may include only
headers of its own wing and of the wings below it; paper and conforming never include each other.
The entry's option and result headers (jointmesh/MeshOptions.h, jointmesh/MeshResult.h) may be
included by paper and conforming, which take options and return results, and by outputs,
which writes results; the entry header
jointmesh/MeshNetwork.h by no wing. Prints one line per violation; exit status 1 if any.
Usage: check-layers.py [--root DIR]
"""
import argparse
import os
import re
import sys

# The wings each wing may include (its own is always allowed).
BELOW = {
    "core": set(),
    "geometry": {"core"},
    "inputs": {"core", "geometry"},
    "relax": {"core", "geometry"},
    "mesh": {"core", "geometry"},
    "paper": {"core", "geometry", "inputs", "relax", "mesh", "options"},
    "conforming": {"core", "geometry", "inputs", "relax", "mesh", "options"},
    # Sits with the entry: writes a MeshResult (never calls MeshNetwork).
    "outputs": {"core", "geometry", "mesh", "options"},
    # Beside paper and conforming: meshes the box around a MeshResult (TetGen only here).
    "volume": {"core", "geometry", "mesh", "options"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def wing_of_file(rel):
    for prefix in ("Solver/src/", "Solver/include/jointmesh/"):
        if rel.startswith(prefix):
            parts = rel[len(prefix):].split("/")
            return parts[0] if len(parts) > 1 else "entry"
    return None


def wing_of_header(header):
    """The wing of an included header, "options" for the entry's options and result, "entry"
    for MeshNetwork.h, None for a header that is not the solver's."""
    path = header[len("jointmesh/"):] if header.startswith("jointmesh/") else header
    parts = path.split("/")
    if len(parts) == 1:
        if path in ("MeshOptions.h", "MeshResult.h"):
            return "options"
        if path == "MeshNetwork.h":
            return "entry"
        return None
    return parts[0] if parts[0] in BELOW else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(__file__), ".."))
    root = os.path.abspath(parser.parse_args().root)
    violations = 0
    for base in ("Solver/src", "Solver/include/jointmesh"):
        for dirpath, _, names in os.walk(os.path.join(root, base)):
            for name in sorted(names):
                if not name.endswith((".h", ".cpp")):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, name), root).replace(os.sep, "/")
                wing = wing_of_file(rel)
                if wing not in BELOW:
                    continue  # the entry may include every wing
                with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        other = wing_of_header(m.group(1))
                        if other is None or other == wing or other in BELOW[wing]:
                            continue
                        print(f"layers: {rel}:{number}: the {wing} wing includes \"{m.group(1)}\" "
                              f"({other}); it may include only {', '.join(sorted(BELOW[wing])) or 'nothing'} "
                              "besides its own wing")
                        violations += 1
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main())
