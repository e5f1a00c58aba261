# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the per-joint properties of a FracMan .fab reach the mesh. porepy_example2.fab
declares "Transmissivity"; it is read with the Joint Network Reader, meshed with both methods,
and every triangle's Transmissivity must equal its joint's value in the file, parsed here
independently (the column after nNodes of each fracture header). The sample's values are all 1,
so a copy with a distinct value per fracture (1e-7 * id) is checked too."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--file": {"required": True, "help": "the .fab file"}})
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
c = jt.Checks()


def fab_values(path):
    """{fracture id: Transmissivity} from the FRACTURE section: header `id nNodes value`."""
    values = {}
    lines = open(path).read().splitlines()
    i = lines.index("BEGIN FRACTURE") + 1
    while lines[i].strip() != "END FRACTURE":
        head = lines[i].split()
        values[int(head[0])] = float(head[2])
        i += 1 + int(head[1]) + 1  # the nodes, then the normal line `0 nx ny nz`
    return values


def distinct_copy(path, out):
    """The file with the value column replaced by 1e-7 * id (not a whole number: no set id)."""
    lines = open(path).read().splitlines()
    i = lines.index("BEGIN FRACTURE") + 1
    while lines[i].strip() != "END FRACTURE":
        head = lines[i].split()
        lines[i] = "%s %s %.17g" % (head[0], head[1], 1e-7 * int(head[0]))
        i += 1 + int(head[1]) + 1
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    return out


def check_file(path):
    expected = fab_values(path)
    c.check(len(expected) == 10, "%s: 10 fractures parsed (got %d)" % (path, len(expected)))
    reader = JointNetworkReader(FileName=path)
    for method in (0, 1):  # Paper, Conforming
        mesher = JointParticleMesher(Input=reader, Method=method, ParticleRadius=0.03)
        mesher.UpdatePipeline()
        mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
        ids = mesh.GetCellData().GetArray("JointId")
        t = mesh.GetCellData().GetArray("Transmissivity")
        what = "%s, method %d" % (os.path.basename(path), method)
        if not c.check(ids is not None and t is not None, what + ": JointId and Transmissivity on the mesh"):
            continue
        n = mesh.GetNumberOfCells()
        c.check(n > 100, what + ": a mesh (%d triangles)" % n)
        wrong = [i for i in range(n) if t.GetTuple1(i) != expected.get(int(ids.GetTuple1(i)))]
        c.check(not wrong, what + ": %d of %d triangles with another Transmissivity than their joint's" % (len(wrong), n))
        meshed = {int(ids.GetTuple1(i)) for i in range(n)}
        c.check(meshed == set(expected), what + ": every fracture meshed (%s)" % sorted(meshed))
        nodes = mesher.GetClientSideObject().GetOutputDataObject(1)
        nt = nodes.GetPointData().GetArray("Transmissivity")
        nid = nodes.GetPointData().GetArray("JointId")
        c.check(nt is not None and all(nt.GetTuple1(i) == expected[int(nid.GetTuple1(i))]
                                       for i in range(nodes.GetNumberOfPoints())), what + ": node values")
        Delete(mesher)
    Delete(reader)


check_file(args.file)
check_file(distinct_copy(args.file, os.path.join(args.out, "properties", "distinct.fab")))
c.exit()
