# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: JointVolumeMesher through the real plugin on dfn128 in its 10 m box (the mesher's
Conforming Mesh and Intersections, clipped to the box): tetrahedra only, the report in field
data, every joint triangle with two tetrahedra, the intersection segments edges of the joint mesh;
the volume saved as .vtu and the joint faces as .vtp, both read back with the same counts and
arrays."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--radius": {"type": float, "default": 0.2, "help": "particle radius"}})
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
box = [0, 10, 0, 10, 0, 10]
reader = XMLPolyDataReader(FileName=[os.path.join(args.data, "dfn128.vtp")])
mesher = JointParticleMesher(Input=reader, ParticleRadius=args.radius, ClipToDomain=1, DomainBounds=box)
volume = JointVolumeMesher(Input=OutputPort(mesher, 0), Intersections=OutputPort(mesher, 2), DomainBounds=box)
volume.UpdatePipeline()
grid = volume.GetClientSideObject().GetOutputDataObject(0)
faces = volume.GetClientSideObject().GetOutputDataObject(1)
mesh = mesher.GetClientSideObject().GetOutputDataObject(0)

ntet = grid.GetNumberOfCells()
c.check(ntet > 0, "tetrahedra: %d" % ntet)
c.check(all(grid.GetCellType(i) == 10 for i in range(ntet)), "every cell a VTK_TETRA")
c.check(jt.field(grid, "NumberOfTetrahedra") == ntet, "report NumberOfTetrahedra")
c.check(jt.field(grid, "NumberOfJointTrianglesLost") == 0, "no joint triangle lost")
c.check(jt.field(grid, "NumberOfSteinerPointsOnBox") == 0, "no Steiner point on the box")
c.check(jt.field(grid, "IntersectionEdgesMissing") == 0, "intersection segments are joint-mesh edges")
c.check(jt.field(grid, "NumberOfIntersectionEdges") > 0, "intersection segments counted")
c.check(faces.GetNumberOfCells() == mesh.GetNumberOfCells(), "one joint face per joint triangle")
ta, tb = faces.GetCellData().GetArray("TetA"), faces.GetCellData().GetArray("TetB")
c.check(ta is not None and tb is not None and faces.GetCellData().GetArray("JointId") is not None,
        "JointFaces arrays TetA, TetB, JointId")
if ta is not None and tb is not None:
    c.check(all(0 <= ta.GetValue(i) < ntet and 0 <= tb.GetValue(i) < ntet and ta.GetValue(i) != tb.GetValue(i)
                for i in range(faces.GetNumberOfCells())), "every joint face between two tetrahedra")
print("report:", {a: jt.field(grid, a) for a in ("NumberOfTetrahedra", "NumberOfNodes", "WorstDihedralAngle",
                                                  "WorstRadiusEdgeRatio", "FractionGood", "SecondsTotal")})

os.makedirs(args.out, exist_ok=True)
vtu = os.path.join(args.out, "dfn128_volume.vtu")
vtp = os.path.join(args.out, "dfn128_joint_faces.vtp")
for f in (vtu, vtp):
    if os.path.exists(f):
        os.remove(f)
SaveData(vtu, proxy=OutputPort(volume, 0))
SaveData(vtp, proxy=OutputPort(volume, 1))
back = XMLUnstructuredGridReader(FileName=[vtu])
back.UpdatePipeline()
g2 = back.GetClientSideObject().GetOutputDataObject(0)
c.check(g2.GetNumberOfCells() == ntet and g2.GetNumberOfPoints() == grid.GetNumberOfPoints(),
        ".vtu read back: %d tetrahedra, %d points" % (g2.GetNumberOfCells(), g2.GetNumberOfPoints()))
c.check(g2.GetCellData().GetArray("Quality") is not None, ".vtu has Quality")
c.check(jt.field(g2, "WorstDihedralAngle") == jt.field(grid, "WorstDihedralAngle"), ".vtu keeps the report")
backFaces = XMLPolyDataReader(FileName=[vtp])
backFaces.UpdatePipeline()
f2 = backFaces.GetClientSideObject().GetOutputDataObject(0)
c.check(f2.GetNumberOfCells() == faces.GetNumberOfCells() and f2.GetCellData().GetArray("TetB") is not None,
        ".vtp joint faces read back with TetB")
c.exit()
