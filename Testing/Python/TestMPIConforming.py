# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch on any number of MPI ranks (issue 15): a Conforming mesh of dfn128 or of random
hexagons, the input given to the ranks all on rank 0, round-robin, in spatial slabs or through
ParaView's Redistribute DataSet (--distribution), saved as
.pvtp (one piece per rank). Rank 0 then reads every piece back and checks within the run: one
piece per rank, a global id has one position (bit for bit) and one owner (exactly one copy that
is not a DUPLICATEPOINT ghost), an intersection position has one global id, some node is on two
ranks when there are two. It writes the union merged by GlobalNodeIds in a canonical text form
(--dump: points as exact hex floats by id, triangles as id triples) for RunMPIConforming.py to
compare between rank counts, and the figures and every rank's run report as JSON (--json). With
--expect-failure (a joint made to fail on its owner rank) it checks that every piece is empty."""
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--case": {"required": True}, "--radius": {"type": float, "required": True},
                      "--distribution": {"choices": ["root", "roundrobin", "spatial", "redistribute"],
                                         "required": True},
                      "--json": {"required": True}, "--dump": {"required": True},
                      "--expect-failure": {"action": "store_true"}})
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

jt.load_plugin(args.plugin, globals())
checks = jt.Checks()
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

source_distribution = "root" if args.distribution == "redistribute" else args.distribution
joints = jt.distributed_network(ProgrammableSource, args.case, os.path.join(args.data, args.case + ".vtp"),
                                 source_distribution)
if args.distribution == "redistribute":
    # ParaView's own spatial partition (Redistribute DataSet, the successor of D3): every joint
    # to the one rank whose region has it, then back to poly data for the mesher.
    joints = RedistributeDataSet(Input=joints)
    joints.BoundaryMode = "Assign to one region"
    joints = ExtractSurface(Input=joints)

mesher = JointParticleMesher(Input=joints)
mesher.Method = "Conforming"
mesher.ParticleRadius = args.radius
mesher.NumberOfThreads = 1
mesher.UpdatePipeline()
os.makedirs(args.out, exist_ok=True)
pvtp = os.path.join(args.out, "mesh.pvtp")
SaveData(pvtp, proxy=OutputPort(mesher, 0))
# The input as the ranks held it, one piece per rank.
joints_pvtp = os.path.join(args.out, "joints.pvtp")
SaveData(joints_pvtp, proxy=joints)

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402


def read_pieces(path):
    out = []
    for src in re.findall(r'<Piece\s+Source="([^"]+)"', open(path).read()):
        r = vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(os.path.dirname(path), src))
        r.Update()
        out.append(r.GetOutput())
    return out


held = [pd.GetNumberOfCells() for pd in read_pieces(joints_pvtp)]
print("input joints held by each rank:", held, flush=True)
if args.distribution in ("roundrobin", "spatial", "redistribute"):
    checks.check(len(held) == ranks and 0 not in held, "input pieces %s for %d ranks" % (held, ranks))

# The run report of every rank's piece: the figures reduced over ranks and this rank's own.
FIGURES = ("NumberOfParticles", "NumberOfTriangles", "NumberOfRanks", "Rank", "NumberOfSteps", "MaximumOverlap",
           "QualityMinimum", "QualityMean", "QualityP01", "MinimumAngle", "TrianglesUnder20Degrees",
           "TrianglesUnder10Degrees", "NumberOfIntersectionLines", "NumberOfIntersectionNodes",
           "NumberOfSmallFeatures", "SecondsTotal", "SmallAngleFeatures", "SmallSizeFeatures",
           "TrianglesUnder25Degrees", "TrianglesUnder25Explained", "TrianglesUnder25Unexplained")
reports = []
for pd in read_pieces(pvtp):
    rep = {n: jt.field(pd, n) for n in FIGURES}
    for n in FIGURES[4:]:
        rep["Rank" + n] = jt.field(pd, "Rank" + n)
    for n in ("RankNumberOfParticles", "RankNumberOfTriangles"):
        rep[n] = jt.field(pd, n)
    a = pd.GetFieldData().GetArray("RankSecondsTotal")
    rep["RankSecondsTotal"] = [a.GetValue(i) for i in range(a.GetNumberOfTuples())] if a else None
    rep["points"], rep["cells"] = pd.GetNumberOfPoints(), pd.GetNumberOfCells()
    reports.append(rep)
if args.expect_failure:
    # A joint failed on one rank: every rank outputs nothing (and none waits for the others).
    # (The writer may write no piece at all for a failed filter.)
    pieces = [(r["points"], r["cells"]) for r in reports]
    checks.check(pieces == [(0, 0)] * len(pieces), "pieces after the failure: %s" % pieces)
    info = mesher.GetDataInformation(0)
    total = (info.GetNumberOfPoints(), info.GetNumberOfCells())
    checks.check(total == (0, 0), "points and cells over all ranks after the failure: %s" % (total,))
    with open(args.json, "w") as f:
        json.dump({"ranks": ranks, "failures": checks.failures, "reports": reports}, f)
else:
    sources = re.findall(r'<Piece\s+Source="([^"]+)"', open(pvtp).read())
    checks.check(len(sources) == ranks, "%s: %d pieces for %d ranks" % (pvtp, len(sources), ranks))
    position, owners, copies, at = {}, {}, {}, {}
    triangles = {}
    report = None
    for rank, src in enumerate(sources):
        r = vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(os.path.dirname(pvtp), src))
        r.Update()
        pd = r.GetOutput()
        checks.check(pd.GetNumberOfCells() > 0 or ranks == 1, "piece %d is empty" % rank)
        if rank == 0:
            report = {n: jt.field(pd, n) for n in ("NumberOfParticles", "NumberOfTriangles", "NumberOfRanks")}
        gids = pd.GetPointData().GetArray("GlobalNodeIds")
        ghost = pd.GetPointData().GetArray("vtkGhostType")
        onx = pd.GetPointData().GetArray("OnIntersection")
        cids = pd.GetCellData().GetArray("GlobalCellIds")
        if not checks.check(gids is not None and ghost is not None and cids is not None, "piece %d arrays" % rank):
            continue
        for i in range(pd.GetNumberOfPoints()):
            g = int(gids.GetTuple1(i))
            p = tuple(float(x).hex() for x in pd.GetPoint(i))
            if g in position:
                checks.check(position[g] == p, "node %d: %s on one rank, %s on another" % (g, position[g], p))
            position[g] = p
            copies[g] = copies.get(g, 0) + 1
            if int(ghost.GetTuple1(i)) == 0:
                owners[g] = owners.get(g, 0) + 1
            if int(onx.GetTuple1(i)):
                at.setdefault(p, set()).add(g)
        for c in range(pd.GetNumberOfCells()):
            ids = pd.GetCell(c).GetPointIds()
            tri = tuple(int(gids.GetTuple1(ids.GetId(k))) for k in range(3))
            t = int(cids.GetTuple1(c))
            checks.check(t not in triangles, "triangle %d on two ranks" % t)
            triangles[t] = tri
    bad_owner = [g for g in position if owners.get(g, 0) != 1]
    checks.check(not bad_owner, "%d nodes without exactly one owner, e.g. %s" % (len(bad_owner), bad_owner[:5]))
    multi = [p for p, g in at.items() if len(g) != 1]
    checks.check(not multi, "%d intersection positions with several ids" % len(multi))
    shared = len([g for g, n in copies.items() if n > 1])
    checks.check(ranks == 1 or shared > 0, "no node held by two ranks")
    checks.check(sorted(position) == list(range(len(position))), "node ids are not 0..n-1")
    checks.check(sorted(triangles) == list(range(len(triangles))), "triangle ids are not 0..m-1")
    checks.check(report["NumberOfParticles"] == len(position), "NumberOfParticles %s, union %d" % (report["NumberOfParticles"], len(position)))
    checks.check(report["NumberOfTriangles"] == len(triangles), "NumberOfTriangles %s" % report["NumberOfTriangles"])
    checks.check(report["NumberOfRanks"] == ranks, "NumberOfRanks %s" % report["NumberOfRanks"])
    with open(args.dump, "w") as f:
        for g in sorted(position):
            f.write("p %d %s %s %s\n" % ((g,) + position[g]))
        for t in sorted(triangles):
            f.write("t %d %d %d %d\n" % ((t,) + triangles[t]))
    result = {"ranks": ranks, "nodes": len(position), "triangles": len(triangles), "shared_nodes": shared,
              "intersection_positions": len(at), "pieces": len(sources), "failures": checks.failures,
              "reports": reports}
    print(result, flush=True)
    with open(args.json, "w") as f:
        json.dump(result, f)
# No sys.exit: under MPI pvbatch reports it as an abort; RunMPIConforming.py reads "failures".
print("%d checks, %d failed" % (checks.count, checks.failures), flush=True)
