# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the JointNetworkReader proxy on the sample files of Testing/Data (joint counts,
vertices spot-checked against the files, arrays, DomainBounds), the project CSV and a disk CSV
(hand-computed hexagon), the forced Format and DiskVertexCount, a round trip through a project
CSV written here, every bad-input case with its file:line message captured from the VTK error
output (and an empty output), each sample split by JointSplitter, and, with --mesh, each sample
meshed by JointParticleMesher."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--samples": {"required": True, "help": "Testing/Data"},
                      "--mesh": {"action": "store_true", "help": "also mesh each sample"}})
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
os.makedirs(args.out, exist_ok=True)



def read(path, **props):
    """Runs a fresh reader on `path`; returns (proxy, output, the text of its VTK errors and
    warnings, each prefixed ERROR: or WARNING:), captured by observers of the reader object."""
    captured = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, text):
        captured.append("ERROR: " + text)

    @calldata_type(VTK_STRING)
    def on_warning(obj, event, text):
        captured.append("WARNING: " + text)

    r = JointNetworkReader(FileName=path, **props)
    vtk_reader = r.GetClientSideObject()
    vtk_reader.AddObserver("ErrorEvent", on_error)
    vtk_reader.AddObserver("WarningEvent", on_warning)
    r.UpdatePipeline()
    return r, vtk_reader.GetOutputDataObject(0), "\n".join(captured)


def strings(pd, name):
    a = pd.GetFieldData().GetAbstractArray(name)
    return None if a is None else [a.GetValue(i) for i in range(a.GetNumberOfValues())]


def polygon(pd, cell):
    return jt.cell_points(pd, cell)[0]


def close(p, q, tol=1e-12):
    return all(abs(a - b) <= tol * max(1.0, abs(b)) for a, b in zip(p, q))


def write(name, text):
    path = os.path.join(args.out, name)
    with open(path, "w") as f:
        f.write(text)
    return path


# ---- the sample files ------------------------------------------------------------------------
# (file, format, joints, {cell: [(vertex index, (x, y, z) as written in the file)]}, set ids)
samples = [
    ("porepy_example2.fab", "FracManFab", 10,
     # lines 20 and 23 of the file: fracture 1's nodes 1 and 4
     {0: [(0, (0.851465, 0.483574, 0.255428)), (3, (0.861235, 0.505001, 0.633969))],
      # fracture 2's node 2
      1: [(1, (0.366531, 0.485161, 0.418267))]}),
    ("dfnworks_user_polygons.dat", "DfnWorksDat", 9,
     # line 2: polygon 1's vertices 0 and 1; line 3: polygon 2's vertex 1
     {0: [(0, (4.97728915802, 2.43015327009, -10)), (1, (9.53982759336, 10, -2.29400701987))],
      1: [(1, (4.29285942282, -3.07086886713, -10))]}),
    ("porepy_benchmark_3d_case_3.csv", "PorePyCsv", 8,
     # line 2: polygon 1's vertices 0 and 3; line 3: polygon 2's vertex 1
     {0: [(0, (0.05, 0.25, 0.5)), (3, (0.05, 2, 0.5))],
      1: [(1, (0.5, 0.05, 0.05))]}),
]
readers = {}
for name, fmt, count, spots in samples:
    r, pd, text = read(os.path.join(args.samples, name))
    readers[name] = r
    c.check(pd.GetNumberOfCells() == count == pd.GetNumberOfPolys(), "%s: %d polygons (got %d)"
            % (name, count, pd.GetNumberOfCells()))
    c.check("ERROR" not in text, "%s: no error (%s)" % (name, text.strip()))
    if fmt == "FracManFab":
        # The sample's third header column is ambiguous (set id or property): a warning, not silence.
        c.check("WARNING" in text and "the column after nNodes" in text, "fab: the reader's remark is a warning")
    c.check(strings(pd, "NetworkFormat") == [fmt], "%s: format %s" % (name, fmt))
    cd = pd.GetCellData()
    ids, sets = cd.GetArray("JointId"), cd.GetArray("SetId")
    c.check(ids is not None and ids.GetDataTypeAsString() == "int", name + ": Int32 JointId")
    c.check(sets is not None and sets.GetDataTypeAsString() == "int", name + ": Int32 SetId")
    if ids is not None:
        c.check([ids.GetValue(i) for i in range(count)] == list(range(1, count + 1)),
                name + ": JointId 1..%d in file order" % count)
    for cell, vertices in spots.items():
        pts = polygon(pd, cell)
        for k, xyz in vertices:
            c.check(close(pts[k], xyz), "%s: joint %d vertex %d = %s (got %s)" % (name, cell + 1, k, xyz, pts[k]))
    # Every joint is planar (the formats give planar polygons).
    worst = 0.0
    for cell in range(pd.GetNumberOfCells()):
        pts = polygon(pd, cell)
        n, centre = jt.newell_plane(pts)
        worst = max(worst, max(abs(sum(n[j] * (p[j] - centre[j]) for j in range(3))) for p in pts))
    c.check(worst < 1e-5, "%s: every joint planar (%.2g)" % (name, worst))

# The FracMan sample: 4 nodes a fracture, its property and its FORMAT keys.
pd = readers["porepy_example2.fab"].GetClientSideObject().GetOutputDataObject(0)
c.check(pd.GetNumberOfPoints() == 40, "fab: No_Nodes = 40 points")
t = pd.GetCellData().GetArray("Transmissivity")
c.check(t is not None and t.GetDataTypeAsString() == "double" and t.GetNumberOfTuples() == 10,
        "fab: the property Transmissivity as a double cell array")
c.check("XAxis = East" in (strings(pd, "Metadata") or []), "fab: the FORMAT keys as Metadata")
# The PorePy CSV sample: its domain line "0,0,0,1,2.25,1" as DomainBounds (x, x, y, y, z, z).
pd = readers["porepy_benchmark_3d_case_3.csv"].GetClientSideObject().GetOutputDataObject(0)
b = pd.GetFieldData().GetArray("DomainBounds")
c.check(b is not None and [b.GetValue(i) for i in range(b.GetNumberOfValues())] == [0, 1, 0, 2.25, 0, 1],
        "PorePy CSV: DomainBounds 0 1 0 2.25 0 1")
pd = readers["dfnworks_user_polygons.dat"].GetClientSideObject().GetOutputDataObject(0)
c.check(pd.GetFieldData().GetArray("DomainBounds") is None, "dfnWorks: no domain, no DomainBounds")

# ReaderFactory: File > Open (OpenDataFile) picks this reader for .fab and .dat, not for .csv.
for name, expected in (("porepy_example2.fab", "JointNetworkReader"),
                       ("dfnworks_user_polygons.dat", "JointNetworkReader")):
    proxy = OpenDataFile(os.path.join(args.samples, name))
    c.check(proxy is not None and proxy.GetXMLName() == expected, "OpenDataFile(%s) uses %s" % (name, expected))
# CanReadFile: a .dat file that is no network (here a Tecplot file) goes to another reader.
tecplot = write("tecplot.dat", 'TITLE = "not a network"\nVARIABLES = "X", "Y", "Z"\nZONE I=2, F=POINT\n0 0 0\n1 1 1\n')
try:
    proxy = OpenDataFile(tecplot)
except RuntimeError:
    proxy = None
c.check(proxy is None or proxy.GetXMLName() != "JointNetworkReader", "a Tecplot .dat is not taken by this reader (%s)"
        % (proxy.GetXMLName() if proxy else None))

# A FracMan file with SETS and two PROPERTIES on the header line ("id nNodes set prop1 prop2").
named = write("named.fab",
              "BEGIN FORMAT\nNo_Fractures = 2\nNo_Nodes = 6\nNo_Properties = 2\nEND FORMAT\n"
              "BEGIN PROPERTIES\nProp1 = (Real*4) \"Transmissivity\"\nProp2 = (Real*4) \"Aperture\"\n"
              "END PROPERTIES\nBEGIN SETS\nSet1 = \"NE steep\"\nSet2 = \"flat\"\nEND SETS\n"
              "BEGIN FRACTURE\n5 3 2 1e-6 0.25\n1 0 0 0\n2 1 0 0\n3 0 1 0\n0 0 0 1\n"
              "6 3 1 2e-6 0.5\n1 0 0 1\n2 1 0 1\n3 0 1 1\n0 0 0 -1\nEND FRACTURE\n")
r, pd, text = read(named)
cd = pd.GetCellData()
c.check(text == "" and pd.GetNumberOfCells() == 2, "named.fab: 2 fractures, no remark (%s)" % text)
c.check([cd.GetArray("JointId").GetValue(i) for i in range(2)] == [5, 6] and
        [cd.GetArray("SetId").GetValue(i) for i in range(2)] == [2, 1], "named.fab: ids 5, 6 of sets 2, 1")
c.check([cd.GetArray("Aperture").GetValue(i) for i in range(2)] == [0.25, 0.5] and
        [cd.GetArray("Transmissivity").GetValue(i) for i in range(2)] == [1e-6, 2e-6],
        "named.fab: properties Aperture and Transmissivity per fracture")
c.check(strings(pd, "SetNames") == ["", "NE steep", "flat"] and pd.GetFieldData().GetArray("SetNameIds") is None,
        "named.fab: SetNames[SetId] (\"\" for set 0 without a name), no SetNameIds")
c.check(polygon(pd, 1) == [(0, 0, 1), (1, 0, 1), (0, 1, 1)], "named.fab: fracture 6's nodes")

# ---- the project CSV ---------------------------------------------------------------------------
r, pd, text = read(os.path.join(args.data, "two_joints.csv"))
c.check(strings(pd, "NetworkFormat") == ["ProjectCsv"], "two_joints.csv is a project CSV")
c.check(pd.GetNumberOfCells() == 2, "two_joints: 2 joints")
c.check(polygon(pd, 0) == [(0, 3, 3), (0, -3, 3), (0, -3, -3), (0, 3, -3)], "two_joints: joint A as in the file")
c.check(polygon(pd, 1)[2] == (-2, 4, 0), "two_joints: joint B vertex 2")
c.check([pd.GetCellData().GetArray("SetId").GetValue(i) for i in range(2)] == [1, 2], "two_joints: sets 1, 2")
r, pd, text = read(os.path.join(args.data, "dfn128.csv"))
sets = pd.GetCellData().GetArray("SetId")
c.check(pd.GetNumberOfCells() == 128, "dfn128: 128 joints")
c.check([sum(1 for i in range(128) if sets.GetValue(i) == s) for s in (1, 2, 3)] == [43, 43, 42],
        "dfn128: 43, 43, 42 joints per set")

# ---- a disk CSV: hand-computed hexagons --------------------------------------------------------
# Disk 7: centre (1, 2, 3), radius 0.5, dip direction 90, dip 90: the vertical plane x = 1 (upward
# normal (1, 0, 0)); vertex 0 down-dip of the centre, i.e. (1, 2, 2.5), vertex 3 opposite (1, 2, 3.5).
disk = write("disks.csv", "id,cx,cy,cz,radius,dip_direction,dip,set,aperture\n"
             "7,1,2,3,0.5,90,90,2,0.001\n8,0,0,0,1,0,0,1,0.002\n")
r, pd, text = read(disk)
c.check(strings(pd, "NetworkFormat") == ["DiskCsv"], "disk CSV detected")
c.check(pd.GetNumberOfCells() == 2 and pd.GetNumberOfPoints() == 12, "2 hexagons (DiskVertexCount 6)")
hexagon = polygon(pd, 0)
c.check(close(hexagon[0], (1, 2, 2.5)), "disk 7 vertex 0 down-dip %s" % (hexagon[0],))
c.check(close(hexagon[3], (1, 2, 3.5)), "disk 7 vertex 3 up-dip %s" % (hexagon[3],))
c.check(all(abs(p[0] - 1) < 1e-12 and abs(math.dist(p, (1, 2, 3)) - 0.5) < 1e-12 for p in hexagon),
        "disk 7: every vertex in x = 1 at distance 0.5 of the centre")
c.check(all(abs(p[2]) < 1e-12 and abs(math.hypot(p[0], p[1]) - 1) < 1e-12 for p in polygon(pd, 1)),
        "disk 8: horizontal, on the unit circle")
cd = pd.GetCellData()
c.check([cd.GetArray("JointId").GetValue(i) for i in range(2)] == [7, 8], "disk ids 7, 8")
c.check([cd.GetArray("SetId").GetValue(i) for i in range(2)] == [2, 1], "disk sets 2, 1")
c.check(cd.GetArray("aperture") is not None and cd.GetArray("aperture").GetValue(1) == 0.002,
        "disk CSV: a further column as a cell array")
c.check(cd.GetArray("radius") is not None and cd.GetArray("radius").GetValue(0) == 0.5, "disk CSV: radius array")
r, pd, text = read(disk, DiskVertexCount=12)
c.check(pd.GetNumberOfPoints() == 24 and len(polygon(pd, 0)) == 12, "DiskVertexCount 12: dodecagons")

# ---- the forced format -------------------------------------------------------------------------
# The PorePy sample read as a project CSV: its domain line "0,0,0,1,2.25,1" is an id, a set id
# and only 4 coordinates: an error at line 1.
r, pd, text = read(os.path.join(args.samples, "porepy_benchmark_3d_case_3.csv"), Format="Project CSV")
c.check("ERROR" in text and pd.GetNumberOfCells() == 0 and
        "porepy_benchmark_3d_case_3.csv:1: a joint needs an id, a set id and at least 3 vertices" in text,
        "forced Project CSV on a PorePy file: an error at line 1 (%s)" % text.strip()[-200:])
r, pd, text = read(os.path.join(args.samples, "porepy_benchmark_3d_case_3.csv"), Format="PorePy CSV")
c.check(pd.GetNumberOfCells() == 8, "forced PorePy CSV reads the 8 polygons")

# ---- round trip: a generated network through a project CSV written here --------------------------
# Three sets of 5, 4 and 3 joints: the default table's rows with their counts changed.
default_sets = list(JointNetworkSource().Sets)
for k, n in enumerate((5, 4, 3)):
    default_sets[16 * k] = n  # column 0 of a row (16 numbers) is Count
src = JointNetworkSource(Sets=default_sets, RandomSeed=7)
src.UpdatePipeline()
gen = src.GetClientSideObject().GetOutputDataObject(0)
rows = ["joint_id,set_id,vertices..."]
for cell in range(gen.GetNumberOfCells()):
    pts = polygon(gen, cell)
    rows.append(",".join([str(gen.GetCellData().GetArray("JointId").GetValue(cell)),
                          str(gen.GetCellData().GetArray("SetId").GetValue(cell))] +
                         [repr(x) for p in pts for x in p]))
r, back, text = read(write("roundtrip.csv", "\n".join(rows) + "\n"))
c.check(back.GetNumberOfCells() == gen.GetNumberOfCells() == 12, "round trip: 12 joints")
same = all(polygon(back, i) == polygon(gen, i) for i in range(gen.GetNumberOfCells()))
c.check(same, "round trip: every vertex bit-identical")
for name in ("JointId", "SetId"):
    a, b = gen.GetCellData().GetArray(name), back.GetCellData().GetArray(name)
    c.check([a.GetValue(i) for i in range(12)] == [b.GetValue(i) for i in range(12)], "round trip: " + name)

# ---- bad input: each message names the file and the line; nothing is output ---------------------
fab_head = ("BEGIN FORMAT\nFormat = Ascii\nNo_Fractures = 1\nNo_TessFractures = 0\nNo_Nodes = 4\n"
            "No_Properties = 0\nEND FORMAT\nBEGIN FRACTURE\n1 4 2\n")
fab_nodes = "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n0 0 0 1\nEND FRACTURE\n"
bad = [
    ("number.fab", fab_head + fab_nodes.replace("2 1 0 0", "2 1.0.0 0 0"), ":11: x is not a number: '1.0.0'"),
    ("fewnodes.fab", fab_head + "1 0 0 0\n2 1 0 0\n3 1 1 0\n0 0 0 1\nEND FRACTURE\n",
     ":13: fracture 1 declares 4 nodes but has 3 before its normal line"),
    ("count.fab", fab_head.replace("No_Fractures = 1", "No_Fractures = 2") + fab_nodes,
     ":3: No_Fractures = 2 but the file holds 1 fractures"),
    ("tess.fab", fab_head + fab_nodes + "BEGIN TESSFRACTURE\n2 3 1 1\n1 0 0 0\nEND TESSFRACTURE\n",
     ":19: tessellated fracture 2 declares 3 nodes but has 1"),
    ("count.dat", "nPolygons: 3\n3 {0, 0, 0} {1, 0, 0} {0, 1, 0}\n3 {0,0,1} {1,0,1} {0,1,1}\n",
     ":1: nPolygons: 3 but the file has 2 polygon lines"),
    ("vertices.dat", "nPolygons: 1\n4 {0, 0, 0} {1, 0, 0} {0, 1, 0}\n", ":2: the line declares 4 vertices but lists 3"),
    ("number.dat", "nPolygons: 1\n3 {0, 0, 0} {1, O, 0} {0, 1, 0}\n", ":2: vertex 1 y is not a number: 'O'"),
    ("coords.csv", "0,0,0,1,1,1\n0,0,0,1,0,0,1,1,0,0,1\n", ":2: 11 coordinates is not a whole number of vertices"),
    ("number.csv", "0,0,0,1,1,1\n0,0,0,1,0,0,1,1,0\n0,0,0,1,0,0,1,a,0\n", ":3: field 8 is not a number: 'a'"),
    ("dip.csv", "id,cx,cy,cz,radius,dip_direction,dip,set\n1,0,0,0,1,0,0,1\n2,0,0,0,1,0,9x,1\n",
     ":3: field 7 (dip) is not a number: '9x'"),
    ("fields.csv", "id,cx,cy,cz,radius,dip_direction,dip,set\n1,0,0,0,1,0,5\n", ":2: 7 fields, the header has 8"),
    ("project.csv", "joint_id,set_id,vertices...\n1,1,0,0,0,1,0,0,1,1,0\n2,1,0,0,0,1,0,0,1,x,0\n",
     ":3: field 10 is not a number: 'x'"),
    ("radius.csv", "id,cx,cy,cz,radius,dip_direction,dip\n1,0,0,0,-1,0,5\n", ":2: the radius must be positive"),
]
for name, text_in, expected in bad:
    path = write(name, text_in)
    r, pd, text = read(path)
    c.check("ERROR" in text and (name + expected) in text,
            "%s: error '%s%s' (got: %s)" % (name, name, expected, text.strip()[-300:]))
    c.check(pd.GetNumberOfCells() == 0 and pd.GetNumberOfPoints() == 0, name + ": nothing output")
r, pd, text = read(os.path.join(args.out, "missing-file.fab"))
c.check("ERROR" in text and "missing-file.fab" in text, "a missing file is an error naming it")

# ---- each sample split by JointSplitter: the faces of a joint cover exactly its area -------------
for name, fmt, count, spots in samples:
    joints = readers[name].GetClientSideObject().GetOutputDataObject(0)
    splitter = JointSplitter(Input=readers[name])
    splitter.UpdatePipeline()
    faces = splitter.GetClientSideObject().GetOutputDataObject(0)
    segments = splitter.GetClientSideObject().GetOutputDataObject(1)
    area = {joints.GetCellData().GetArray("JointId").GetValue(i):
            jt.polygon_area_perimeter(polygon(joints, i))[0] for i in range(count)}
    covered = {}
    fid = faces.GetCellData().GetArray("JointId")
    for i in range(faces.GetNumberOfCells()):
        covered[fid.GetValue(i)] = covered.get(fid.GetValue(i), 0) + jt.polygon_area_perimeter(polygon(faces, i))[0]
    worst = max(abs(covered.get(j, 0) - a) / a for j, a in area.items())
    c.check(faces.GetNumberOfCells() > count and set(covered) == set(area) and worst < 1e-9,
            "%s: split into %d faces covering each joint's area (worst %.1e)" % (name, faces.GetNumberOfCells(), worst))
    c.check(segments.GetNumberOfCells() > 0, "%s: %d intersection segments" % (name, segments.GetNumberOfCells()))

# ---- end to end: each sample meshed by JointParticleMesher ---------------------------------------
# The step limit (300) keeps the test fast whether or not the relaxation converges on a sample (the
# convergence is printed, not asserted). Asserted: every joint has triangles, and every node
# within the relaxer's bounds (E14, docs/METHOD.md): 2r of its joint's plane (the relaxer keeps
# each face on its particles' least-squares plane, it does not pin it to the joint's plane) and
# 10r in the plane from its seed, so within sqrt(2^2 + 10^2) r = 10.2r of its joint's bounding
# box; 1% more for the plane refit, as in Testing/Python/TestMesher.py. Tighten once the solver
# projects onto the joint's plane and keeps particles in their faces.
E14_PLANE = 2.02
E14_BOX = 1.01 * math.hypot(2, 10)


def check_mesh(name, joints, mesh):
    r = jt.field(mesh, "ParticleRadius")
    planes = {}
    jid = joints.GetCellData().GetArray("JointId")
    for i in range(joints.GetNumberOfCells()):
        pts = polygon(joints, i)
        n, centre = jt.newell_plane(pts)
        lo = [min(p[k] for p in pts) for k in range(3)]
        hi = [max(p[k] for p in pts) for k in range(3)]
        planes[jid.GetValue(i)] = (n, centre, lo, hi)
    tj = mesh.GetCellData().GetArray("JointId")
    meshed, off_plane, outside = set(), 0.0, 0.0
    for t in range(mesh.GetNumberOfCells()):
        j = tj.GetValue(t)
        meshed.add(j)
        n, centre, lo, hi = planes[j]
        for p in polygon(mesh, t):
            off_plane = max(off_plane, abs(sum(n[k] * (p[k] - centre[k]) for k in range(3))) / r)
            outside = max(outside, max(max(lo[k] - p[k], p[k] - hi[k]) for k in range(3)) / r)
    c.check(mesh.GetNumberOfCells() > 0 and meshed == set(planes),
            "%s: every joint has triangles (%d triangles, %d of %d joints)"
            % (name, mesh.GetNumberOfCells(), len(meshed), len(planes)))
    c.check(off_plane < E14_PLANE,
            "%s: every node within 2r of its joint's plane (worst %.3g r)" % (name, off_plane))
    c.check(outside < E14_BOX,
            "%s: every node within 10.2r of its joint's box (worst %.3g r out)" % (name, outside))
    print(name, "worst %.3g r off the plane, %.3g r out of the box;" % (off_plane, outside),
          {k: jt.field(mesh, k) for k in ("ParticleRadius", "NumberOfParticles", "NumberOfSteps")},
          flush=True)


if args.mesh:
    for name, fmt, count, spots in samples:
        mesher = JointParticleMesher(Input=readers[name], MaximumNumberOfSteps=300)
        mesher.UpdatePipeline()
        check_mesh(name, readers[name].GetClientSideObject().GetOutputDataObject(0),
                   mesher.GetClientSideObject().GetOutputDataObject(0))
    # The PorePy sample's domain (field array DomainBounds) is what ClipToDomain clips to.
    mesher = JointParticleMesher(Input=readers["porepy_benchmark_3d_case_3.csv"], ClipToDomain=1,
                                 MaximumNumberOfSteps=300)
    mesher.UpdatePipeline()
    mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
    mb, tol = mesh.GetBounds(), E14_BOX * jt.field(mesh, "ParticleRadius")
    box = (0, 1, 0, 2.25, 0, 1)
    c.check(all(box[2 * k] - tol <= mb[2 * k] and mb[2 * k + 1] <= box[2 * k + 1] + tol for k in range(3)),
            "PorePy sample with ClipToDomain: the mesh %s within 10.2r of the file's domain %s" % (mb, box))

c.exit()
