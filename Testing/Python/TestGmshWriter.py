# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the plugin's gmsh writer. Save Data lists "Gmsh MSH 4.1 (*.msh)" for the mesher's
Mesh; SaveData("x.msh", ...) writes it (grouped by joint, and by set; ASCII and Binary), and the real gmsh (Debian's
python3-gmsh, importable from pvpython) reads it back: nodes = Mesh points, triangles = Mesh
cells, lines = the Intersections port's segments, one physical group per joint (or set) and per
intersecting pair, intersection nodes shared by the triangles of both joints
(Testing/Solver/outputs/TestGmshRead.py does the reading)."""
import csv
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "Solver", "outputs"))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--case": {"default": "two_joints"},
                      "--radius": {"type": float, "default": 0.0, "help": "0: automatic (E1)"}})
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
import gmsh  # noqa: E402
import TestGmshRead as reader_check  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
network = XMLPolyDataReader(FileName=[os.path.join(args.data, args.case + ".vtp")])
mesher = JointParticleMesher(Input=network, ParticleRadius=args.radius)
mesher.UpdatePipeline()
mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
lines = mesher.GetClientSideObject().GetOutputDataObject(2)

factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
types = factory.GetSupportedFileTypes(mesher.SMProxy, 0)
# ParaView lists it as "Gmsh MSH 4.1(*.msh )" (description, then the pattern).
c.check("Gmsh MSH 4.1(*.msh" in types, "Save Data offers gmsh for the Mesh: " + types)

joints = sorted({int(mesh.GetCellData().GetArray("JointId").GetValue(i)) for i in range(mesh.GetNumberOfCells())})
sets = sorted({int(mesh.GetCellData().GetArray("SetId").GetValue(i)) for i in range(mesh.GetNumberOfCells())})
pairs = set()
segments = 0
for cell in range(lines.GetNumberOfCells()):
    a = int(lines.GetCellData().GetArray("JointA").GetValue(cell))
    b = int(lines.GetCellData().GetArray("JointB").GetValue(cell))
    pairs.add((min(a, b), max(a, b)))
    segments += lines.GetCell(cell).GetNumberOfPoints() - 1
c.check(len(pairs) > 0, "the case has intersections")

os.makedirs(args.out, exist_ok=True)
for by_set in (0, 1):
    path = os.path.join(args.out, "%s_%s.msh" % (args.case, "set" if by_set else "joint"))
    for stale in (path, path + ".csv"):
        if os.path.exists(stale):
            os.remove(stale)
    SaveData(path, proxy=OutputPort(mesher, 0), GroupBySet=by_set)
    c.check(os.path.exists(path) and os.path.exists(path + ".csv"), "SaveData wrote %s and its CSV" % path)
    names2d = ["set_%d" % s for s in sets] if by_set else ["joint_%d" % j for j in joints]
    gmsh.initialize(["gmsh", "-v", "0"])
    named = reader_check.check_msh(path, mesh.GetNumberOfPoints(), mesh.GetNumberOfCells(), segments,
                                   names2d, sorted(pairs))
    with open(path + ".csv", newline="") as f:
        rows = list(csv.DictReader(f))
    c.check(sorted(int(r["joint_id"]) for r in rows) == joints, "the CSV lists every joint once")
    for r in rows:
        c.check(named.get((2, r["name"])) == int(r["tag"]), "CSV tag of %s is its physical tag" % r["name"])
    shared = reader_check.check_shared_nodes(named, reader_check.joint_triangle_nodes(named, by_set, rows))
    binary = path + ".binary.msh"
    SaveData(binary, proxy=OutputPort(mesher, 0), GroupBySet=by_set, Binary=1, WriteGroupsCsv=0)
    with open(binary, "rb") as f:
        c.check(f.read(20).startswith(b"$MeshFormat\n4.1 1 8\n"), "Binary=1 writes MSH 4.1 binary")
    reader_check.check_binary_same(path, binary)
    gmsh.finalize()
    print("%s: %d nodes, %d triangles, %d lines, %d groups, %d shared nodes checked" % (
        path, mesh.GetNumberOfPoints(), mesh.GetNumberOfCells(), segments, len(named), shared), flush=True)
c.exit()
