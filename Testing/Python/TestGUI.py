# SPDX-License-Identifier: GPL-3.0-or-later
"""Run inside the ParaView GUI (paraview --script=TestGUI.py --exit, see RunGUI.py): loads the
plugin, opens a network, applies Joint Particle Mesher with the GUI's defaults, writes a
screenshot of the view and a JSON of what it saw (RunGUI.py then takes the picture of the
whole window). The paths come from
the environment (the GUI passes no arguments to the script): JOINTMESH_PLUGIN, JOINTMESH_DATA,
JOINTMESH_OUT."""
import json
import os
import traceback

from paraview.simple import *  # noqa: F401,F403

out = os.environ["JOINTMESH_OUT"]
result = {"ok": False}
try:
    LoadPlugin(os.environ["JOINTMESH_PLUGIN"], remote=False, ns=globals())
    reader = XMLPolyDataReader(FileName=[os.environ["JOINTMESH_DATA"]])
    mesher = JointParticleMesher(Input=reader)
    view = GetActiveViewOrCreate("RenderView")
    rep = Show(OutputPort(mesher, 0), view)
    Hide(reader, view)
    view.CameraPosition = [14, -9, 8]
    view.CameraFocalPoint = [0, 0.5, 0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(os.path.join(out, "gui_view.png"), view, ImageResolution=[1000, 700])
    info = mesher.GetDataInformation(0)
    result.update(ok=True, triangles=info.GetNumberOfCells(), points=info.GetNumberOfPoints(),
                  representation=rep.GetProperty("Representation").GetData(), color=[str(x) for x in rep.ColorArrayName])
except Exception:  # the GUI swallows exceptions: report them in the JSON
    result["error"] = traceback.format_exc()
with open(os.path.join(out, "gui_result.json"), "w") as f:
    json.dump(result, f)
