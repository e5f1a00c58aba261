# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15, the Paper method on several ranks: runs TestMPIPaper.py under pvbatch on 1 rank, on
2 ranks twice (round-robin input), on 2 ranks with the input in spatial slabs and on 3 ranks
(oversubscribed on this 2-core machine), and compares the union of the pieces merged by
GlobalNodeIds with the one-rank mesh: the same text dump (points as exact hex floats with their
face, by global id; triangles as global-id triples by global cell id), so the same particles per
face and, the mesh being the one-rank mesh bit for bit, the one-rank invariants. Every rank's run
report must hold the one-rank figures (reduced over ranks)."""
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
p.add_argument("--case", default="dfn128")
a = p.parse_args()
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "TestMPIPaper.py")
runs = [(1, "root", 0), (2, "roundrobin", 0), (2, "roundrobin", 1), (2, "spatial", 0), (3, "roundrobin", 0)]
# Compared exactly with the one-rank report on every rank; the mean (a sum in another order) to 1e-12.
EXACT = ("NumberOfParticles", "NumberOfTriangles", "NumberOfSteps", "MaximumOverlap", "Converged", "ParticleRadius",
         "QualityMinimum", "QualityP01", "MinimumAngle")
failures = []
dumps = {}
reference = None
for ranks, distribution, repeat in runs:
    what = "%d ranks, %s%s" % (ranks, distribution, " (again)" if repeat else "")
    out = os.path.join(a.out, "mpi_paper_%s_np%d_%s_%d" % (a.case, ranks, distribution, repeat))
    os.makedirs(out, exist_ok=True)
    dump, js = os.path.join(out, "union.txt"), os.path.join(out, "result.json")
    for f in (dump, js):
        if os.path.exists(f):
            os.remove(f)
    cmd = [a.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), a.pvbatch, script,
           "--plugin", a.plugin, "--data", a.data, "--out", out, "--case", a.case, "--distribution", distribution,
           "--json", js, "--dump", dump]
    print(" ".join(cmd), flush=True)
    # A rank left waiting at a collective would hang: the timeout turns that into a failure.
    try:
        run = subprocess.run(cmd, timeout=900, env=dict(os.environ, OMP_NUM_THREADS="1"), stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, errors="replace")
    except subprocess.TimeoutExpired:
        failures.append("%s: pvbatch did not end in 900 s" % what)
        continue
    print(run.stdout, flush=True)
    if run.returncode != 0 or not os.path.exists(js):
        failures.append("%s: pvbatch failed (%d)" % (what, run.returncode))
        continue
    result = json.load(open(js))
    if result["failures"]:
        failures.append("%s: %d checks failed" % (what, result["failures"]))
    reports = result["reports"]
    if ranks == 1:
        reference = reports[0]
    elif reference:
        if len(reports) != ranks:
            failures.append("%s: %d reports" % (what, len(reports)))
        for k, rep in enumerate(reports):
            for n in EXACT:
                if rep[n] != reference[n]:
                    failures.append("%s, rank %d: %s %r, one rank %r" % (what, k, n, rep[n], reference[n]))
            if abs(rep["QualityMean"] - reference["QualityMean"]) > 1e-12 * reference["QualityMean"]:
                failures.append("%s, rank %d: QualityMean %r, one rank %r" % (what, k, rep["QualityMean"],
                                                                             reference["QualityMean"]))
            if rep["NumberOfRanks"] != ranks or rep["Rank"] != k:
                failures.append("%s, rank %d: NumberOfRanks %r Rank %r" % (what, k, rep["NumberOfRanks"], rep["Rank"]))
            seconds = rep["RankSecondsRelax"] or []
            if len(seconds) != ranks or max(seconds) != rep["SecondsRelax"]:
                failures.append("%s, rank %d: RankSecondsRelax %r, SecondsRelax %r" % (what, k, seconds,
                                                                                      rep["SecondsRelax"]))
        print("%s: relaxation seconds per rank %s (one rank %s)" % (what, reports[0]["RankSecondsRelax"],
                                                                   reference["SecondsRelax"]), flush=True)
    dumps[(ranks, distribution, repeat)] = dump
one = dumps.get((1, "root", 0))
if not one:
    failures.append("no one-rank mesh to compare with")
for key, dump in dumps.items():
    if one and key != (1, "root", 0) and not filecmp.cmp(one, dump, shallow=False):
        failures.append("%d ranks, %s: the union differs from the one-rank mesh (%s vs %s)" % (key[0], key[1], dump, one))
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
