# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the mesher's size field (issue 12) through the plugin's proxy, on dfn128: By Joint
Size with N = 10 and Intersection Refinement 2 sets the properties by their panel names, gives
the Mesh a point array Size in [SmallestSize, LargestSize] (the run report), the largest size
at most the largest joint's diameter / 10, every joint meshed; the default Uniform gives one
size 2r on every node but the refinement's split ones."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({})
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
reader = XMLPolyDataReader(FileName=[os.path.join(args.data, "dfn128.vtp")])
reader.UpdatePipeline()
inp = reader.GetClientSideObject().GetOutputDataObject(0)
mesher = JointParticleMesher(Input=reader, SizeFieldMode="By Joint Size", ElementsAcross=10,
                             IntersectionRefinement=2)
mesher.UpdatePipeline()
mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
size = mesh.GetPointData().GetArray("Size")
c.check(size is not None and size.GetNumberOfTuples() == mesh.GetNumberOfPoints(), "point array Size")
fd = mesh.GetFieldData()
lo, hi = fd.GetArray("SmallestSize").GetValue(0), fd.GetArray("LargestSize").GetValue(0)
c.check(size.GetRange() == (lo, hi), "Size's range %s is [SmallestSize, LargestSize] %s" % (size.GetRange(), (lo, hi)))
dmax = 0.0
for cell in range(inp.GetNumberOfCells()):
    pts, _ = jt.cell_points(inp, cell)
    dmax = max(dmax, max(sum((a[i] - b[i]) ** 2 for i in range(3)) ** 0.5 for a in pts for b in pts))
c.check(0 < lo < hi <= dmax / 10 * (1 + 1e-9), "sizes %g..%g, largest joint %g across" % (lo, hi, dmax))
c.check(fd.GetArray("MeshedJointIds").GetNumberOfTuples() == inp.GetNumberOfCells(), "every joint meshed")

uniform = JointParticleMesher(Input=reader, ParticleRadius=0.2)
uniform.UpdatePipeline()
umesh = uniform.GetClientSideObject().GetOutputDataObject(0)
c.check(umesh.GetFieldData().GetArray("LargestSize").GetValue(0) == 0.4, "Uniform: LargestSize 2r")
c.check(umesh.GetPointData().GetArray("Size").GetRange()[1] == 0.4, "Uniform: Size up to 2r")
c.exit()
