# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmark (not a test), for issue 18: what the ParaView filter adds to the solver. Under pvbatch,
times JointParticleMesher's UpdatePipeline on a network (the reader's update first, on its own)
and prints it beside the solver's own total (the report's SecondsTotal): the difference is the
filter's input conversion, output conversion (points, triangles, arrays, the three outputs) and
the report. Repeated N times (a fresh filter each time); min and max.

Usage: pvbatch bench/filter_overhead.py --plugin build/.../JointMesh.so [--threads 2] [--repeat 3]
       [network.vtp]   (default Examples/Data/dfn128.vtp)"""
import argparse
import os
import time

from paraview.simple import *  # noqa: F401,F403 (the plugin adds JointParticleMesher to them)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
p = argparse.ArgumentParser()
p.add_argument("network", nargs="?", default=os.path.join(ROOT, "Examples/Data/dfn128.vtp"))
p.add_argument("--plugin", default=os.environ.get("JOINTMESH_PLUGIN"))
p.add_argument("--threads", type=int, default=2)
p.add_argument("--repeat", type=int, default=3)
a = p.parse_args()
LoadPlugin(a.plugin, remote=False, ns=globals())
reader = XMLPolyDataReader(FileName=[a.network])
reader.UpdatePipeline()
walls, totals = [], []
for _ in range(a.repeat):
    mesher = JointParticleMesher(Input=reader)
    mesher.NumberOfThreads = a.threads
    t0 = time.perf_counter()
    mesher.UpdatePipeline()
    wall = time.perf_counter() - t0
    field = mesher.GetDataInformation(0).DataInformation.GetFieldDataInformation()
    total = field.GetArrayInformation("SecondsTotal").GetComponentRange(0)[1]
    walls.append(wall)
    totals.append(total)
    print("UpdatePipeline %.3f s wall, of it the solver (SecondsTotal) %.3f s: filter %.3f s, %d nodes"
          % (wall, total, wall - total, mesher.GetDataInformation(0).GetNumberOfPoints()), flush=True)
    Delete(mesher)
extra = [w - t for w, t in zip(walls, totals)]
print("over %d runs: UpdatePipeline %.3f-%.3f s, solver %.3f-%.3f s, filter %.3f-%.3f s"
      % (a.repeat, min(walls), max(walls), min(totals), max(totals), min(extra), max(extra)))
