# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs TestMPI.py under pvbatch with 1 and with 2 MPI ranks and compares: the same node and
triangle counts and bounds, and the Paper method meshed on both ranks (NumberOfRanks 2)."""
import json
import os
import subprocess

import mpi_runs

p = mpi_runs.parser("--pvbatch")
p.add_argument("--case", default="three_orthogonal")
a = p.parse_args()
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "TestMPI.py")
os.makedirs(a.out, exist_ok=True)
results = {}
for ranks in (1, 2):
    (out,) = mpi_runs.fresh_files(a.out, "mpi_%s_np%d.json" % (a.case, ranks))
    cmd = mpi_runs.mpiexec(a, ranks, a.pvbatch, script, "--plugin", a.plugin, "--data", a.data, "--case", a.case,
                           "--json", out)
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, timeout=600, env=mpi_runs.environment())
    results[ranks] = json.load(open(out))
one, two = results[1], results[2]
failures = []
if two["ranks"] != 2:
    failures.append("pvbatch did not run on 2 ranks: %s" % two["ranks"])
if two["meshed_on_ranks"] != 2:
    failures.append("Paper with 2 ranks: NumberOfRanks %s, not 2 (every rank meshes its share)" % two["meshed_on_ranks"])
for key in ("input_cells", "mesh_points", "mesh_triangles", "nodes_vertices"):
    if one[key] != two[key] or one[key] <= 0:
        failures.append("%s: 1 rank %s, 2 ranks %s" % (key, one[key], two[key]))
if any(abs(x - y) > 1e-9 for x, y in zip(one["bounds"], two["bounds"])):
    failures.append("bounds: %s vs %s" % (one["bounds"], two["bounds"]))
print("1 rank:", one, "\n2 ranks:", two)
mpi_runs.finish(failures)
