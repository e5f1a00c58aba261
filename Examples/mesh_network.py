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
JointA, JointB; empty for the paper's method), OUTDIR/<network>.png (the mesh coloured by joint
set with a legend, the intersection lines black, the domain box with axes, a title line) and
OUTDIR/<network>.title.txt (that title line: method, radius, node and triangle counts, radius
ratio), and prints where they are. The method is the plugin's default, Conforming (one node shared on every intersection),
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

field = mesher.GetDataInformation(0).DataInformation.GetFieldDataInformation()


def report(key):
    arr = field.GetArrayInformation(key)
    return arr.GetComponentRange(0)[1] if arr else float("nan")


def report_words(key):
    arr = field.GetArrayInformation(key)
    return arr.GetStringValue(0) if arr and arr.GetNumberOfStringValues() > 0 else "?"


method = {0: "Paper", 1: "Conforming"}.get(int(report("Method")), "?")
title = ("%s, method %s, r = %g: %s nodes, %s triangles; radius ratio min %.3f, 1st percentile %.3f, "
         "mean %.3f" % (name, method, report("ParticleRadius"), format(info.GetNumberOfPoints(), ","),
                        format(info.GetNumberOfCells(), ","), report("QualityMinimum"), report("QualityP01"),
                        report("QualityMean")))

# The picture: one colour per joint set with a legend, the intersection lines black and thick,
# the domain box with dark axis labels on a white background, the title line above.
view = CreateView("RenderView")
view.ViewSize = [1600, 1100]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 1
view.OrientationAxesLabelColor = [0, 0, 0]
display = Show(OutputPort(mesher, 0), view)
# Surface With Edges when the triangles are large enough on the picture to be seen; at a dense
# mesh the 1 px edges would cover the set colours (an edge-on joint turns the edges' grey).
dense = info.GetNumberOfCells() > 20000
display.SetRepresentationType("Surface" if dense else "Surface With Edges")
display.EdgeColor = [0.3, 0.3, 0.3]
display.Ambient, display.Diffuse = 0.25, 0.8  # a joint facing away from the light stays readable
ColorBy(display, ("CELLS", "SetId"))
# The plugin makes SetId's lookup table categorical (Plugin/JointMeshSettings.cxx: set N
# annotated "Set N" with its colour); keep the sets present only, each with its colour.
lut = GetColorTransferFunction("SetId")
default_annotations, default_colours = list(lut.Annotations), list(lut.IndexedColors)
colour_of = {default_annotations[2 * j]: default_colours[3 * j:3 * j + 3]
             for j in range(min(len(default_annotations) // 2, len(default_colours) // 3))}
low, high = (int(v) for v in info.GetCellDataInformation().GetArrayInformation("SetId").GetComponentRange(0))
annotations, colours = [], []
for value in range(low, high + 1):
    annotations += [str(value), "Set %d" % value]
    colours += colour_of.get(str(value), [0.6, 0.6, 0.6])
lut.InterpretValuesAsCategories = 1
lut.Annotations = annotations
lut.IndexedColors = colours
bar = GetScalarBar(lut, view)
bar.Title = "Joint set"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.TitleFontSize = bar.LabelFontSize = 20
bar.WindowLocation = "Any Location"
bar.Position = [0.9, 0.6]
bar.ScalarBarLength = 0.3
display.SetScalarBarVisibility(view, True)
if mesher.GetDataInformation(2).GetNumberOfCells() > 0:  # the shared intersection lines
    lines = Show(OutputPort(mesher, 2), view)
    lines.ColorArrayName = ["POINTS", ""]  # solid colour
    lines.AmbientColor = lines.DiffuseColor = [0, 0, 0]
    lines.LineWidth = 4
    lines.RenderLinesAsTubes = 1  # shaded tubes, with depth: drawn over the faces they lie on
    # A joint in front of a line still hides it.
# The domain box: the input's field array DomainBounds when present, else the joints' bounds.
domain = network.GetDataInformation().DataInformation.GetFieldDataInformation().GetArrayInformation("DomainBounds")
if domain is not None and domain.GetNumberOfComponents() * domain.GetNumberOfTuples() == 6:
    values = servermanager.Fetch(network).GetFieldData().GetArray("DomainBounds")
    bounds = [values.GetValue(i) for i in range(6)]
else:
    bounds = list(network.GetDataInformation().GetBounds())
box = Box(XLength=bounds[1] - bounds[0], YLength=bounds[3] - bounds[2], ZLength=bounds[5] - bounds[4],
          Center=[(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2])
outline = Show(box, view)
outline.SetRepresentationType("Outline")
outline.ColorArrayName = ["POINTS", ""]
outline.AmbientColor = outline.DiffuseColor = [0.15, 0.15, 0.15]
outline.LineWidth = 1.5
grid = outline.DataAxesGrid
grid.GridAxesVisibility = 1
grid.XTitle, grid.YTitle, grid.ZTitle = "x", "y", "z"
for axis in "XYZ":
    setattr(grid, axis + "TitleColor", [0, 0, 0])
    setattr(grid, axis + "LabelColor", [0.1, 0.1, 0.1])
    setattr(grid, axis + "TitleFontSize", 18)
    setattr(grid, axis + "LabelFontSize", 14)
grid.GridColor = [0.3, 0.3, 0.3]
text = Text(Text=title)
caption = Show(text, view)
caption.Color = [0, 0, 0]
caption.FontSize = 22
caption.WindowLocation = "Upper Center"
view.CameraPosition = [1, -1.6, 1.1]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
view.GetActiveCamera().Zoom(0.95)  # room for the axes labels at the corners
picture = os.path.join(a.outdir, name + ".png")
SaveScreenshot(picture, view, ImageResolution=[1600, 1100])
title_file = os.path.join(a.outdir, name + ".title.txt")
with open(title_file, "w") as f:
    f.write(title + "\n")

print("%s (method %s): %d nodes, %d triangles, particle radius %g, %d intersection lines, "
      "%d small features, relaxation: %s, quality min %.3f p01 %.3f mean %.3f, %.2f s in all"
      % (name, method, info.GetNumberOfPoints(), info.GetNumberOfCells(), report("ParticleRadius"),
         report("NumberOfIntersectionLines"), report("NumberOfSmallFeatures"), report_words("Relaxation"),
         report("QualityMinimum"), report("QualityP01"), report("QualityMean"), report("SecondsTotal")))
print("Title: " + title)
print("Mesh: " + os.path.abspath(mesh_file))
print("Nodes: " + os.path.abspath(nodes_file))
print("Intersections: " + os.path.abspath(lines_file))
print("Picture: " + os.path.abspath(picture))
