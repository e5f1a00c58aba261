#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15 benchmark (prints numbers, no pass/fail): the Conforming method on 1 and on 2 MPI
ranks x 1 OpenMP thread under pvbatch, on random hexagons (Testing/Python's generator): the
whole network's nodes, the fastest and slowest rank's SecondsTotal (the mesher's own wall time) and every rank's
peak RSS and user CPU seconds (/usr/bin/time, whole pvbatch process: on a loaded machine the
CPU seconds show the work per rank better than the wall seconds), the replicated geometry and
1D discretisation seconds, bytes per output node at one rank, and per rank the bytes per node of
its piece, for the whole process and above an idle pvbatch (same plugin and network, no mesher).

  python3 bench/mpi_conforming_bench.py --pvbatch pvbatch --plugin build/.../JointMesh.so \\
      --data Examples/Data --case hexagons:1800 --radius 0.05 [--ranks 1 2]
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
p.add_argument("--case", default="hexagons:1800")
p.add_argument("--radius", default="0.05")
p.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
a = p.parse_args()
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "MPIConformingRun.py")


def run_pvbatch(ranks, extra):
    cmd = [a.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "/usr/bin/time", "-f",
           "rank-peak-rss-kb %M rank-cpu-s %U", a.pvbatch, script, "--plugin", a.plugin, "--data", a.data, "--case", a.case,
           "--radius", a.radius] + extra
    run = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    return run, run.stdout + run.stderr


for ranks in a.ranks:
    # ParaView's own peak RSS a rank (plugin loaded, network made, no mesher), to subtract.
    _, base_text = run_pvbatch(ranks, ["--baseline"])
    base = [int(x) for x in re.findall(r"rank-peak-rss-kb (\d+)", base_text)]
    run, text = run_pvbatch(ranks, [])
    m = re.search(r"bench-result nodes (\d+) triangles (\d+) rank-seconds ([\d. ]+)", text)
    rss = [int(x) for x in re.findall(r"rank-peak-rss-kb (\d+)", text)]
    cpu = [float(x) for x in re.findall(r"rank-cpu-s ([\d.]+)", text)]
    geometry = re.search(r"geometry-seconds ([\d.]+)", text)
    if not m:
        print("ranks %d: no result (exit %d)\n%s" % (ranks, run.returncode, text[-2000:]))
        continue
    nodes = int(m.group(1))
    seconds = [float(x) for x in m.group(3).split()]
    line = "conforming %s r=%s ranks=%d threads=1 nodes=%d triangles=%s seconds(min,max rank)=%s peakRSS_MB/rank=%s" % (
        a.case, a.radius, ranks, nodes, m.group(2), seconds, [round(k / 1024.0) for k in rss])
    line += " cpu_s/rank(whole pvbatch)=%s geometry+1D_s=%s" % (cpu, geometry.group(1) if geometry else "?")
    if ranks == 1 and rss:
        line += " bytes/node=%.0f" % (rss[0] * 1024.0 / nodes)
    # Per rank: bytes per node of its piece, the whole process and above the baseline (the
    # ranks' RSS summed over the pieces' points summed, a shared node counted on each rank).
    pieces = re.search(r"bench-piece-nodes (\d+)", text)
    if pieces and rss and base:
        piece_nodes = int(pieces.group(1))
        line += " baselineRSS_MB/rank=%s bytes/piece-node(whole)=%.0f bytes/piece-node(above baseline)=%.0f" % (
            [round(k / 1024.0) for k in base], sum(rss) * 1024.0 / piece_nodes,
            (sum(rss) - sum(base)) * 1024.0 / piece_nodes)
    print(line, flush=True)
