# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the mesher's MaximumNumberOfNodes (default 5e7) refuses dfn128 at ParticleRadius
0.0005 at once, with the estimated node count and memory in the error, and an empty output;
a limit below the estimate at r = 0.2 is refused too, and the same run meshes with the default."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args()
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
reader = XMLPolyDataReader(FileName=[os.path.join(args.data, "dfn128.vtp")])
mesher = JointParticleMesher(Input=reader, ParticleRadius=0.0005)
c.check(abs(mesher.MaximumNumberOfNodes[0] - 5e7) < 1e-6 if hasattr(mesher.MaximumNumberOfNodes, "__getitem__")
        else abs(mesher.MaximumNumberOfNodes - 5e7) < 1e-6, "default MaximumNumberOfNodes 5e7")
errors = []


@calldata_type(VTK_STRING)
def on_error(obj, event, text):
    errors.append(text)


mesher.GetClientSideObject().AddObserver("ErrorEvent", on_error)
mesher.UpdatePipeline()
mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
text = " ".join(errors)
c.check("ParticleRadius 0.0005 needs about" in text and "GB of memory" in text
        and "above MaximumNumberOfNodes 5e+07" in text, "refused with the estimate: %r" % text)
c.check(mesh.GetNumberOfCells() == 0, "empty output after the refusal")

errors.clear()
mesher.ParticleRadius = 0.2
mesher.MaximumNumberOfNodes = 100
mesher.UpdatePipeline()
c.check("above MaximumNumberOfNodes 100" in " ".join(errors), "a limit of 100 refuses r = 0.2: %r" % errors)

errors.clear()
mesher.MaximumNumberOfNodes = 5e7
mesher.UpdatePipeline()
mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
c.check(not errors and mesh.GetNumberOfCells() > 0, "r = 0.2 meshes under the default limit: %r" % errors)
c.exit()
