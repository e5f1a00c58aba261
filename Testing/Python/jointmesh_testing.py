# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared helpers of the pvpython/pvbatch tests: arguments, plugin loading, checks."""
import argparse
import math
import sys


def parse_args(extra=None):
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", required=True, help="path of the JointMesh plugin library")
    p.add_argument("--data", required=True, help="directory of the example networks")
    p.add_argument("--out", default=".", help="directory for outputs")
    for name, kw in (extra or {}).items():
        p.add_argument(name, **kw)
    return p.parse_args()


def load_plugin(path, ns):
    from paraview.simple import LoadPlugin
    LoadPlugin(path, remote=False, ns=ns)


class Checks:
    """Counts failed checks and prints each; exit() ends the test with the right status."""

    def __init__(self):
        self.failures = 0
        self.count = 0

    def check(self, ok, what):
        self.count += 1
        if not ok:
            self.failures += 1
            print("FAIL:", what, flush=True)
        return ok

    def exit(self):
        print("%d checks, %d failed" % (self.count, self.failures), flush=True)
        sys.exit(1 if self.failures else 0)


def field(pd, name):
    a = pd.GetFieldData().GetArray(name)
    return None if a is None else a.GetTuple1(0)


def field_string(pd, name):
    """The first value of a string field array (None when there is none)."""
    a = pd.GetFieldData().GetAbstractArray(name)
    return None if a is None or not a.IsA("vtkStringArray") or a.GetNumberOfValues() == 0 else a.GetValue(0)


def read_exodus(path):
    """VTK's own Exodus II reader on `path`, every element block loaded and read."""
    from vtkmodules.vtkIOExodus import vtkExodusIIReader
    r = vtkExodusIIReader()
    r.SetFileName(path)
    r.UpdateInformation()
    r.SetAllArrayStatus(vtkExodusIIReader.ELEM_BLOCK, 1)
    r.Update()
    return r


def newell_plane(points):
    """Unit normal (Newell) and centroid of a polygon given as a list of 3-tuples."""
    n = [0.0, 0.0, 0.0]
    k = len(points)
    for i in range(k):
        x0, y0, z0 = points[i]
        x1, y1, z1 = points[(i + 1) % k]
        n[0] += (y0 - y1) * (z0 + z1)
        n[1] += (z0 - z1) * (x0 + x1)
        n[2] += (x0 - x1) * (y0 + y1)
    length = math.sqrt(sum(c * c for c in n))
    c = [sum(p[j] for p in points) / k for j in range(3)]
    return [v / length for v in n], c


def polygon_area_perimeter(points):
    """Area and perimeter of a planar polygon in 3D."""
    n, _ = newell_plane(points)
    k = len(points)
    cross = [0.0, 0.0, 0.0]
    perimeter = 0.0
    for i in range(k):
        a, b = points[i], points[(i + 1) % k]
        cross[0] += a[1] * b[2] - a[2] * b[1]
        cross[1] += a[2] * b[0] - a[0] * b[2]
        cross[2] += a[0] * b[1] - a[1] * b[0]
        perimeter += math.dist(a, b)
    return abs(sum(n[j] * cross[j] for j in range(3))) / 2.0, perimeter


def cell_points(pd, cell):
    from vtkmodules.vtkCommonCore import vtkIdList
    ids = vtkIdList()
    pd.GetCellPoints(cell, ids)
    return [pd.GetPoint(ids.GetId(i)) for i in range(ids.GetNumberOfIds())], \
        [ids.GetId(i) for i in range(ids.GetNumberOfIds())]


def distributed_network(ProgrammableSource, case, path, distribution):
    """A programmable source of joints (dfn128 from `path`, or "hexagons:N": N regular hexagons
    from Python's own portable random generator, seed 7) where each rank keeps its share of
    the cells: all on piece 0 ("root"), cell i on piece i % pieces ("roundrobin"), or spatially
    ("spatial": slabs along x, each with an equal share of the joints by centroid)."""
    joints = ProgrammableSource(OutputDataSetType="vtkPolyData")
    joints.ScriptRequestInformation = """
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
self.GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
"""
    joints.Script = """
import math, random
from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
case, path, distribution = %r, %r, %r
info = self.GetOutputInformation(0)
piece, pieces = info.Get(sddp.UPDATE_PIECE_NUMBER()), info.Get(sddp.UPDATE_NUMBER_OF_PIECES())
polygons = []
if case.startswith("hexagons:"):
    n = int(case.split(":")[1])
    side = (n * math.pi ** 2 / 4.0) ** (1.0 / 3.0)
    rng = random.Random(7)
    for i in range(n):
        c = [side * rng.random() for _ in range(3)]
        nrm = [rng.gauss(0, 1) for _ in range(3)]
        ln = math.sqrt(math.fsum([x * x for x in nrm]))
        nrm = [x / ln for x in nrm]
        a = [1.0, 0.0, 0.0] if abs(nrm[0]) < 0.9 else [0.0, 1.0, 0.0]
        u = [a[1] * nrm[2] - a[2] * nrm[1], a[2] * nrm[0] - a[0] * nrm[2], a[0] * nrm[1] - a[1] * nrm[0]]
        lu = math.sqrt(math.fsum([x * x for x in u]))
        u = [x / lu for x in u]
        v = [nrm[1] * u[2] - nrm[2] * u[1], nrm[2] * u[0] - nrm[0] * u[2], nrm[0] * u[1] - nrm[1] * u[0]]
        r, phase = 0.75 + 0.5 * rng.random(), 2 * math.pi * rng.random()
        pts = []
        for k in range(6):
            t = phase + k * math.pi / 3
            pts.append([c[j] + r * (math.cos(t) * u[j] + math.sin(t) * v[j]) for j in range(3)])
        polygons.append((i + 1, 1, pts))
else:
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    full = reader.GetOutput()
    for cell in range(full.GetNumberOfCells()):
        ids = full.GetCell(cell).GetPointIds()
        pts = [list(full.GetPoint(ids.GetId(k))) for k in range(ids.GetNumberOfIds())]
        polygons.append((int(full.GetCellData().GetArray("JointId").GetTuple1(cell)),
                         int(full.GetCellData().GetArray("SetId").GetTuple1(cell)), pts))
out = self.GetPolyDataOutput()
points, polys = vtkPoints(), vtkCellArray()
points.SetDataTypeToDouble()
jid, sid = vtkIntArray(), vtkIntArray()
jid.SetName("JointId")
sid.SetName("SetId")
# "spatial": slabs along x of equal joint counts by centroid (ties by index), piece p the p-th.
slab = {}
if distribution == "spatial":
    order = sorted(range(len(polygons)), key=lambda i: (math.fsum(q[0] for q in polygons[i][2]), i))
    slab = {i: rank * pieces // len(polygons) for rank, i in enumerate(order)}
for i, (j, s, pts) in enumerate(polygons):
    mine = (piece == 0 if distribution == "root" else slab[i] == piece if distribution == "spatial"
            else i %% pieces == piece)
    if not mine:
        continue
    polys.InsertNextCell(len(pts))
    for p in pts:
        polys.InsertCellPoint(points.InsertNextPoint(p))
    jid.InsertNextValue(j)
    sid.InsertNextValue(s)
out.SetPoints(points)
out.SetPolys(polys)
out.GetCellData().AddArray(jid)
out.GetCellData().AddArray(sid)
""" % (case, path, distribution)
    return joints
