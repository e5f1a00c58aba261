#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The volume .msh (WriteVolumeGmsh) read back by the real gmsh (python3-gmsh): the counts the
writer printed (tetrahedra, joint triangles, nodes), one 2D physical group per joint holding its
triangles, the 3D group "rock" holding every tetrahedron."""
import argparse
import os
import subprocess
import sys

import gmsh

ap = argparse.ArgumentParser()
ap.add_argument("--tool", required=True)
ap.add_argument("--network", required=True)
ap.add_argument("--box", required=True, help="xmin,ymin,zmin,xmax,ymax,zmax")
ap.add_argument("--radius", default="0")
ap.add_argument("--out", required=True)
a = ap.parse_args()
os.makedirs(os.path.dirname(a.out), exist_ok=True)
text = subprocess.run([a.tool, a.network] + a.box.split(",") + [a.radius, a.out], check=True,
                      capture_output=True, text=True).stdout.split()
want = {text[i]: int(text[i + 1]) for i in range(0, len(text), 2)}
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(a.out)
failures = []
tags, _, _ = gmsh.model.mesh.getNodes()
if len(tags) != want["nodes"]:
    failures.append("nodes %d, written %d" % (len(tags), want["nodes"]))
groups = gmsh.model.getPhysicalGroups()
names = {(d, t): gmsh.model.getPhysicalName(d, t) for d, t in groups}
joints = [k for k, n in names.items() if k[0] == 2 and n.startswith("joint_")]
if len(joints) != want["joints"]:
    failures.append("joint groups %d, joints %d" % (len(joints), want["joints"]))
rock = [k for k, n in names.items() if k == (3, len(joints) + 1) and n == "rock"]
if not rock:
    failures.append("no 3D group rock")


def count(dim, tag, etype):
    total = 0
    for e in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
        types, elems, _ = gmsh.model.mesh.getElements(dim, e)
        total += sum(len(el) for ty, el in zip(types, elems) if ty == etype)
    return total


tris = sum(count(2, t, 2) for _, t in joints)
if tris != want["triangles"]:
    failures.append("joint triangles %d, written %d" % (tris, want["triangles"]))
if rock and count(3, rock[0][1], 4) != want["tets"]:
    failures.append("rock tetrahedra %d, written %d" % (count(3, rock[0][1], 4), want["tets"]))
gmsh.finalize()
for f in failures:
    print("FAIL:", f)
print("read back:", want, "failures:", len(failures))
sys.exit(1 if failures else 0)
