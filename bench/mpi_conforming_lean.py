#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15's memory and speed-up figures in a plain VTK application (prints numbers, no
pass/fail): bench/BenchMPIConforming under mpiexec on 1 and 2 ranks x 1 OpenMP thread, each run
`--repeat` times. Prints every run's summary line, then one line with the min-max of the
one-rank bytes per node (whole process), of the per-rank peak at 2 ranks over the one-rank peak
(whole process, and above the resident set before the update),
and of the speed-up (slowest rank's update wall time) and the CPU seconds a rank.

  python3 bench/mpi_conforming_lean.py --bench build/bench/BenchMPIConforming \\
      [--case hexagons:1800] [--radius 0.04] [--repeat 3]
"""
import argparse
import os
import re
import subprocess

p = argparse.ArgumentParser()
p.add_argument("--mpiexec", default="mpiexec")
p.add_argument("--bench", required=True)
p.add_argument("--case", default="hexagons:1800")
p.add_argument("--radius", default="0.04")
p.add_argument("--repeat", type=int, default=1)
a = p.parse_args()

runs = {1: [], 2: []}
for _ in range(a.repeat):
    for ranks in (1, 2):
        cmd = [a.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), a.bench, a.case, a.radius]
        out = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
        line = next((l for l in out.stdout.splitlines() if l.startswith("summary:")), None)
        if not line:
            print("ranks %d: no summary (exit %d)\n%s" % (ranks, out.returncode, (out.stdout + out.stderr)[-2000:]))
            continue
        print(line, flush=True)
        fig = {k: float(v) for k, v in re.findall(r"([\w/()-]+)=([\d.]+)(?=\s|$)", line)}
        runs[ranks].append(fig)


def span(values, fmt="%.2f"):
    return (fmt + "-" + fmt) % (min(values), max(values)) if values else "?"


one, two = runs[1], runs[2]
if one and two:
    bytes_node = [r["bytes/node(whole-process)"] for r in one]
    ratio = [t["max-peak-rss-MB"] / o["max-peak-rss-MB"] for o in one for t in two]
    above = [t["max-above-baseline-MB"] / o["max-above-baseline-MB"] for o in one for t in two]
    speedup = [o["slowest-update-s"] / t["slowest-update-s"] for o in one for t in two]
    print("lean %s r=%s: 1 rank %s bytes/node (whole process), 2 ranks peak/1-rank peak %s (whole process), %s "
          "(above the baseline), speed-up %s, CPU s a rank %s (1 rank) %s (2 ranks, the larger)" % (
              a.case, a.radius, span(bytes_node, "%.0f"), span(ratio), span(above), span(speedup),
              span([r["max-cpu-s"] for r in one]), span([r["max-cpu-s"] for r in two])), flush=True)
