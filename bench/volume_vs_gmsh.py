#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmark (not a test): JointMesh's volume route (conforming joint mesh, then MeshVolume with
TetGen; the BenchVolume program) against gmsh's own DFM route (OpenCASCADE: the box fragmented
by the fracture polygons, then the 2D and 3D meshes) at the same sizes: the fractures' points at
the joint spacing 2r of the conforming mesh (its reported radius), the box corners at the maximum
size (a tenth of the box's longest side), gmsh interpolating between them. Prints per case:
seconds, tetrahedra, worst dihedral angle, fraction of tetrahedra with a dihedral >= 5 degrees
and radius-edge <= 2, and fractures kept (gmsh: fractures with a surface left after the fragment;
JointMesh: joints with triangles). On one machine in one run; gmsh with one thread, like
TetGen. Equal point sizes do not give equal meshes (gmsh made 2.7 times the tetrahedra on
dfn128), so a second gmsh run scales its joint size until its tetrahedra are within 10% of
JointMesh's (the same-count comparison; the one fragment is reused, its time counted in both).

Usage: bench/volume_vs_gmsh.py --bench build/bench/BenchVolume [--cases dfn128,porepy]
       [--gmsh-timeout 1800] [--modes equal,count]
Needs Debian's python3-gmsh and numpy (/usr/bin/python3)."""
import argparse
import math
import multiprocessing as mp
import os
import re
import subprocess
import time

import numpy as np

from gmsh_network import plane_surfaces, read_polygons

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = {
    "dfn128": (os.path.join(ROOT, "Examples/Data/dfn128.csv"), [0, 0, 0, 10, 10, 10]),
    "porepy": (os.path.join(ROOT, "Testing/Data/porepy_benchmark_3d_case_3.csv"), None),
}


def tet_quality(p):
    """Smallest dihedral angle (degrees) and circumradius / shortest edge of #T x 4 x 3 points."""
    a, b, c, d = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    verts = [a, b, c, d]
    normals = []
    for k in range(4):
        x, y, z = verts[(k + 1) % 4], verts[(k + 2) % 4], verts[(k + 3) % 4]
        n = np.cross(y - x, z - x)
        flip = np.einsum("ij,ij->i", n, verts[k] - x) > 0
        n[flip] *= -1
        normals.append(n / np.linalg.norm(n, axis=1)[:, None])
    dih = np.full(len(p), math.pi)
    shortest = np.full(len(p), np.inf)
    for i in range(4):
        for j in range(i + 1, 4):
            k, l = [m for m in range(4) if m not in (i, j)]
            cosang = np.clip(-np.einsum("ij,ij->i", normals[k], normals[l]), -1, 1)
            dih = np.minimum(dih, np.arccos(cosang))
            shortest = np.minimum(shortest, np.linalg.norm(verts[i] - verts[j], axis=1))
    m = 2 * np.stack([b - a, c - a, d - a], axis=1)
    rhs = np.stack([np.sum((b - a) ** 2, 1), np.sum((c - a) ** 2, 1), np.sum((d - a) ** 2, 1)], axis=1)
    centre = np.linalg.solve(m, rhs[..., None])[..., 0]
    return np.degrees(dih), np.linalg.norm(centre, axis=1) / shortest


def gmsh_fragment(polys, box):
    """The box fragmented by the fracture polygons (OCC), the pieces outside the box removed;
    returns the number of fractures kept."""
    import gmsh
    occ = gmsh.model.occ
    vol = occ.addBox(box[0], box[1], box[2], box[3] - box[0], box[4] - box[1], box[5] - box[2])
    surfaces = plane_surfaces(occ, polys)
    _, parts = occ.fragment([(3, vol)], [(2, s) for s in surfaces])
    occ.synchronize()
    # A fracture is kept when a surface of it is left inside the box (a volume's boundary or
    # embedded in it), counted after the removal below.
    # Fracture pieces outside the box (joints crossing the boundary) are removed: the domain is the box.
    inside = {tag for dim, tag in gmsh.model.getEntities(3)}
    bnd = {tag for _, tag in gmsh.model.getBoundary([(3, t) for t in inside], oriented=False)}
    embedded = set()
    for t in inside:
        embedded.update(tag for dim, tag in gmsh.model.mesh.getEmbedded(3, t) if dim == 2)
    outside = [(2, t) for _, t in gmsh.model.getEntities(2) if t not in bnd and t not in embedded]
    if outside:
        gmsh.model.removeEntities(outside, recursive=True)
    left = {tag for _, tag in gmsh.model.getEntities(2)}
    return sum(1 for m in parts[1:] if any(dim == 2 and tag in left for dim, tag in m))


def gmsh_mesh(box, h_joint, h_max):
    """Meshes the fragmented model: every point at h_joint but the box's corners, at h_max; returns
    (seconds, tetrahedra, worst dihedral, good fraction)."""
    import gmsh
    t0 = time.perf_counter()
    gmsh.model.mesh.clear()
    for _, t in gmsh.model.getEntities(0):
        xyz = gmsh.model.getValue(0, t, [])
        corner = all(min(abs(xyz[i] - box[i]), abs(xyz[i] - box[i + 3])) < 1e-9 for i in range(3))
        gmsh.model.mesh.setSize([(0, t)], h_max if corner else h_joint)
    gmsh.option.setNumber("Mesh.MeshSizeMax", h_max)
    gmsh.model.mesh.generate(3)
    seconds = time.perf_counter() - t0
    types, _, nodes = gmsh.model.mesh.getElements(3)
    tets = np.array(nodes[list(types).index(4)], dtype=np.int64).reshape(-1, 4) if 4 in types else np.zeros((0, 4))
    tags, coords, _ = gmsh.model.mesh.getNodes()
    xyz = np.zeros((int(tags.max()) + 1, 3))
    xyz[tags.astype(np.int64)] = coords.reshape(-1, 3)
    dih, ratio = tet_quality(xyz[tets])
    return seconds, len(tets), float(dih.min()), float(np.mean((dih >= 5) & (ratio <= 2)))


def gmsh_route(polys, box, h_joint, h_max, modes, target, out):
    """gmsh's route, one thread. "equal": at JointMesh's sizes. "count": the joint size scaled
    until gmsh's tetrahedra are within 10% of `target` (JointMesh's), up to 4 meshes of the one
    fragmented model, each scale from the last count (tetrahedra ~ scale^-3). Puts per mode
    (mode, seconds = fragment + that mesh, fragment seconds, tetrahedra, worst, good, kept, scale,
    meshes made)."""
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    t0 = time.perf_counter()
    kept = gmsh_fragment(polys, box)
    t_geo = time.perf_counter() - t0
    results = []
    if "equal" in modes:
        m = gmsh_mesh(box, h_joint, h_max)
        results.append(("equal", t_geo + m[0], t_geo, m[1], m[2], m[3], kept, 1.0, 1))
        out.put(results[-1])
    if "count" in modes:
        # A first scale from the equal-size count when there is one, else from dfn128's measured
        # 2.7 times more tetrahedra.
        scale = (results[-1][3] / target) ** (1 / 3) if results else 2.7 ** (1 / 3)
        for attempt in range(1, 5):
            m = gmsh_mesh(box, h_joint * scale, max(h_max, h_joint * scale))
            if abs(m[1] - target) <= 0.1 * target or attempt == 4:
                break
            scale *= (m[1] / target) ** (1 / 3)
        out.put(("count", t_geo + m[0], t_geo, m[1], m[2], m[3], kept, scale, attempt))
    gmsh.finalize()


def run_gmsh(polys, box, h_joint, h_max, modes, target, timeout):
    """Results of gmsh_route in a process of its own, stopped after `timeout` seconds."""
    q = mp.Queue()
    p = mp.Process(target=gmsh_route, args=(polys, box, h_joint, h_max, modes, target, q))
    p.start()
    results, t0 = [], time.perf_counter()
    while len(results) < len(modes) and time.perf_counter() - t0 < timeout and (p.is_alive() or not q.empty()):
        try:
            results.append(q.get(timeout=5))
        except Exception:  # queue.Empty
            pass
    if p.is_alive():
        p.terminate()
    p.join()
    return results


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True, help="path of the BenchVolume program")
    ap.add_argument("--cases", default="porepy,dfn128")
    ap.add_argument("--gmsh-timeout", type=float, default=1800)
    ap.add_argument("--modes", default="equal,count",
                    help="gmsh runs: equal (JointMesh's sizes), count (sizes scaled to JointMesh's tetrahedra)")
    args = ap.parse_args()
    for name in args.cases.split(","):
        path, box = CASES[name]
        polys, domain = read_polygons(path)
        box = box or domain
        cmd = [args.bench, path] + [str(x) for x in box]
        t0 = time.perf_counter()
        text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        wall = time.perf_counter() - t0
        r = float(re.search(r"r = ([0-9.eE+-]+)\)", text).group(1))
        tets = int(re.search(r"volume: (\d+) tetrahedra", text).group(1))
        worst = float(re.search(r"worst dihedral ([0-9.]+)", text).group(1))
        good = float(re.search(r"good \(>= 5 deg, <= 2\) ([0-9.]+)", text).group(1))
        kept = int(re.search(r"(\d+) meshed", text).group(1))
        h_max = 0.1 * max(box[3] - box[0], box[4] - box[1], box[5] - box[2])
        print("%s: %d fractures, box %s, joint spacing 2r = %.3g, maximum size %.3g" %
              (name, len(polys), box, 2 * r, h_max))
        print("  JointMesh + TetGen: %.2f s (whole program), %d tetrahedra, worst dihedral %.2f deg, good %.4f, "
              "fractures kept %d/%d" % (wall, tets, worst, good, kept, len(polys)))
        print("    " + text.strip().replace("\n", "\n    "))
        modes = args.modes.split(",")
        results = run_gmsh(polys, box, 2 * r, h_max, modes, tets, args.gmsh_timeout)
        for g in results:
            what = "at the same sizes" if g[0] == "equal" else (
                "at the same count (joint size x %.3f, %d meshes made)" % (g[7], g[8]))
            print("  gmsh OCC fragment + 3D %s: %.2f s (%.2f s fragment), %d tetrahedra (%.2f times JointMesh's), "
                  "worst dihedral %.2f deg, good %.4f, fractures kept %d/%d; JointMesh %.1f times faster" %
                  (what, g[1], g[2], g[3], g[3] / tets, g[4], g[5], g[6], len(polys), g[1] / wall))
        if len(results) < len(modes):
            print("  gmsh: %s did not finish in %.0f s" % (",".join(modes[len(results):]), args.gmsh_timeout))
        print(flush=True)


if __name__ == "__main__":
    main()
