# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: issue 13's done-when round trip. Testing/Data/two_sets_properties.fab (4 joints in 2
sets with Transmissivity, Storativity, Aperture; their values are written out below) is read,
meshed with both methods and saved as .vtu and .exo (through Joint Mesh To Unstructured Grid and
ParaView's own writers) and .msh (the plugin's gmsh writer). Every triangle carries its joint's
values: on the Mesh, in the .vtu and the .exo read back with VTK's readers, and in the .msh read
back with gmsh (triangle -> physical group -> the CSV's joint). The Exodus file has one element
block per set (or per joint) with the right triangle counts and the intersection lines as a block
of bars; its nodes are the Mesh's points, once. The reader's SetNames is indexed by SetId."""
import csv
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--file": {"required": True}, "--gmsh": {"type": int, "default": 1}})
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet  # noqa: E402
from vtkmodules.vtkIOExodus import vtkExodusIIReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()

# The file's values, joint id -> (set, Transmissivity, Storativity, Aperture).
FILE = {1: (1, 1e-6, 1e-5, 1e-4), 2: (1, 2e-6, 2e-5, 2e-4), 3: (2, 3e-6, 3e-5, 3e-4), 4: (2, 4e-6, 4e-5, 4e-4)}
PROPS = ("Transmissivity", "Storativity", "Aperture")


def close(a, b):
    return math.isclose(a, b, rel_tol=1e-6)  # the file's Real*4 values may pass through float


def check_cells(ds, what, cells=None):
    """Every cell of `cells` (default all) has its JointId's SetId and properties."""
    cd = ds.GetCellData()
    arrays = {n: cd.GetArray(n) for n in ("JointId", "SetId") + PROPS}
    missing = [n for n, a in arrays.items() if a is None]
    if not c.check(not missing, "%s: cell arrays %s" % (what, missing or "all there")):
        return
    bad = 0
    for i in cells if cells is not None else range(ds.GetNumberOfCells()):
        joint = int(arrays["JointId"].GetTuple1(i))
        values = FILE.get(joint)
        if values is None or int(arrays["SetId"].GetTuple1(i)) != values[0] or not all(
                close(arrays[n].GetTuple1(i), v) for n, v in zip(PROPS, values[1:])):
            bad += 1
    c.check(bad == 0, "%s: every triangle carries its joint's file values (%d wrong)" % (what, bad))


reader = JointNetworkReader(FileName=args.file)
reader.UpdatePipeline()
network = servermanager.Fetch(reader)
names = network.GetFieldData().GetAbstractArray("SetNames")
c.check(names is not None and [names.GetValue(i) for i in range(names.GetNumberOfValues())] == ["", "steep", "flat"],
        "SetNames[SetId] is the set's name, '' for id 0")
c.check(network.GetFieldData().GetAbstractArray("SetNameIds") is None, "no SetNameIds any more")
check_cells(network, "the reader's joints")
os.makedirs(args.out, exist_ok=True)

for method in ("Conforming", "Paper"):
    mesher = JointParticleMesher(Input=reader, Method=method, ParticleRadius=0.08)
    mesher.UpdatePipeline()
    mesh = servermanager.Fetch(mesher)
    lines = servermanager.Fetch(mesher, idx=2)
    n_tri = mesh.GetNumberOfCells()
    c.check(n_tri > 0, "%s: %d triangles" % (method, n_tri))
    check_cells(mesh, method + " Mesh")
    joint_of = [int(mesh.GetCellData().GetArray("JointId").GetValue(i)) for i in range(n_tri)]
    per_set = {s: sum(1 for j in joint_of if FILE[j][0] == s) for s in (1, 2)}
    per_joint = {j: joint_of.count(j) for j in FILE}
    bars = sum(lines.GetCell(i).GetNumberOfPoints() - 1 for i in range(lines.GetNumberOfCells()))
    c.check((bars > 0) == (method == "Conforming"), "%s: %d intersection segments" % (method, bars))

    # ---- .vtu: an unstructured grid with MaterialIDs = SetId ---------------------------------
    grid = JointMeshToUnstructuredGrid(Input=OutputPort(mesher, 0))
    vtu = os.path.join(args.out, "formats_%s.vtu" % method)
    SaveData(vtu, proxy=grid)
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(vtu)
    r.Update()
    u = r.GetOutput()
    c.check(u.GetNumberOfCells() == n_tri and u.GetNumberOfPoints() == mesh.GetNumberOfPoints(),
            "%s .vtu: %d cells, %d points as the Mesh" % (method, u.GetNumberOfCells(), u.GetNumberOfPoints()))
    check_cells(u, method + " .vtu")
    m = u.GetCellData().GetArray("MaterialIDs")
    c.check(m is not None and m.GetDataTypeAsString() == "int" and all(
        m.GetValue(i) == FILE[joint_of[i]][0] for i in range(n_tri)), "%s .vtu: int MaterialIDs = SetId" % method)

    # .pvtu (one piece here): the same cells and values through the parallel reader.
    pvtu = os.path.join(args.out, "formats_%s.pvtu" % method)
    SaveData(pvtu, proxy=grid)
    r = vtkXMLPUnstructuredGridReader()
    r.SetFileName(pvtu)
    r.Update()
    c.check(r.GetOutput().GetNumberOfCells() == n_tri, "%s .pvtu: %d cells" % (method, r.GetOutput().GetNumberOfCells()))
    check_cells(r.GetOutput(), method + " .pvtu")

    # ---- .exo: ParaView's Exodus II writer, blocks per set / per joint, bars -------------------
    for by, expected in (("SetId", per_set), ("JointId", per_joint)):
        grid = JointMeshToUnstructuredGrid(Input=OutputPort(mesher, 0), MaterialIDsFrom=by, IntersectionBars=1)
        # ParaView 5.11's Exodus writer lists .e .ex2 .ex2v2 .exoII .g .gen for Save Data, not
        # .exo: by SetId through SaveData as .e, by JointId with the writer named, as .exo.
        exo = os.path.join(args.out, "formats_%s_%s.%s" % (method, by, "e" if by == "SetId" else "exo"))
        if os.path.exists(exo):
            os.remove(exo)
        if by == "SetId":
            SaveData(exo, proxy=grid)
        else:
            writer = ExodusIIWriter(FileName=exo, Input=grid)
            writer.UpdatePipeline()
            Delete(writer)
        r = jt.read_exodus(exo)
        c.check(r.GetNumberOfNodesInFile() == mesh.GetNumberOfPoints(),
                "%s .exo by %s: %d nodes, the Mesh's points once" % (method, by, r.GetNumberOfNodesInFile()))
        blocks = r.GetOutput().GetBlock(0)
        found = {}
        for b in range(blocks.GetNumberOfBlocks()):
            block_id = r.GetObjectId(vtkExodusIIReader.ELEM_BLOCK, b)
            ds = blocks.GetBlock(b)
            found[block_id] = (ds.GetNumberOfCells(), ds.GetCellType(0) if ds.GetNumberOfCells() else None, ds)
        want = {key + 1: (count, 5) for key, count in expected.items()}  # block id MaterialIDs + 1
        if bars:
            want[max(want) + 1] = (bars, 3)  # the bars' block: 2-node lines (VTK_LINE)
        c.check({k: v[:2] for k, v in found.items()} == want,
                "%s .exo by %s: blocks {id: (cells, type)} %s, expected %s" % (
                    method, by, {k: v[:2] for k, v in found.items()}, want))
        for block_id, (count, cell_type, ds) in found.items():
            if cell_type == 5:
                check_cells(ds, "%s .exo by %s block %d" % (method, by, block_id))
            elif cell_type == 3:
                a, b_ = ds.GetCellData().GetArray("JointA"), ds.GetCellData().GetArray("JointB")
                pairs = {(int(a.GetTuple1(i)), int(b_.GetTuple1(i))) for i in range(count)} if a and b_ else set()
                c.check(pairs == {(1, 2), (1, 3), (2, 3)}, "%s .exo bars: JointA/JointB pairs %s" % (method, pairs))

    # ---- .msh: the plugin's gmsh writer, read back with gmsh --------------------------------
    if args.gmsh:
        import gmsh
        msh = os.path.join(args.out, "formats_%s.msh" % method)
        SaveData(msh, proxy=OutputPort(mesher, 0))
        with open(msh + ".csv", newline="") as f:
            joint_of_tag = {int(row["tag"]): int(row["joint_id"]) for row in csv.DictReader(f)}
        gmsh.initialize(["gmsh", "-v", "0"])
        gmsh.open(msh)
        node_tags, _, _ = gmsh.model.mesh.getNodes()
        c.check(len(node_tags) == mesh.GetNumberOfPoints(), "%s .msh: %d nodes" % (method, len(node_tags)))
        wrong = counted = 0
        for dim, tag in gmsh.model.getPhysicalGroups(2):
            joint = joint_of_tag.get(tag)
            for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
                _, elements, _ = gmsh.model.mesh.getElements(2, entity)
                for element in (elements[0] if elements else []):
                    counted += 1
                    wrong += joint is None or joint_of[int(element) - 1] != joint  # element tag = cell id + 1
        gmsh.finalize()
        print("%s: %d nodes, %d triangles (sets %s, joints %s), %d intersection bars" % (
            method, mesh.GetNumberOfPoints(), n_tri, per_set, per_joint, bars), flush=True)
        c.check(counted == n_tri and wrong == 0, "%s .msh: %d triangles, each in its joint's group (%d wrong), "
                "so each has its file values through the CSV" % (method, counted, wrong))
c.exit()
