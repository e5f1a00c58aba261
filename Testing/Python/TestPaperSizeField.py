# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the Paper method's size field (issue 12) through the plugin's proxy, on dfn128: Method
Paper with By Joint Size N = 10 gives every node the size 2 r_f of its face (point array Size),
its range the run report's [SmallestSize, LargestSize], the largest size the largest joint's
diameter / 10 and the smallest below it, the relaxation converged (overlap relative to each
pair's mean radius), every joint meshed; the Uniform default keeps one size 2r."""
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
mesher = JointParticleMesher(Input=reader, Method="Paper", SizeFieldMode="By Joint Size", ElementsAcross=10)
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
c.check(abs(hi - dmax / 10) <= 1e-9 * dmax and 0 < lo < hi,
        "sizes %g..%g, largest joint %g across" % (lo, hi, dmax))
c.check(fd.GetArray("Converged").GetValue(0) == 1, "converged")
c.check(fd.GetArray("MaximumOverlap").GetValue(0) < 0.2, "max overlap below 0.2 of the pairs' mean radius")
c.check(fd.GetArray("MeshedJointIds").GetNumberOfTuples() == inp.GetNumberOfCells(), "every joint meshed")

uniform = JointParticleMesher(Input=reader, Method="Paper", ParticleRadius=0.2)
uniform.UpdatePipeline()
umesh = uniform.GetClientSideObject().GetOutputDataObject(0)
ufd = umesh.GetFieldData()
c.check(ufd.GetArray("SmallestSize").GetValue(0) == 0.4 and ufd.GetArray("LargestSize").GetValue(0) == 0.4,
        "Uniform: one size 2r")
c.check(umesh.GetPointData().GetArray("Size").GetRange() == (0.4, 0.4), "Uniform: Size 2r on every node")
c.exit()
