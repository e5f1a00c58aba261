# SPDX-License-Identifier: GPL-3.0-or-later
"""Run inside the ParaView GUI (paraview --script=TestGUI.py --exit, see RunGUI.py): loads the
plugin, opens a network, applies Joint Particle Mesher with the GUI's defaults (showing its
outputs as the Apply button does), writes a screenshot of the view and a JSON of what it saw (the
state of each output port's display, null for a port not shown); RunGUI.py then takes the
picture of the whole window. The paths come from the environment (the GUI passes no arguments
to the script): JOINTMESH_PLUGIN, JOINTMESH_DATA, JOINTMESH_OUT."""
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
    Show(reader, view)  # as the GUI shows the network on its Apply
    # What the GUI's Apply does (pqApplyBehavior::showData in ParaView 5.11): for every output
    # port, ShowInPreferredView with the active view, which reads the proxy's XML hints; then the
    # input is hidden (Visibility replace_input, default 1).
    controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
    for port in range(mesher.GetNumberOfOutputPorts()):
        controller.ShowInPreferredView(mesher.SMProxy, port, view.SMProxy)
        shown = servermanager._getPyProxy(view.SMProxy.FindRepresentation(mesher.SMProxy, port))
        if shown is not None and shown.ColorArrayName[1]:
            shown.SetScalarBarVisibility(view, True)  # the GUI's default: scalar bars shown
    Hide(reader, view)
    # pqApplyBehavior::applied: transfer functions reset to the data (for a categorical one, the
    # annotations of the values present become the active ones, shown in the legend).
    servermanager.vtkSMTransferFunctionManager().ResetAllTransferFunctionRangesUsingCurrentData(
        servermanager.ActiveConnection.Session.GetSessionProxyManager(), False)
    view.CameraPosition = [14, -9, 8]
    view.CameraFocalPoint = [0, 0.5, 0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(os.path.join(out, "gui_view.png"), view, ImageResolution=[1000, 700])
    info = mesher.GetDataInformation(0)

    def port_states(proxy):
        ports = []
        for port in range(proxy.GetNumberOfOutputPorts()):
            rep = servermanager._getPyProxy(view.SMProxy.FindRepresentation(proxy.SMProxy, port))
            if rep is None:
                ports.append(None)  # no display: not shown (the eye is closed)
                continue
            state = {"visibility": rep.Visibility, "representation": rep.GetProperty("Representation").GetData(),
                     "color": [str(x) for x in rep.ColorArrayName], "ambient": list(rep.AmbientColor),
                     "diffuse": list(rep.DiffuseColor), "line_width": rep.LineWidth,
                     "lines_as_tubes": rep.RenderLinesAsTubes}
            if rep.LookupTable is not None and rep.ColorArrayName[1]:
                state["categorical"] = rep.LookupTable.InterpretValuesAsCategories
                state["annotations"] = list(rep.LookupTable.Annotations)
                state["legend_present_only"] = rep.LookupTable.GetProperty("ShowIndexedColorActiveValues").GetData()
                state["active_annotations"] = list(rep.LookupTable.ActiveAnnotatedValues)
                state["indexed_colors"] = list(rep.LookupTable.IndexedColors)
            ports.append(state)
        return ports

    ports = port_states(mesher)
    # Joint Splitter's Intersections get the same black lines: shown as Apply would, recorded,
    # then deleted so that the window's picture shows the mesher and its outputs only.
    splitter = JointSplitter(Input=reader)
    for port in range(splitter.GetNumberOfOutputPorts()):
        controller.ShowInPreferredView(splitter.SMProxy, port, view.SMProxy)
    splitter_ports = port_states(splitter)
    Delete(splitter)
    SetActiveSource(mesher)
    Render(view)
    result.update(ok=True, triangles=info.GetNumberOfCells(), points=info.GetNumberOfPoints(), ports=ports,
                  splitter_ports=splitter_ports)
except Exception:  # the GUI swallows exceptions: report them in the JSON
    result["error"] = traceback.format_exc()
with open(os.path.join(out, "gui_result.json"), "w") as f:
    json.dump(result, f)
