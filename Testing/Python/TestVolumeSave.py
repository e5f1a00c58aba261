# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the volume mesh saved for solvers through the plugin (issue 14). three_orthogonal,
clipped to the box [-1.5, 1.5]^3, meshed by JointVolumeMesher; its VolumeWithJointFaces output
saved
- as Exodus II by ParaView's own ExodusIIWriter, and read back with VTK's Exodus reader: one
  element block of tetrahedra (id 1) and one block of triangles per joint (id JointId + 2), the
  node count that of the volume, and every triangle of a joint block a face of two tetrahedra of
  the rock block (the joint faces found again, matched by their nodes' coordinates);
- as gmsh MSH 4.1 by the plugin's JointVolumeGmshWriter (Save Data picks it for an unstructured
  grid and .msh), and read back by gmsh itself (--gmsh 1): the nodes, the 3D group rock with
  every tetrahedron, a 2D group joint_<id> per joint with its triangles."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--gmsh": {"type": int, "default": 1}})
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.vtkIOExodus import vtkExodusIIReader  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
box = [-1.5, 1.5, -1.5, 1.5, -1.5, 1.5]
reader = XMLPolyDataReader(FileName=[os.path.join(args.data, "three_orthogonal.vtp")])
mesher = JointParticleMesher(Input=reader, ParticleRadius=0.2, ClipToDomain=1, DomainBounds=box)
volume = JointVolumeMesher(Input=OutputPort(mesher, 0), DomainBounds=box)
volume.UpdatePipeline()
grid = volume.GetClientSideObject().GetOutputDataObject(0)
faces = volume.GetClientSideObject().GetOutputDataObject(1)
both = volume.GetClientSideObject().GetOutputDataObject(2)
n_tet, n_tri, n_pts = grid.GetNumberOfCells(), faces.GetNumberOfCells(), grid.GetNumberOfPoints()
jid = faces.GetCellData().GetArray("JointId")
per_joint = {}
for i in range(n_tri):
    per_joint[int(jid.GetValue(i))] = per_joint.get(int(jid.GetValue(i)), 0) + 1
print("volume: %d tetrahedra, %d points, joint triangles per joint %s" % (n_tet, n_pts, per_joint), flush=True)
c.check(n_tet > 0 and len(per_joint) == 3, "three_orthogonal meshed: %d tetrahedra, joints %s" % (n_tet, sorted(per_joint)))
c.check(both.GetNumberOfCells() == n_tet + n_tri, "VolumeWithJointFaces: the tetrahedra and the joint triangles")
os.makedirs(args.out, exist_ok=True)

# ---- Exodus II: ParaView's writer, element blocks from ElementBlockIds ----------------------------
exo = os.path.join(args.out, "volume_three_orthogonal.exo")
if os.path.exists(exo):
    os.remove(exo)
writer = ExodusIIWriter(FileName=exo, Input=OutputPort(volume, 2))
writer.UpdatePipeline()
Delete(writer)
r = jt.read_exodus(exo)
c.check(r.GetNumberOfNodesInFile() == n_pts, ".exo: %d nodes, the volume's %d" % (r.GetNumberOfNodesInFile(), n_pts))
blocks = r.GetOutput().GetBlock(0)
found = {}
for b in range(blocks.GetNumberOfBlocks()):
    ds = blocks.GetBlock(b)
    found[r.GetObjectId(vtkExodusIIReader.ELEM_BLOCK, b)] = ds
summary = {k: (ds.GetNumberOfCells(), ds.GetCellType(0) if ds.GetNumberOfCells() else None) for k, ds in found.items()}
want = {1: (n_tet, 10)}
want.update({j + 2: (n, 5) for j, n in per_joint.items()})
c.check(summary == want, ".exo blocks {id: (cells, VTK type)} %s, expected %s" % (summary, want))


def key(ds, cell):
    pts = ds.GetCell(cell).GetPoints()
    return frozenset(pts.GetPoint(k) for k in range(pts.GetNumberOfPoints()))


if 1 in found:
    rock = found[1]
    sides = {}
    for t in range(rock.GetNumberOfCells()):
        pts = [rock.GetCell(t).GetPoints().GetPoint(k) for k in range(4)]
        for skip in range(4):
            f = frozenset(p for k, p in enumerate(pts) if k != skip)
            sides[f] = sides.get(f, 0) + 1
    for j in sorted(per_joint):
        ds = found.get(j + 2)
        if ds is None:
            continue
        counts = [sides.get(key(ds, i), 0) for i in range(ds.GetNumberOfCells())]
        # A joint triangle in a box face is not possible (an error of MeshVolume); all are inside.
        c.check(all(n == 2 for n in counts), ".exo joint %d: each of its %d triangles a face of 2 tetrahedra "
                "(counts %s)" % (j, len(counts), sorted(set(counts))))

# ---- gmsh MSH 4.1: the plugin's volume writer, read back by gmsh ---------------------------------
msh = os.path.join(args.out, "volume_three_orthogonal.msh")
if os.path.exists(msh):
    os.remove(msh)
SaveData(msh, proxy=OutputPort(volume, 2))
c.check(os.path.exists(msh), ".msh written by Save Data")
if args.gmsh and os.path.exists(msh):
    import gmsh
    gmsh.initialize(["gmsh", "-v", "0"])
    gmsh.open(msh)
    node_tags, _, _ = gmsh.model.mesh.getNodes()
    c.check(len(node_tags) == n_pts, ".msh: %d nodes" % len(node_tags))
    groups = {}
    for dim, tag in gmsh.model.getPhysicalGroups():
        name = gmsh.model.getPhysicalName(dim, tag)
        count = 0
        for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
            types, elements, _ = gmsh.model.mesh.getElements(dim, entity)
            count += sum(len(e) for e in elements)
        groups[name] = (dim, count)
    gmsh.finalize()
    want = {"rock": (3, n_tet)}
    want.update({"joint_%d" % j: (2, n) for j, n in per_joint.items()})
    c.check(groups == want, ".msh groups {name: (dim, elements)} %s, expected %s" % (groups, want))
c.exit()
