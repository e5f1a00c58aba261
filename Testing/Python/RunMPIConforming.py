# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15: runs TestMPIConforming.py under pvbatch on 1, 2 and 3 MPI ranks (3 oversubscribed
on this 2-core machine), the input all on rank 0 and round-robin, and compares the union of the
pieces merged by GlobalNodeIds with the one-rank mesh: the same text dump (points as exact hex
floats by global id, triangles as global-id triples by global cell id)."""
import argparse
import filecmp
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
p.add_argument("--case", required=True)
p.add_argument("--radius", required=True)
a = p.parse_args()
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "TestMPIConforming.py")
tag = a.case.replace(":", "")
failures = []
runs = [(1, "root"), (2, "root"), (2, "roundrobin"), (3, "roundrobin")]
dumps = {}
for ranks, distribution in runs:
    out = os.path.join(a.out, "mpi_conforming_%s_np%d_%s" % (tag, ranks, distribution))
    os.makedirs(out, exist_ok=True)
    dump, js = os.path.join(out, "union.txt"), os.path.join(out, "result.json")
    for f in (dump, js):
        if os.path.exists(f):
            os.remove(f)
    cmd = [a.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), a.pvbatch, script,
           "--plugin", a.plugin, "--data", a.data, "--out", out, "--case", a.case, "--radius", a.radius,
           "--distribution", distribution, "--json", js, "--dump", dump]
    print(" ".join(cmd), flush=True)
    rc = subprocess.run(cmd, timeout=900, env=dict(os.environ, OMP_NUM_THREADS="1")).returncode
    if rc != 0 or not os.path.exists(js):
        failures.append("%d ranks, %s: pvbatch failed (%d)" % (ranks, distribution, rc))
        continue
    result = json.load(open(js))
    print(result, flush=True)
    if result["failures"]:
        failures.append("%d ranks, %s: %d checks failed" % (ranks, distribution, result["failures"]))
    dumps[(ranks, distribution)] = dump
reference = dumps.get((1, "root"))
for key, dump in dumps.items():
    if reference and key != (1, "root") and not filecmp.cmp(reference, dump, shallow=False):
        failures.append("%d ranks, %s: the union differs from the one-rank mesh (%s vs %s)"
                        % (key[0], key[1], dump, reference))
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
