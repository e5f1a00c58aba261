# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch on any number of MPI ranks (issue 15): a Paper mesh of dfn128, the input given to the
ranks all on rank 0, round-robin or in spatial slabs (--distribution), saved as .pvtp (one piece
per rank). Rank 0 reads every piece back and checks within the run: one piece per rank, every
global node id once (the Paper method shares no node: no ghost point), ids 0..n-1, triangle ids
0..m-1, every joint on one rank, every node within 2r of its joint's plane (E14), the run
converged. It writes the union merged by GlobalNodeIds in a canonical text form (--dump: points
as exact hex floats with their face by id, triangles as id triples by global cell id) for
RunMPIPaper.py to compare between runs and rank counts, and every rank's run report (--json)."""
import builtins  # paraview.simple's star import brings numpy-style sum, max, abs
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--case": {"required": True},
                      "--distribution": {"choices": ["root", "roundrobin", "spatial"], "required": True},
                      "--json": {"required": True}, "--dump": {"required": True}})
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

jt.load_plugin(args.plugin, globals())
checks = jt.Checks()
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
path = os.path.join(args.data, args.case + ".vtp")
joints = jt.distributed_network(ProgrammableSource, args.case, path, args.distribution)
mesher = JointParticleMesher(Input=joints)
mesher.Method = "Paper"
mesher.NumberOfThreads = 1
mesher.UpdatePipeline()
os.makedirs(args.out, exist_ok=True)
pvtp = os.path.join(args.out, "mesh.pvtp")
SaveData(pvtp, proxy=OutputPort(mesher, 0))

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

# The joints' planes, from the input file (E14: a node stays within 2r of its joint's plane).
reader = vtkXMLPolyDataReader()
reader.SetFileName(path)
reader.Update()
full = reader.GetOutput()
planes = {}
for cell in range(full.GetNumberOfCells()):
    pts, _ = jt.cell_points(full, cell)
    planes[int(full.GetCellData().GetArray("JointId").GetTuple1(cell))] = jt.newell_plane(pts)

FIGURES = ("NumberOfParticles", "NumberOfTriangles", "NumberOfRanks", "Rank", "NumberOfSteps", "MaximumOverlap",
           "Converged", "ParticleRadius", "QualityMinimum", "QualityMean", "QualityP01", "MinimumAngle",
           "SecondsRelax", "SecondsTotal")
sources = re.findall(r'<Piece\s+Source="([^"]+)"', open(pvtp).read())
checks.check(len(sources) == ranks, "%s: %d pieces for %d ranks" % (pvtp, len(sources), ranks))
position, triangles, joint_rank, reports = {}, {}, {}, []
worst_e14 = 0.0
for rank, src in enumerate(sources):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(os.path.dirname(pvtp), src))
    r.Update()
    pd = r.GetOutput()
    rep = {n: jt.field(pd, n) for n in FIGURES}
    for n in ("RankSecondsRelax", "RankSecondsTotal"):
        a = pd.GetFieldData().GetArray(n)
        rep[n] = [a.GetValue(i) for i in range(a.GetNumberOfTuples())] if a else None
    rep["points"], rep["cells"] = pd.GetNumberOfPoints(), pd.GetNumberOfCells()
    reports.append(rep)
    checks.check(pd.GetNumberOfCells() > 0, "piece %d is empty" % rank)
    gids = pd.GetPointData().GetArray("GlobalNodeIds")
    ghost = pd.GetPointData().GetArray("vtkGhostType")
    cids = pd.GetCellData().GetArray("GlobalCellIds")
    jid = pd.GetCellData().GetArray("JointId")
    fid = pd.GetCellData().GetArray("FaceId")
    if not checks.check(None not in (gids, ghost, cids, jid, fid), "piece %d arrays" % rank):
        continue
    radius = rep["ParticleRadius"]
    face_of = {}
    for c in range(pd.GetNumberOfCells()):
        ids = pd.GetCell(c).GetPointIds()
        tri = tuple(int(gids.GetTuple1(ids.GetId(k))) for k in range(3))
        t = int(cids.GetTuple1(c))
        checks.check(t not in triangles, "triangle %d on two ranks" % t)
        triangles[t] = tri
        j = int(jid.GetTuple1(c))
        checks.check(joint_rank.setdefault(j, rank) == rank, "joint %d on ranks %d and %d" % (j, joint_rank[j], rank))
        n, centre = planes[j]
        for k in range(3):
            pid = ids.GetId(k)
            face_of[pid] = int(fid.GetTuple1(c))
            p = pd.GetPoint(pid)
            offset = (p[0] - centre[0]) * n[0] + (p[1] - centre[1]) * n[1] + (p[2] - centre[2]) * n[2]
            worst_e14 = builtins.max(worst_e14, builtins.abs(offset) / radius)
    for i in range(pd.GetNumberOfPoints()):
        g = int(gids.GetTuple1(i))
        checks.check(g not in position, "node %d on two ranks" % g)
        checks.check(int(ghost.GetTuple1(i)) == 0, "node %d marked as a ghost" % g)
        position[g] = tuple(float(x).hex() for x in pd.GetPoint(i)) + (face_of.get(i, -1),)
report = reports[0] if reports else {}
checks.check(sorted(position) == list(range(len(position))), "node ids are not 0..n-1")
checks.check(sorted(triangles) == list(range(len(triangles))), "triangle ids are not 0..m-1")
checks.check(report.get("NumberOfParticles") == len(position),
             "NumberOfParticles %s, union %d" % (report.get("NumberOfParticles"), len(position)))
checks.check(report.get("NumberOfTriangles") == len(triangles), "NumberOfTriangles %s" % report.get("NumberOfTriangles"))
checks.check(report.get("Converged") == 1, "converged (%s)" % report.get("Converged"))
checks.check(ranks == 1 or len(set(joint_rank.values())) == ranks, "joints on %d ranks" % len(set(joint_rank.values())))
# E14 (RelaxOptions::Plane::keepWithinNormalLimit), as Mesher.Dfn128NodesWithinE14OfTheirJointPlane.
checks.check(worst_e14 <= 2.0 + 1e-9, "every meshed node within 2r of its joint's plane (worst %.6g r)" % worst_e14)
with open(args.dump, "w") as f:
    for g in sorted(position):
        f.write("p %d %s %s %s %d\n" % ((g,) + position[g]))
    for t in sorted(triangles):
        f.write("t %d %d %d %d\n" % ((t,) + triangles[t]))
result = {"ranks": ranks, "nodes": len(position), "triangles": len(triangles), "pieces": len(sources),
          "worst_e14": worst_e14, "failures": checks.failures, "reports": reports}
print(result, flush=True)
with open(args.json, "w") as f:
    json.dump(result, f)
# No sys.exit: under MPI pvbatch reports it as an abort; RunMPIPaper.py reads "failures".
print("%d checks, %d failed" % (checks.count, checks.failures), flush=True)
