# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes a joint network with the JointMesh ParaView plugin and writes the mesh, the nodes and
a picture.

    pvbatch Examples/mesh_network.py [--plugin PATH] [--method conforming|paper] [--radius R]
            [--seed S] NETWORK OUTDIR

NETWORK is a .vtp (one polygon cell per joint, optional JointId/SetId cell arrays) or a .csv in
the project's format (joint_id,set_id,x0,y0,z0,x1,y1,z1,...). Writes OUTDIR/Mesh.vtp (the
triangles with JointId, SetId, FaceId, Quality, the point array OnIntersection and the run
report as field data), OUTDIR/Nodes.vtp (the nodes with JointId, FaceId, Boundary,
OnIntersection), OUTDIR/Intersections.vtp (the intersection lines as polylines of mesh nodes with
JointA, JointB; empty for the paper's method) and OUTDIR/<network>.png, and prints where they
are. The method is the plugin's default, Conforming (one node shared on every intersection),
unless --method paper selects the paper's split faces. The plugin is found from --plugin, else
$JOINTMESH_PLUGIN, else as plugin
"JointMesh" on PV_PLUGIN_PATH. Under MPI (mpirun -np N pvbatch ...) the joints are gathered to
rank 0, which meshes them.
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("network")
p.add_argument("outdir")
p.add_argument("--plugin", default=os.environ.get("JOINTMESH_PLUGIN"))
p.add_argument("--radius", type=float, default=None, help="particle radius (default: automatic)")
p.add_argument("--seed", type=int, default=None)
p.add_argument("--method", choices=("conforming", "paper"), default=None,
               help="meshing method (default: the plugin's, conforming)")
a = p.parse_args()

if a.plugin:
    LoadPlugin(a.plugin, remote=False, ns=globals())
else:
    LoadDistributedPlugin("JointMesh", remote=False, ns=globals())
os.makedirs(a.outdir, exist_ok=True)
name = os.path.splitext(os.path.basename(a.network))[0]

if a.network.endswith(".csv"):
    network = ProgrammableSource(OutputDataSetType="vtkPolyData")
    network.Script = """
from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
points, polys = vtkPoints(), vtkCellArray()
ids, sets = vtkIntArray(), vtkIntArray()
ids.SetName("JointId"); sets.SetName("SetId")
with open(%r) as f:
    next(f)  # header
    for line in f:
        v = line.strip().split(",")
        if len(v) < 11:
            continue
        xyz = [float(x) for x in v[2:]]
        cell = [points.InsertNextPoint(xyz[i:i + 3]) for i in range(0, len(xyz), 3)]
        polys.InsertNextCell(len(cell), cell)
        ids.InsertNextValue(int(v[0])); sets.InsertNextValue(int(v[1]))
out = self.GetPolyDataOutput()
out.SetPoints(points); out.SetPolys(polys)
out.GetCellData().AddArray(ids); out.GetCellData().AddArray(sets)
""" % os.path.abspath(a.network)
else:
    network = XMLPolyDataReader(FileName=[a.network])

mesher = JointParticleMesher(Input=network)
if a.radius is not None:
    mesher.ParticleRadius = a.radius
if a.seed is not None:
    mesher.RandomSeed = a.seed
if a.method is not None:
    mesher.Method = a.method.capitalize()
mesher.UpdatePipeline()
info = mesher.GetDataInformation(0)
if info.GetNumberOfCells() == 0:
    sys.exit("mesh_network.py: no triangles (see the messages above)")

mesh_file = os.path.join(a.outdir, "Mesh.vtp")
nodes_file = os.path.join(a.outdir, "Nodes.vtp")
lines_file = os.path.join(a.outdir, "Intersections.vtp")
SaveData(mesh_file, proxy=OutputPort(mesher, 0))
SaveData(nodes_file, proxy=OutputPort(mesher, 1))
SaveData(lines_file, proxy=OutputPort(mesher, 2))

view = CreateView("RenderView")
view.ViewSize = [1400, 1000]
view.OrientationAxesVisibility = 1
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
display = Show(OutputPort(mesher, 0), view)
display.SetRepresentationType("Surface With Edges")
ColorBy(display, ("CELLS", "SetId"))         # the picture: one colour per joint set
lut = GetColorTransferFunction("SetId")
lut.ApplyPreset("Rainbow Uniform", True)
display.RescaleTransferFunctionToDataRange(True, False)
display.EdgeColor = [0.25, 0.25, 0.3]
if mesher.GetDataInformation(2).GetNumberOfCells() > 0:  # the shared intersection lines
    lines = Show(OutputPort(mesher, 2), view)
    lines.ColorArrayName = ["POINTS", ""]  # solid colour
    lines.AmbientColor = lines.DiffuseColor = [0, 0, 0]
    lines.LineWidth = 3
view.CameraPosition = [1, -1.6, 1.1]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
picture = os.path.join(a.outdir, name + ".png")
SaveScreenshot(picture, view, ImageResolution=[1400, 1000])

field = mesher.GetDataInformation(0).DataInformation.GetFieldDataInformation()


def report(key):
    arr = field.GetArrayInformation(key)
    return arr.GetComponentRange(0)[1] if arr else float("nan")


def report_words(key):
    arr = field.GetArrayInformation(key)
    return arr.GetStringValue(0) if arr and arr.GetNumberOfStringValues() > 0 else "?"


method = {0: "Paper", 1: "Conforming"}.get(int(report("Method")), "?")
print("%s (method %s): %d nodes, %d triangles, particle radius %g, %d intersection lines, "
      "%d small features, relaxation: %s, quality min %.3f p01 %.3f mean %.3f, %.2f s in all"
      % (name, method, info.GetNumberOfPoints(), info.GetNumberOfCells(), report("ParticleRadius"),
         report("NumberOfIntersectionLines"), report("NumberOfSmallFeatures"), report_words("Relaxation"),
         report("QualityMinimum"), report("QualityP01"), report("QualityMean"), report("SecondsTotal")))
print("Mesh: " + os.path.abspath(mesh_file))
print("Nodes: " + os.path.abspath(nodes_file))
print("Intersections: " + os.path.abspath(lines_file))
print("Picture: " + os.path.abspath(picture))
