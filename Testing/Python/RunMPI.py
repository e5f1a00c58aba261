# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs TestMPI.py under pvbatch with 1 and with 2 MPI ranks and compares: the same node and
triangle counts and bounds, and the Paper method meshed on both ranks (NumberOfRanks 2)."""
import argparse
import json
import os
import subprocess
import sys

p = argparse.ArgumentParser()
p.add_argument("--mpiexec", required=True)
p.add_argument("--pvbatch", required=True)
p.add_argument("--plugin", required=True)
p.add_argument("--data", required=True)
p.add_argument("--out", required=True)
p.add_argument("--case", default="three_orthogonal")
a = p.parse_args()
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "TestMPI.py")
os.makedirs(a.out, exist_ok=True)
results = {}
for ranks in (1, 2):
    out = os.path.join(a.out, "mpi_%s_np%d.json" % (a.case, ranks))
    if os.path.exists(out):
        os.remove(out)
    cmd = [a.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), a.pvbatch, script,
           "--plugin", a.plugin, "--data", a.data, "--case", a.case, "--json", out]
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, timeout=600, env=dict(os.environ, OMP_NUM_THREADS="1"))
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
for f in failures:
    print("FAIL:", f)
print("1 rank:", one, "\n2 ranks:", two)
sys.exit(1 if failures else 0)
