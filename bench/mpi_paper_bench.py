#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15 benchmark (prints numbers, no pass/fail): the Paper method on dfn128 on 1 and on 2
MPI ranks x 1 OpenMP thread under pvbatch, --repeat times each: every rank's relaxation and
total seconds (the mesher's own wall time, RankSecondsRelax / RankSecondsTotal), its points, and
on several ranks its halo figures (halo particles sent a step on average, bytes sent in all),
then the min and max over the repeats.

  python3 bench/mpi_paper_bench.py --plugin build/.../JointMesh.so --data Examples/Data [--repeat 3]
"""
import argparse
import os
import re
import subprocess

p = argparse.ArgumentParser()
p.add_argument("--mpiexec", default="mpiexec")
p.add_argument("--pvbatch", default="pvbatch")
p.add_argument("--plugin", required=True)
p.add_argument("--data", required=True)
p.add_argument("--case", default="dfn128")
p.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
p.add_argument("--repeat", type=int, default=3)
a = p.parse_args()
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "MPIPaperRun.py")
LINE = re.compile(r"bench-rank (\d+) points (\d+) steps (\d+) seconds-relax ([\d.]+) seconds-total ([\d.]+) "
                  r"relaxation: (.*)")
for ranks in a.ranks:
    relax, total = [], []
    for _ in range(a.repeat):
        cmd = [a.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), a.pvbatch, script,
               "--plugin", a.plugin, "--data", a.data, "--case", a.case]
        run = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
        rows = [LINE.search(ln) for ln in run.stdout.splitlines()]
        rows = [m for m in rows if m]
        if len(rows) != ranks:
            print("ranks %d: no result (exit %d)\n%s" % (ranks, run.returncode, (run.stdout + run.stderr)[-2000:]))
            break
        for m in rows:
            print("paper %s ranks=%d threads=1 rank=%s points=%s steps=%s seconds_relax=%s seconds_total=%s | %s"
                  % (a.case, ranks, m.group(1), m.group(2), m.group(3), m.group(4), m.group(5), m.group(6)),
                  flush=True)
        relax.append(max(float(m.group(4)) for m in rows))
        total.append(max(float(m.group(5)) for m in rows))
    if relax:
        print("paper %s ranks=%d threads=1: slowest rank's relaxation %.2f-%.2f s, total %.2f-%.2f s (min-max of %d runs)"
              % (a.case, ranks, min(relax), max(relax), min(total), max(total), len(relax)), flush=True)
