# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the mesher's size field (issue 12) through the plugin's proxy, on dfn128, for both
methods. By Joint Size with N = 10 gives the Mesh a point array Size whose range is the run
report's [SmallestSize, LargestSize] and every joint meshed:
- Conforming, with Intersection Refinement 2 (the properties set by their panel names): the
  largest size at most the largest joint's diameter / 10; the default Uniform gives one size 2r
  on every node but the refinement's split ones;
- Paper: every node the size 2 r_f of its face, the largest size exactly the largest joint's
  diameter / 10, the relaxation converged (overlap relative to each pair's mean radius); Uniform
  keeps one size 2r on every node."""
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
dmax = 0.0
for cell in range(inp.GetNumberOfCells()):
    pts, _ = jt.cell_points(inp, cell)
    dmax = max(dmax, max(sum((a[i] - b[i]) ** 2 for i in range(3)) ** 0.5 for a in pts for b in pts))


def graded(method, **extra):
    """By Joint Size N = 10: the Size array against the report; returns the field data and sizes."""
    mesher = JointParticleMesher(Input=reader, Method=method, SizeFieldMode="By Joint Size", ElementsAcross=10,
                                 **extra)
    mesher.UpdatePipeline()
    mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
    size = mesh.GetPointData().GetArray("Size")
    c.check(size is not None and size.GetNumberOfTuples() == mesh.GetNumberOfPoints(), method + ": point array Size")
    fd = mesh.GetFieldData()
    lo, hi = fd.GetArray("SmallestSize").GetValue(0), fd.GetArray("LargestSize").GetValue(0)
    c.check(size.GetRange() == (lo, hi),
            "%s: Size's range %s is [SmallestSize, LargestSize] %s" % (method, size.GetRange(), (lo, hi)))
    c.check(fd.GetArray("MeshedJointIds").GetNumberOfTuples() == inp.GetNumberOfCells(), method + ": every joint meshed")
    return fd, lo, hi


def uniform(method):
    """ParticleRadius 0.2, Uniform: the report's sizes and the Size array."""
    mesher = JointParticleMesher(Input=reader, Method=method, ParticleRadius=0.2)
    mesher.UpdatePipeline()
    mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
    return mesh.GetFieldData(), mesh.GetPointData().GetArray("Size").GetRange()


fd, lo, hi = graded("Conforming", IntersectionRefinement=2)
c.check(0 < lo < hi <= dmax / 10 * (1 + 1e-9), "Conforming: sizes %g..%g, largest joint %g across" % (lo, hi, dmax))
ufd, urange = uniform("Conforming")
c.check(ufd.GetArray("LargestSize").GetValue(0) == 0.4, "Conforming, Uniform: LargestSize 2r")
c.check(urange[1] == 0.4, "Conforming, Uniform: Size up to 2r")

fd, lo, hi = graded("Paper")
c.check(abs(hi - dmax / 10) <= 1e-9 * dmax and 0 < lo < hi, "Paper: sizes %g..%g, largest joint %g across" % (lo, hi, dmax))
c.check(fd.GetArray("Converged").GetValue(0) == 1, "Paper: converged")
c.check(fd.GetArray("MaximumOverlap").GetValue(0) < 0.2, "Paper: max overlap below 0.2 of the pairs' mean radius")
ufd, urange = uniform("Paper")
c.check(ufd.GetArray("SmallestSize").GetValue(0) == 0.4 and ufd.GetArray("LargestSize").GetValue(0) == 0.4,
        "Paper, Uniform: one size 2r")
c.check(urange == (0.4, 0.4), "Paper, Uniform: Size 2r on every node")
c.exit()
