# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15, the Paper method on several ranks: runs TestMPIPaper.py under pvbatch on 1 rank, on
2 ranks twice (round-robin input), on 2 ranks with the input in spatial slabs and on 3 ranks
(oversubscribed on this 2-core machine), and compares the union of the pieces merged by
GlobalNodeIds with the one-rank mesh: the same text dump (points as exact hex floats with their
face, by global id; triangles as global-id triples by global cell id), so the same particles per
face and, the mesh being the one-rank mesh bit for bit, the one-rank invariants. Every rank's run
report must hold the one-rank figures (reduced over ranks)."""
import json
import os

import mpi_runs

p = mpi_runs.parser("--pvbatch")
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
    dump, js = mpi_runs.fresh_files(out, "union.txt", "result.json")
    cmd = mpi_runs.mpiexec(a, ranks, a.pvbatch, script, "--plugin", a.plugin, "--data", a.data, "--out", out,
                           "--case", a.case, "--distribution", distribution, "--json", js, "--dump", dump)
    run = mpi_runs.run(cmd, 900)
    if run is None:
        failures.append("%s: pvbatch did not end in 900 s" % what)
        continue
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
        failures += mpi_runs.check_reports(what, ranks, reports, reference, EXACT, "RankSecondsRelax")
        print("%s: relaxation seconds per rank %s (one rank %s)" % (what, reports[0]["RankSecondsRelax"],
                                                                   reference["SecondsRelax"]), flush=True)
    dumps[(ranks, distribution, repeat)] = dump
failures += mpi_runs.compare_dumps(dumps, (1, "root", 0), lambda key: "%d ranks, %s" % key[:2])
mpi_runs.finish(failures)
