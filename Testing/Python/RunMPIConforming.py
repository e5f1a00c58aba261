# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15: runs TestMPIConforming.py under pvbatch on 1, 2 and 3 MPI ranks (3 oversubscribed
on this 2-core machine), the input all on rank 0, round-robin, in spatial slabs and through
ParaView's Redistribute DataSet, and compares the union of the pieces merged by GlobalNodeIds
with the one-rank mesh: the same text dump (points as exact hex floats by global id, triangles
as global-id triples by global cell id). Every rank's run report must hold the one-rank figures
(reduced over ranks), its own Rank* figures combining to them.

With --fail-joint ID it runs 2 and 3 ranks with that joint made to fail on its owner rank
(JOINTMESH_FAIL_JOINT_FOR_TESTING): every rank must end, output nothing and print the error
naming the failing rank and the joint."""
import json
import os

import mpi_runs

p = mpi_runs.parser("--pvbatch")
p.add_argument("--case", required=True)
p.add_argument("--radius", required=True)
p.add_argument("--fail-joint", type=int, help="make this joint fail on its owner rank (the failure test)")
a = p.parse_args()
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "TestMPIConforming.py")
tag = a.case.replace(":", "")
failures = []
runs = [(1, "root"), (2, "root"), (2, "roundrobin"), (3, "roundrobin"), (2, "spatial"), (3, "redistribute")]
if a.fail_joint is not None:
    runs = [(2, "roundrobin"), (3, "spatial")]
# Compared exactly with the one-rank report on every rank: counts, minima, maxima and the
# percentile (a selection); the mean (a sum in another order) to 1e-12.
EXACT = ("NumberOfParticles", "NumberOfTriangles", "NumberOfSteps", "MaximumOverlap", "QualityMinimum",
         "QualityP01", "MinimumAngle", "TrianglesUnder20Degrees", "TrianglesUnder10Degrees",
         "NumberOfIntersectionLines", "NumberOfIntersectionNodes", "NumberOfSmallFeatures",
         "SmallAngleFeatures", "SmallSizeFeatures", "TrianglesUnder25Degrees", "TrianglesUnder25Explained",
         "TrianglesUnder25Unexplained")


def check_reports(ranks, distribution, reports, reference):
    """The reduced figures of every rank against the one-rank report; the Rank* figures combine to
    them. Returns the failures."""
    what = "%d ranks, %s" % (ranks, distribution)
    bad = mpi_runs.check_reports(what, ranks, reports, reference, EXACT, "RankSecondsTotal")
    if len(reports) != ranks:
        return bad
    if ranks > 1:
        own = lambda n: [rep["Rank" + n] for rep in reports]  # noqa: E731
        combined = {"NumberOfTriangles": sum(own("NumberOfTriangles")), "QualityMinimum": min(own("QualityMinimum")),
                    "MinimumAngle": min(own("MinimumAngle")), "NumberOfSteps": max(own("NumberOfSteps")),
                    "TrianglesUnder20Degrees": sum(own("TrianglesUnder20Degrees")),
                    "NumberOfIntersectionLines": sum(own("NumberOfIntersectionLines"))}
        for n, v in combined.items():
            if v != reference[n]:
                bad.append("%s: the ranks' own %s combine to %r, one rank %r" % (what, n, v, reference[n]))
    return bad


def check_failure(ranks, distribution, output):
    """Every rank printed the agreed error naming the one failing rank and the joint."""
    bad = []
    expected = "joint %d: failed on purpose" % a.fail_joint
    for k in range(ranks):
        lines = [ln for ln in output.splitlines() if "[pvbatch.%d " % k in ln and "meshing failed on rank" in ln]
        if not any(expected in ln and "; on rank" not in ln for ln in lines):
            bad.append("%d ranks, %s: rank %d did not report '%s'" % (ranks, distribution, k, expected))
    return bad


dumps = {}
reference_report = None
for ranks, distribution in runs:
    out = os.path.join(a.out, "mpi_conforming_%s_np%d_%s%s" % (tag, ranks, distribution,
                                                              "_fail" if a.fail_joint is not None else ""))
    dump, js = mpi_runs.fresh_files(out, "union.txt", "result.json")
    cmd = mpi_runs.mpiexec(a, ranks, a.pvbatch, script, "--plugin", a.plugin, "--data", a.data, "--out", out,
                           "--case", a.case, "--radius", a.radius, "--distribution", distribution, "--json", js,
                           "--dump", dump)
    env = mpi_runs.environment()
    if a.fail_joint is not None:
        cmd += ["--expect-failure"]
        env["JOINTMESH_FAIL_JOINT_FOR_TESTING"] = str(a.fail_joint)
    run = mpi_runs.run(cmd, 600, env)
    if run is None:
        failures.append("%d ranks, %s: pvbatch did not end in 600 s" % (ranks, distribution))
        continue
    if run.returncode != 0 or not os.path.exists(js):
        failures.append("%d ranks, %s: pvbatch failed (%d)" % (ranks, distribution, run.returncode))
        continue
    result = json.load(open(js))
    print(result, flush=True)
    if result["failures"]:
        failures.append("%d ranks, %s: %d checks failed" % (ranks, distribution, result["failures"]))
    if a.fail_joint is not None:
        failures += check_failure(ranks, distribution, run.stdout)
        continue
    if ranks == 1:
        reference_report = result["reports"][0]
    elif reference_report:
        failures += check_reports(ranks, distribution, result["reports"], reference_report)
    dumps[(ranks, distribution)] = dump
if a.fail_joint is None:
    failures += mpi_runs.compare_dumps(dumps, (1, "root"), lambda key: "%d ranks, %s" % key)
mpi_runs.finish(failures)
