# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: JointParticleMesher with its default method (Conforming) on a network (--case, an
example .vtp, or --file, a sample read by JointNetworkReader): the Intersections port is not
empty, every polyline's consecutive nodes are an edge of triangles of both its joints,
OnIntersection is 1 exactly on the polyline nodes, no duplicate point (merging at 1e-9 changes
nothing), every input joint meshed, every node on its joint's plane to 1e-9 relative."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--case": {"default": ""}, "--file": {"default": ""},
                      "--radius": {"type": float, "default": 0.0, "help": "0: automatic (E1)"},
                      "--clip": {"type": int, "default": 0}})
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
if args.file:
    reader = JointNetworkReader(FileName=args.file)
else:
    reader = XMLPolyDataReader(FileName=[os.path.join(args.data, args.case + ".vtp")])
mesher = JointParticleMesher(Input=reader, ParticleRadius=args.radius, ClipToDomain=args.clip)
c.check(mesher.Method == "Conforming", "the default method is Conforming (%s)" % mesher.Method)
mesher.UpdatePipeline()
inp = reader.GetClientSideObject().GetOutputDataObject(0)
mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
nodes = mesher.GetClientSideObject().GetOutputDataObject(1)
lines = mesher.GetClientSideObject().GetOutputDataObject(2)

# Input joints: id -> (unit normal, centroid, diameter).
joints = {}
jid = inp.GetCellData().GetArray("JointId")
for cell in range(inp.GetNumberOfCells()):
    pts, _ = jt.cell_points(inp, cell)
    n, centre = jt.newell_plane(pts)
    joints[jid.GetValue(cell) if jid else cell] = (n, centre, max(math.dist(a, b) for a in pts for b in pts))

c.check(jt.field(mesh, "Method") == 1, "report Method = 1")
# The relaxation runs its fixed steps: reported in words, and no Converged (0 read like a failure).
relaxation = jt.field_string(mesh, "Relaxation")
c.check(relaxation == "20 steps per joint, fixed for the Conforming method (smoothing follows)",
        "Relaxation in words: %r" % relaxation)
c.check(mesh.GetFieldData().GetAbstractArray("Converged") is None, "no Converged for Conforming")
for name in ("NumberOfIntersectionLines", "NumberOfIntersectionNodes", "NumberOfSmallFeatures",
             "QualityP01", "MinimumAngle", "TrianglesUnder20Degrees", "TrianglesUnder10Degrees",
             "SmallAngleFeatures", "SmallSizeFeatures", "TrianglesUnder25Degrees", "TrianglesUnder25Explained",
             "TrianglesUnder25Unexplained", "SpacingVariation"):
    c.check(jt.field(mesh, name) is not None, "report field " + name)
c.check(jt.field(mesh, "TrianglesUnder25Explained") + jt.field(mesh, "TrianglesUnder25Unexplained") ==
        jt.field(mesh, "TrianglesUnder25Degrees"), "triangles under 25 degrees: explained + unexplained")
print("report:", {a: jt.field(mesh, a) for a in ("ParticleRadius", "NumberOfParticles", "NumberOfFaces",
      "NumberOfIntersectionLines", "NumberOfIntersectionNodes", "NumberOfSmallFeatures", "QualityMinimum",
      "QualityP01", "QualityMean")}, flush=True)

npts = mesh.GetNumberOfPoints()
c.check(npts > 0 and nodes.GetNumberOfPoints() == npts == lines.GetNumberOfPoints(),
        "Mesh, Nodes and Intersections share the %d nodes" % npts)
c.check(mesh.GetNumberOfPolys() == mesh.GetNumberOfCells() > 0, "the mesh is triangles only")

# Triangles: joint ids, plane distance, edges per joint.
tj = mesh.GetCellData().GetArray("JointId")
edge_joints = {}
meshed, bad_ids, worst = set(), 0, 0.0
for t in range(mesh.GetNumberOfCells()):
    j = tj.GetValue(t)
    pts, ids = jt.cell_points(mesh, t)
    if j not in joints:
        bad_ids += 1
        continue
    meshed.add(j)
    n, centre, d = joints[j]
    for p in pts:
        worst = max(worst, abs(sum((p[k] - centre[k]) * n[k] for k in range(3))) / d)
    for a, b in ((ids[0], ids[1]), (ids[1], ids[2]), (ids[2], ids[0])):
        edge_joints.setdefault((min(a, b), max(a, b)), set()).add(j)
c.check(bad_ids == 0, "%d triangles with a JointId not in the input" % bad_ids)
c.check(meshed == set(joints), "every input joint meshed (%d of %d)" % (len(meshed), len(joints)))
print("worst node distance from its joint's plane: %.3g D" % worst, flush=True)
c.check(worst <= 1e-9, "every node on its joint's plane to 1e-9 relative (worst %.3g)" % worst)

# Intersections: polylines of mesh nodes whose pieces are edges of both joints.
ja, jb = lines.GetCellData().GetArray("JointA"), lines.GetCellData().GetArray("JointB")
nlines = lines.GetNumberOfLines()
c.check(nlines > 0 and nlines == lines.GetNumberOfCells(), "%d intersection polylines" % nlines)
c.check(ja is not None and jb is not None, "cell arrays JointA, JointB")
c.check(jt.field(mesh, "NumberOfIntersectionLines") == nlines, "NumberOfIntersectionLines = polylines")
on_line, missing, unknown = set(), 0, 0
for cell in range(nlines):
    a, b = ja.GetValue(cell), jb.GetValue(cell)
    unknown += a not in joints or b not in joints or a == b
    _, ids = jt.cell_points(lines, cell)
    on_line.update(ids)
    for u, v in zip(ids, ids[1:]):
        missing += not {a, b} <= edge_joints.get((min(u, v), max(u, v)), set())
c.check(unknown == 0, "%d polylines whose JointA/JointB are not two input joints" % unknown)
c.check(missing == 0, "%d polyline pieces that are not an edge of triangles of both joints" % missing)
for pd in (mesh.GetPointData(), nodes.GetPointData()):
    flag = pd.GetArray("OnIntersection")
    c.check(flag is not None, "point array OnIntersection")
    if flag is not None:
        flagged = {i for i in range(npts) if flag.GetValue(i) == 1}
        c.check(flagged == on_line, "OnIntersection 1 exactly on the %d polyline nodes (%d flagged)"
                % (len(on_line), len(flagged)))
c.check(jt.field(mesh, "NumberOfIntersectionNodes") == len(on_line), "NumberOfIntersectionNodes")

# One point per node: merging points closer than 1e-9 (of the bounds' diagonal) changes nothing.
from vtkmodules.vtkFiltersCore import vtkCleanPolyData  # noqa: E402

clean = vtkCleanPolyData()
clean.SetInputData(nodes)
clean.PointMergingOn()
clean.SetTolerance(1e-9)
clean.ConvertLinesToPointsOff()
clean.Update()
merged = clean.GetOutput().GetNumberOfPoints()
c.check(merged == npts, "no duplicate point: %d after merging at 1e-9, %d before" % (merged, npts))
c.exit()
