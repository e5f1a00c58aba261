#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmark (not a test): the size field (issue 12) on the power-law network of BenchSizeField
(test::PowerLawNetwork: 1,000 joints 0.5 to 25 across, seed 12) against gmsh with an equivalent
size field: per fracture h_j = D_j / N (D_j the largest distance between its vertices), on every
intersection curve min(h_j of its fractures) / k, growing by g per unit length away from it.

gmsh gets the polygons as OpenCASCADE plane surfaces, fragmented together (the intersection
curves are shared, as JointMesh's are). An intersection curve is a curve of the fragments that
bounds (or is embedded in) pieces of two or more input fractures. The size is given in one of three ways (--sizes; both = points
and callback):
  fields:   a Constant field per fracture (VIn = h_j on its surfaces and their boundaries), a
            Distance + Threshold field per intersection curve (h_c at the curve, growing linearly
            with slope g up to the largest h_j of its fractures), all combined by a Min field as
            the background mesh. A Threshold reaches every surface near the curve in 3D, also
            another fracture passing close by (JointMesh grades inside the joint only).
  points:   Mesh.MeshSizeFromPoints: every geometry point of the fragments gets the smallest
            h_j of the fractures at it, extended from the boundary into the surfaces
            (MeshSizeExtendFromBoundary), and the Distance + Threshold fields above on the
            intersection curves (no Constant fields: 1,000 of them make every size query loop
            over 1,000 fields; that run was stopped after 15 minutes).
  callback: the same sizes from gmsh.model.mesh.setSizeCallback, per entity: h(x) = min over the
            fractures f of the entity of min(h_f, h_c + g dist(x, c)) over the intersection curves
            c on f (JointMesh's rule: the grading stays inside each joint).
Mesh.MeshSizeFromPoints and ExtendFromBoundary are off but with `points`, FromCurvature off,
one thread, gmsh's
default 2D algorithm. gmsh's time is the fragment plus the 2D mesh; JointMesh's the
MeshNetwork total of BenchSizeField's "by joint size + k" run (same N, k, g = 0.5).
Prints for each: nodes, seconds, radius ratio (mean, 1st percentile), triangles with an angle
under 20 degrees, fractures kept (with at least one triangle); --repeat N gives min and max times.

Usage: bench/sizefield_vs_gmsh.py --bench build/bench/BenchSizeField [--n 10] [--k 2]
       [--sizes fields|points|callback|both] [--repeat 1] [--threads 2] [--gmsh-timeout 3600]
Needs numpy and the gmsh module from PyPI (`python3 -m pip install gmsh numpy`) for the python3
that runs this script."""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GRADATION = 0.5  # SizeFieldOptions::gradation's default, what BenchSizeField uses

GMSH_RUN = r"""
import json, sys, time
import numpy as np
import gmsh
csv, n, k, g, mode = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
polys = []
with open(csv) as f:
    next(f)
    for line in f:
        v = [float(x) for x in line.split(",")[2:]]
        polys.append(np.array(v).reshape(-1, 3))
hj = [max(np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2).max(), 1e-12) / n for p in polys]
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("General.NumThreads", 1)
t0 = time.perf_counter()
occ = gmsh.model.occ
surfaces = []
for poly in polys:
    pts = [occ.addPoint(*p) for p in poly]
    lines = [occ.addLine(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
    surfaces.append((2, occ.addPlaneSurface([occ.addCurveLoop(lines)])))
_, children = occ.fragment(surfaces, [])
occ.synchronize()
t1 = time.perf_counter()
owners = {}  # surface tag -> input fractures it is a piece of
for i, ch in enumerate(children[:len(surfaces)]):
    for dim, tag in ch:
        if dim == 2:
            owners.setdefault(tag, set()).add(i)
curve_fr, fr_surfaces, fr_curves = {}, {}, {}
for s, fs in owners.items():
    # A line ending inside a fracture is embedded in its face, not on the boundary of a piece.
    curves = [abs(c) for _, c in gmsh.model.getBoundary([(2, s)], oriented=False, combined=False)]
    curves += [t for d, t in gmsh.model.mesh.getEmbedded(2, s) if d == 1]
    for c in curves:
        curve_fr.setdefault(c, set()).update(fs)
        for f in fs:
            fr_curves.setdefault(f, set()).add(c)
    for f in fs:
        fr_surfaces.setdefault(f, []).append(s)
inter = {}  # intersection curve -> (a, b, h_c, h_max)
for c, fs in curve_fr.items():
    if len(fs) < 2:
        continue
    b = gmsh.model.getBoundary([(1, c)], oriented=False)
    if len(b) != 2:
        continue
    a = np.array(gmsh.model.getValue(0, abs(b[0][1]), []))
    e = np.array(gmsh.model.getValue(0, abs(b[1][1]), []))
    inter[c] = (a, e, min(hj[f] for f in fs) / k, max(hj[f] for f in fs))
gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 1 if mode == "points" else 0)
gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 1 if mode == "points" else 0)
if mode in ("fields", "points"):
    fld = gmsh.model.mesh.field
    ids = []
    if mode == "points":  # every geometry point: the smallest h_j of the fractures at it
        point_h = {}
        for c, fs in curve_fr.items():
            for _, p in gmsh.model.getBoundary([(1, c)], oriented=False):
                point_h[abs(p)] = min([point_h.get(abs(p), 1e22)] + [hj[f] for f in fs])
        for p, h in point_h.items():
            gmsh.model.mesh.setSize([(0, p)], h)
    for f, ss in (fr_surfaces.items() if mode == "fields" else ()):
        i = fld.add("Constant")
        fld.setNumber(i, "VIn", hj[f])
        fld.setNumbers(i, "SurfacesList", ss)
        fld.setNumbers(i, "CurvesList", sorted(fr_curves[f]))
        fld.setNumber(i, "IncludeBoundary", 1)
        ids.append(i)
    for c, (a, e, hc, hmax) in inter.items():
        d = fld.add("Distance")
        fld.setNumbers(d, "CurvesList", [c])
        fld.setNumber(d, "Sampling", max(2, int(np.linalg.norm(e - a) / (0.5 * hc)) + 1))
        t = fld.add("Threshold")
        fld.setNumber(t, "InField", d)
        fld.setNumber(t, "SizeMin", hc)
        fld.setNumber(t, "SizeMax", hmax)
        fld.setNumber(t, "DistMin", 0)
        fld.setNumber(t, "DistMax", max((hmax - hc) / g, 1e-9))
        fld.setNumber(t, "StopAtDistMax", 1)
        ids.append(t)
    if ids:
        m = fld.add("Min")
        fld.setNumbers(m, "FieldsList", ids)
        fld.setAsBackgroundMesh(m)
else:
    segs = {}  # fracture -> arrays of its intersection curves: a, b - a, h_c
    for c, (a, e, hc, _) in inter.items():
        for f in curve_fr[c]:
            segs.setdefault(f, []).append((a, e - a, hc))
    segs = {f: (np.array([s[0] for s in v]), np.array([s[1] for s in v]), np.array([s[2] for s in v]))
            for f, v in segs.items()}
    ent_fr = {}
    for s, fs in owners.items():
        ent_fr[(2, s)] = fs
    for c, fs in curve_fr.items():
        ent_fr[(1, c)] = fs
        for _, p in gmsh.model.getBoundary([(1, c)], oriented=False):
            ent_fr.setdefault((0, abs(p)), set()).update(fs)

    def size(dim, tag, x, y, z, lc):
        q = np.array([x, y, z])
        h = 1e22
        for f in ent_fr.get((dim, tag), ()):
            h = min(h, hj[f])
            if f in segs:
                a, ab, hc = segs[f]
                t = np.clip(((q - a) * ab).sum(1) / np.maximum((ab * ab).sum(1), 1e-300), 0, 1)
                d = np.linalg.norm(a + t[:, None] * ab - q, axis=1)
                h = min(h, float((hc + g * d).min()))
        return min(h, lc)

    gmsh.model.mesh.setSizeCallback(size)
gmsh.model.mesh.generate(2)
t2 = time.perf_counter()
tags, xyz, _ = gmsh.model.mesh.getNodes()
pos = np.zeros((int(tags.max()) + 1, 3))
pos[tags.astype(int)] = xyz.reshape(-1, 3)
tris, kept = [], set()
for s, fs in owners.items():
    types, _, nodes = gmsh.model.mesh.getElements(2, s)
    for ty, nd in zip(types, nodes):
        if ty == 2 and len(nd):
            tris.append(nd.reshape(-1, 3).astype(int))
            kept.update(fs)
t = np.concatenate(tris)
p, q, r = pos[t[:, 0]], pos[t[:, 1]], pos[t[:, 2]]
a, b, c = np.linalg.norm(q - r, axis=1), np.linalg.norm(r - p, axis=1), np.linalg.norm(p - q, axis=1)
rr = (b + c - a) * (c + a - b) * (a + b - c) / (a * b * c)
cosmax = np.maximum.reduce([(b * b + c * c - a * a) / (2 * b * c), (c * c + a * a - b * b) / (2 * c * a),
                            (a * a + b * b - c * c) / (2 * a * b)])
print(json.dumps({"fragment": t1 - t0, "mesh": t2 - t1, "nodes": int(len(tags)), "triangles": int(len(t)),
                  "q_mean": float(rr.mean()), "q_p01": float(np.percentile(rr, 1)),
                  "under20": int((cosmax > np.cos(np.radians(20))).sum()), "kept": len(kept),
                  "fractures": len(polys), "intersection_curves": len(inter)}))
gmsh.finalize()
"""

JM_LINE = re.compile(r"by joint size \+ k\s+nodes\s+(\d+)\s+s\s+([0-9.]+)\s+q mean ([0-9.]+) p01 ([0-9.]+) "
                     r"min [0-9.]+\s+<20deg\s+(\d+).*meshed (\d+)")


def run_jointmesh(bench, n, k, threads):
    out = subprocess.run([bench, "1000", repr(n), repr(k), str(threads)], capture_output=True, text=True,
                         check=True, env=dict(os.environ, OMP_WAIT_POLICY="passive")).stdout
    m = JM_LINE.search(out)
    if not m:
        sys.exit("cannot read BenchSizeField's output:\n" + out)
    return {"nodes": int(m.group(1)), "wall": float(m.group(2)), "q_mean": float(m.group(3)),
            "q_p01": float(m.group(4)), "under20": int(m.group(5)), "kept": int(m.group(6))}


def run_gmsh(csv, n, k, mode, timeout):
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
        f.write(GMSH_RUN)
        script = f.name
    try:
        out = subprocess.run([sys.executable, script, csv, repr(n), repr(k), repr(GRADATION), mode],
                             capture_output=True, text=True, check=True, timeout=timeout).stdout
        res = json.loads(out.strip().splitlines()[-1])
        res["wall"] = res["fragment"] + res["mesh"]
        return res
    finally:
        os.unlink(script)


def line(name, r):
    return (f"{name:<22} nodes {r['nodes']:8d}  s {r['wall']:8.2f}  q mean {r['q_mean']:.4f} p01 {r['q_p01']:.4f}  "
            f"<20deg {r['under20']:6d}  fractures kept {r['kept']}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", default=os.path.join(ROOT, "build/bench/BenchSizeField"))
    ap.add_argument("--n", type=float, default=10)
    ap.add_argument("--k", type=float, default=2)
    ap.add_argument("--sizes", choices=["fields", "points", "callback", "both"], default="both")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--gmsh-timeout", type=float, default=3600)
    args = ap.parse_args()
    modes = ["points", "callback"] if args.sizes == "both" else [args.sizes]
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "powerlaw.csv")
        subprocess.run([args.bench, "--write", csv], check=True)
        walls = {}
        for _ in range(args.repeat):
            j = run_jointmesh(args.bench, args.n, args.k, args.threads)
            walls.setdefault("JointMesh", []).append(j["wall"])
            print(line(f"JointMesh ({args.threads} thr)", j), flush=True)
            for mode in modes:
                try:
                    g = run_gmsh(csv, args.n, args.k, mode, args.gmsh_timeout)
                except subprocess.TimeoutExpired:
                    print(f"gmsh {mode}: no mesh within {args.gmsh_timeout:g} s", flush=True)
                    continue
                walls.setdefault(f"gmsh {mode}", []).append(g["wall"])
                print(line(f"gmsh {mode} (1 thr)", g) + f"  (fragment {g['fragment']:.2f} s, "
                      f"{g['intersection_curves']} intersection curves)", flush=True)
        if args.repeat > 1:
            for name, w in walls.items():
                print(f"{name}: over {args.repeat} runs {min(w):.2f}-{max(w):.2f} s wall")


if __name__ == "__main__":
    main()
