#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmark (not a test): the conforming method (BenchMesh, default options, E1's radius) against
gmsh meshing the same joints at the same spacing, for issue 18's dense network (dense:1000:
1,000 hexagons of circumradius 1 to 2.5 in a 20 m box, bench/RandomHexagons.h) and dfn128.

gmsh gets the polygons as OpenCASCADE plane surfaces, fragmented together (so that the
intersection lines are shared by both joints' meshes, as JointMesh's are), and a uniform mesh
size of 2r (the conforming mesh's spacing, r the radius BenchMesh reports), one thread, its
default 2D algorithm. Its time is the fragment plus the 2D mesh (the geometry step and the
meshing, as JointMesh's total). JointMesh runs with 2 threads (--threads). Prints per case and
run: seconds wall and CPU of each, nodes of each, and the ratio of the wall times; with
--repeat N the min and max over N runs.

Usage: bench/dense_vs_gmsh.py --bench build/bench/BenchMesh [--cases dense:1000,dfn128]
       [--threads 2] [--repeat 1] [--gmsh-timeout 3600]
Needs the gmsh module from PyPI (`python3 -m pip install gmsh`; Debian's python3-gmsh 4.8 also
works) for the python3 that runs this script."""
import argparse
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

import gmsh_network

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DFN128 = os.path.join(ROOT, "Examples/Data/dfn128.csv")

GMSH_RUN = r"""
import json, sys, time
import gmsh
from gmsh_network import plane_surfaces, read_polygons
polys, _ = read_polygons(sys.argv[1])
h = float(sys.argv[2])
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("General.NumThreads", 1)
t0 = time.perf_counter()
occ = gmsh.model.occ
surfaces = [(2, s) for s in plane_surfaces(occ, polys)]
occ.fragment(surfaces, [])
occ.synchronize()
t1 = time.perf_counter()
gmsh.option.setNumber("Mesh.MeshSizeMin", h)
gmsh.option.setNumber("Mesh.MeshSizeMax", h)
gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
gmsh.model.mesh.generate(2)
t2 = time.perf_counter()
nodes = len(gmsh.model.mesh.getNodes()[0])
_, tags, _ = gmsh.model.mesh.getElements(2)
print(json.dumps({"fragment": t1 - t0, "mesh": t2 - t1, "nodes": nodes,
                  "triangles": int(sum(len(t) for t in tags))}))
gmsh.finalize()
"""


def child_cpu():
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


def run_jointmesh(bench, source, threads):
    cpu0, t0 = child_cpu(), time.perf_counter()
    out = subprocess.run([bench, source, "0", str(threads)], capture_output=True, text=True, check=True,
                         env=dict(os.environ, OMP_WAIT_POLICY="passive")).stdout
    wall, cpu = time.perf_counter() - t0, child_cpu() - cpu0
    r = float(re.search(r"threads \d+: r ([0-9.eE+-]+)", out).group(1))
    total = float(re.search(r"total ([0-9.]+) s wall", out).group(1))
    nodes = int(re.search(r"nodes (\d+), intersection lines", out).group(1))
    return {"r": r, "wall": total, "process_wall": wall, "cpu": cpu, "nodes": nodes}


def run_gmsh(csv, h, timeout):
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
        f.write(gmsh_network.script_preamble() + GMSH_RUN)
        script = f.name
    try:
        cpu0 = child_cpu()
        out = subprocess.run([sys.executable, script, csv, repr(h)], capture_output=True, text=True,
                             check=True, timeout=timeout).stdout
        res = json.loads(out.strip().splitlines()[-1])
        res["cpu"] = child_cpu() - cpu0
        res["wall"] = res["fragment"] + res["mesh"]
        return res
    finally:
        os.unlink(script)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", default=os.path.join(ROOT, "build/bench/BenchMesh"))
    ap.add_argument("--cases", default="dense:1000,dfn128")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--gmsh-timeout", type=float, default=3600)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for case in args.cases.split(","):
            if case == "dfn128":
                source = csv = DFN128
            else:
                source, csv = case, os.path.join(tmp, case.replace(":", "") + ".csv")
                subprocess.run([args.bench, "--write", case, csv], check=True)
            jm, gm = [], []
            for _ in range(args.repeat):
                j = run_jointmesh(args.bench, source, args.threads)
                g = run_gmsh(csv, 2 * j["r"], args.gmsh_timeout)
                jm.append(j)
                gm.append(g)
                print(f"{case}: spacing {2 * j['r']:.4g}; JointMesh ({args.threads} threads) {j['wall']:.2f} s wall "
                      f"(MeshNetwork), {j['cpu']:.2f} s CPU, {j['nodes']} nodes; gmsh (1 thread) "
                      f"{g['wall']:.2f} s wall (fragment {g['fragment']:.2f} s, 2D mesh {g['mesh']:.2f} s), "
                      f"{g['cpu']:.2f} s CPU, {g['nodes']} nodes; gmsh / JointMesh wall {g['wall'] / j['wall']:.1f}x",
                      flush=True)
            if args.repeat > 1:
                jw, gw = [x["wall"] for x in jm], [x["wall"] for x in gm]
                print(f"{case}: over {args.repeat} runs JointMesh {min(jw):.2f}-{max(jw):.2f} s, "
                      f"gmsh {min(gw):.2f}-{max(gw):.2f} s wall")


if __name__ == "__main__":
    main()
