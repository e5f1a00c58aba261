# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: JointConnectivity on dfn128 (box [0, 10]^3, boundary faces x-min and x-max): the
clusters agree with a union-find over the Joint Splitter's intersections of positive length, the
arrays are consistent, the edge table sums the intersection lengths, and with RemoveIsolated /
KeepLargestCluster / KeepBoundaryConnected, RemovedJointIds lists exactly the joints removed."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args()
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
reader = XMLPolyDataReader(FileName=[os.path.join(args.data, "dfn128.vtp")])
box = [0, 10, 0, 10, 0, 10]


def run(**options):
    f = JointConnectivity(Input=reader, DomainBounds=box, BoundaryXMin=1, BoundaryXMax=1, **options)
    f.UpdatePipeline()
    obj = f.GetClientSideObject()
    return obj.GetOutputDataObject(0), obj.GetOutputDataObject(1)


def cell_values(pd, name):
    a = pd.GetCellData().GetArray(name)
    ids = pd.GetCellData().GetArray("JointId")
    c.check(a is not None, "cell array " + name)
    return {} if a is None else {int(ids.GetTuple1(i)): a.GetTuple1(i) for i in range(pd.GetNumberOfCells())}


def field_ids(pd, name):
    a = pd.GetFieldData().GetArray(name)
    c.check(a is not None, "field array " + name)
    return [] if a is None else sorted(int(a.GetTuple1(i)) for i in range(a.GetNumberOfTuples()))


reader.UpdatePipeline()
inp = reader.GetClientSideObject().GetOutputDataObject(0)
input_ids = sorted(int(inp.GetCellData().GetArray("JointId").GetTuple1(i)) for i in range(inp.GetNumberOfCells()))

# The reference: a union-find over the splitter's intersection lines of positive length.
splitter = JointSplitter(Input=reader)
splitter.UpdatePipeline()
seg = splitter.GetClientSideObject().GetOutputDataObject(1)
parent = {j: j for j in input_ids}


def root(j):
    while parent[j] != j:
        j = parent[j]
    return j


pair_length = {}
for s in range(seg.GetNumberOfCells()):
    pts, _ = jt.cell_points(seg, s)
    length = math.dist(pts[0], pts[1])
    if int(seg.GetCellData().GetArray("Kind").GetTuple1(s)) == 3:  # a point contact connects nothing
        continue
    a = int(seg.GetCellData().GetArray("JointA").GetTuple1(s))
    b = int(seg.GetCellData().GetArray("JointB").GetTuple1(s))
    a, b = min(a, b), max(a, b)
    pair_length[(a, b)] = pair_length.get((a, b), 0.0) + length
    parent[root(a)] = root(b)
members = {}
for j in input_ids:
    members.setdefault(root(j), set()).add(j)

out, edges = run()
c.check(out.GetNumberOfCells() == 128, "128 joints out")
cluster = cell_values(out, "ClusterId")
size = cell_values(out, "ClusterSize")
isolated = cell_values(out, "Isolated")
connected = cell_values(out, "BoundaryConnected")
for j in input_ids:
    ref = members[root(j)]
    c.check(size[j] == len(ref), "joint %d: ClusterSize %s = %d" % (j, size[j], len(ref)))
    c.check(all(cluster[k] == cluster[j] for k in ref), "joint %d: one ClusterId for its cluster" % j)
    c.check(isolated[j] == (1 if len(ref) == 1 else 0), "joint %d: Isolated" % j)
    c.check(all(connected[k] == connected[j] for k in ref), "joint %d: BoundaryConnected per cluster" % j)
c.check(len(set(cluster.values())) == len(members), "as many ClusterIds as clusters (%d)" % len(members))
by_id = sorted(set(cluster.values()))
c.check(by_id == list(range(len(members))), "ClusterIds 0..n-1")
sizes = [next(size[j] for j in input_ids if cluster[j] == k) for k in by_id]
c.check(sizes == sorted(sizes, reverse=True), "ClusterIds by decreasing size")
c.check(jt.field(out, "NumberOfClusters") == len(members), "NumberOfClusters")
c.check(jt.field(out, "LargestClusterSize") == max(sizes), "LargestClusterSize")
c.check(jt.field(out, "NumberOfIsolated") == sum(isolated.values()), "NumberOfIsolated")
fraction = sum(connected.values()) / 128.0
c.check(abs(jt.field(out, "BoundaryConnectedJointFraction") - fraction) < 1e-15, "joint fraction %g" % fraction)
c.check(0 < fraction <= 1, "dfn128 has a cluster from x-min to x-max")
area = {j: jt.polygon_area_perimeter(jt.cell_points(out, i)[0])[0]
        for i, j in enumerate(int(out.GetCellData().GetArray("JointId").GetTuple1(i))
                              for i in range(out.GetNumberOfCells()))}
area_fraction = sum(area[j] for j in input_ids if connected[j]) / sum(area.values())
c.check(abs(jt.field(out, "BoundaryConnectedAreaFraction") - area_fraction) < 1e-9, "area fraction")
# A cluster is boundary-connected when it reaches both x = 0 and x = 10.
for k in by_id:
    ref = [j for j in input_ids if cluster[j] == k]
    xs = [p[0] for j in ref for p in jt.cell_points(out, list(area).index(j))[0]]
    touches = min(xs) <= 1e-8 and max(xs) >= 10 - 1e-8
    c.check(connected[ref[0]] == (1 if touches else 0), "cluster %d BoundaryConnected" % k)

# The edge table: one row per connected pair, the summed intersection length.
rows = {(int(edges.GetValueByName(r, "joint_a").ToInt()), int(edges.GetValueByName(r, "joint_b").ToInt())):
        edges.GetValueByName(r, "length").ToDouble() for r in range(edges.GetNumberOfRows())}
c.check(set(rows) == set(pair_length), "edge table has the %d connected pairs" % len(pair_length))
c.check(all(abs(rows[p] - pair_length.get(p, -1)) < 1e-12 for p in rows), "edge lengths")

# Removal: RemovedJointIds is exactly what is missing from the output, and what the option says.
selections = {
    "RemoveIsolated": [j for j in input_ids if isolated[j]],
    "KeepLargestCluster": [j for j in input_ids if cluster[j] != 0],
    "KeepBoundaryConnected": [j for j in input_ids if not connected[j]],
}
for option, expected in selections.items():
    pruned, _ = run(**{option: 1})
    removed = field_ids(pruned, "RemovedJointIds")
    kept = sorted(cell_values(pruned, "ClusterId"))
    c.check(removed == sorted(expected), "%s removes %d joints" % (option, len(expected)))
    c.check(sorted(kept + removed) == input_ids, "%s: kept + removed = input" % option)
    c.check(jt.field(pruned, "NumberOfRemovedJoints") == len(removed), "%s: NumberOfRemovedJoints" % option)
    c.check(len(expected) > 0, "%s removes something on dfn128" % option)
print("dfn128: %d clusters, largest %d, %d isolated, boundary-connected fraction %.3f" % (
    len(members), max(sizes), sum(isolated.values()), fraction), flush=True)
c.exit()
