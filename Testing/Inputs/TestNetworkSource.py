# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the JointNetworkSource proxy. Its defaults (the paper's 128-joint example: counts,
sets, sizes, orientations within the spread, every joint in the box), the output arrays and
DomainBounds, same seed same network, the count per set and the sets' independent streams, the
constant size law, the Fisher switch, rectangles and vertex counts, P32, invalid parameters as
errors naming the set, the default network split by JointSplitter, and, with --mesh, a small
generated network meshed end to end."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--mesh": {"action": "store_true", "help": "also mesh a generated network"}})
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()


def generate(**props):
    """A fresh source with `props`; returns (proxy, output, text of its VTK errors)."""
    captured = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, text):
        captured.append("ERROR: " + text)

    s = JointNetworkSource(**props)
    s.GetClientSideObject().AddObserver("ErrorEvent", on_error)
    s.UpdatePipeline()
    return s, s.GetClientSideObject().GetOutputDataObject(0), "\n".join(captured)


def values(pd, name):
    a = pd.GetCellData().GetArray(name)
    return None if a is None else [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def polygons(pd):
    return [jt.cell_points(pd, i)[0] for i in range(pd.GetNumberOfCells())]


def inside(p, lo, hi, eps=1e-9):
    return all(lo + eps < x < hi - eps for x in p)


# ---- defaults: the paper's 128-joint example ------------------------------------------------------
src, pd, text = generate()
sets = values(pd, "SetId")
c.check(pd.GetNumberOfCells() == 128 and text == "", "defaults: 128 joints, no error")
c.check([sets.count(k) for k in (1, 2, 3)] == [43, 43, 42], "defaults: 43, 43, 42 joints per set")
c.check(values(pd, "JointId") == list(range(1, 129)), "JointId 1..128")
for name in ("JointId", "SetId"):
    c.check(pd.GetCellData().GetArray(name).GetDataTypeAsString() == "int", name + " is Int32")
for name in ("Size", "Dip", "DipDirection", "Area"):
    a = pd.GetCellData().GetArray(name)
    c.check(a is not None and a.GetDataTypeAsString() == "double" and a.GetNumberOfTuples() == 128,
            "double cell array " + name)
b = pd.GetFieldData().GetArray("DomainBounds")
c.check(b is not None and [b.GetValue(i) for i in range(6)] == [0, 10, 0, 10, 0, 10], "DomainBounds 0 10 0 10 0 10")
bounds = pd.GetBounds()
c.check(all(-1e-9 <= x <= 10 + 1e-9 for x in bounds), "every joint clipped to the box %s" % (bounds,))
c.check(all(1 <= s <= 2 for s in values(pd, "Size")), "sizes uniform in [1, 2]")
means = {1: (0, 30), 2: (120, 60), 3: (240, 80)}
dips, ddirs = values(pd, "Dip"), values(pd, "DipDirection")


def angle_diff(a, b):
    return abs((a - b + 180) % 360 - 180)


ok = True
for k in range(128):
    ddir0, dip0 = means[sets[k]]
    # A dip perturbed above 90 flips the pole: the dip comes back below 90 and the direction
    # turns by 180; both stay within the spread of the mirrored mean.
    if abs(dips[k] - dip0) <= 10 + 1e-9 and angle_diff(ddirs[k], ddir0) <= 10 + 1e-9:
        continue
    if abs((180 - dips[k]) - dip0) <= 10 + 1e-9 and angle_diff(ddirs[k] + 180, ddir0) <= 10 + 1e-9:
        continue
    ok = False
    print("joint", k + 1, "set", sets[k], "dip", dips[k], "ddir", ddirs[k])
c.check(ok, "every pole within the 10 degree spread of its set's mean")
# The unclipped joints are the hexagons of circumradius Size.
hexagons = [(p, s) for p, s in zip(polygons(pd), values(pd, "Size")) if all(inside(v, 0, 10) for v in p)]
centred = all(len(p) == 6 and all(abs(math.dist(v, [sum(q[j] for q in p) / 6 for j in range(3)]) - s) < 1e-9
                                  for v in p) for p, s in hexagons)
c.check(len(hexagons) > 50 and centred, "the %d unclipped joints are hexagons of circumradius Size" % len(hexagons))

# ---- same seed, same network; another seed, another ----------------------------------------------
_, again, _ = generate()
c.check(polygons(again) == polygons(pd), "same seed: the same network, bit for bit")
_, other, _ = generate(RandomSeed=2)
c.check(polygons(other) != polygons(pd), "another seed: another network")

# ---- the count of each set; each set its own random stream ---------------------------------------
_, a, _ = generate(Count=[5, 0, 7])
_, bb, _ = generate(Count=[5, 3, 7])
c.check(values(a, "SetId") == [1] * 5 + [3] * 7, "Count 5 0 7: 5 joints of set 1, 7 of set 3")
c.check(values(bb, "SetId") == [1] * 5 + [2] * 3 + [3] * 7, "Count 5 3 7")
c.check(polygons(a)[5:] == polygons(bb)[8:], "set 3 does not change when set 2 does")
_, empty, text = generate(Count=[0, 0, 0])
c.check(empty.GetNumberOfCells() == 0 and text == "", "no joints asked: an empty output, no error")

# ---- size law, orientation law, shape ----------------------------------------------------------
_, pd, _ = generate(Count=[20, 0, 0], SizeLaw=[0, 1, 1], Size=[1.5, 1, 1], Spread=[0, 10, 10])
c.check(all(s == 1.5 for s in values(pd, "Size")), "constant size law: every Size 1.5")
c.check(all(abs(d - 30) < 1e-9 for d in values(pd, "Dip")) and
        all(angle_diff(d, 0) < 1e-9 for d in values(pd, "DipDirection")), "Spread 0: every pole at the mean")
_, pd, _ = generate(Count=[200, 0, 0], MeanDip=[45, 60, 80], Spread=[0, 10, 10], Kappa=[100, 0, 0])
d = values(pd, "Dip")
mean = sum(d) / len(d)
c.check(max(d) - min(d) > 5 and abs(mean - 45) < 2,
        "Kappa 100: Fisher poles, dips spread (%.1f..%.1f) around 45 (mean %.2f)" % (min(d), max(d), mean))
_, pd, _ = generate(Count=[30, 30, 0], Shape=[1, 0, 0], VertexCount=[6, 9, 6], AspectRatio=[2, 1, 1],
                    SizeLaw=[0, 0, 0], Size=[0.5, 0.5, 0.5], DomainBounds=[0, 20, 0, 20, 0, 20])
polys, sets = polygons(pd), values(pd, "SetId")
rect = [p for p, s in zip(polys, sets) if s == 1 and all(inside(v, 0, 20) for v in p)]
disks = [p for p, s in zip(polys, sets) if s == 2 and all(inside(v, 0, 20) for v in p)]
print("unclipped: %d rectangles, %d nonagons of 30 each" % (len(rect), len(disks)), flush=True)
c.check(len(rect) > 20 and all(len(p) == 4 for p in rect), "Shape 1: rectangles (%d unclipped)" % len(rect))
c.check(all(abs(jt.polygon_area_perimeter(p)[0] - 2.0) < 1e-9 for p in rect),
        "rectangles of half-lengths 0.5 by 1 (AspectRatio 2): area 2")
c.check(len(disks) > 20 and all(len(p) == 9 for p in disks), "VertexCount 9: nonagons (%d unclipped)" % len(disks))

# ---- P32 ----------------------------------------------------------------------------------------
_, pd, _ = generate(Count=[0, 0, 0], P32=[0.5, 0, 0])
areas = values(pd, "Area")
realised = sum(areas) / 1000.0
print("P32 0.5 requested, %.4f realised with %d joints" % (realised, len(areas)), flush=True)
c.check(0.5 <= realised < 0.5 + max(areas) / 1000.0,
        "P32 0.5: realised %.4f, above by less than one joint (%d joints)" % (realised, len(areas)))
c.check(all(abs(a - jt.polygon_area_perimeter(p)[0]) < 1e-9 for a, p in zip(areas, polygons(pd))),
        "Area is the clipped polygon's area")

# ---- invalid parameters ---------------------------------------------------------------------------
for props, expected in (
        ({"MeanDip": [30, 95, 80]}, "set 2: meanDip must be in [0, 90]"),
        ({"SizeLaw": [1, 1, 7]}, "set 3: SizeLaw must be 0..3 and Shape 0..1"),
        ({"SizeMin": [0, 1, 1]}, "set 1: uniform size needs 0 < min <= max"),
        ({"DomainBounds": [0, 10, 5, 5, 0, 10]}, "the domain box needs lo < hi on every axis")):
    _, pd, text = generate(**props)
    c.check("ERROR" in text and expected in text and pd.GetNumberOfCells() == 0,
            "%s: error '%s' (got: %s)" % (props, expected, text.strip()[-200:]))
# An unused set is not checked.
_, pd, text = generate(Count=[4, 0, 0], MeanDip=[30, 95, 80])
c.check(pd.GetNumberOfCells() == 4 and text == "", "an unused set's parameters are not checked")

# ---- the default network split by JointSplitter: the faces of a joint cover exactly its area -----
src, pd, _ = generate()
splitter = JointSplitter(Input=src)
splitter.UpdatePipeline()
faces = splitter.GetClientSideObject().GetOutputDataObject(0)
area = dict(zip(values(pd, "JointId"), values(pd, "Area")))
covered = {}
for j, p in zip(values(faces, "JointId"), polygons(faces)):
    covered[j] = covered.get(j, 0) + jt.polygon_area_perimeter(p)[0]
worst = max(abs(covered.get(j, 0) - a) / a for j, a in area.items())
c.check(faces.GetNumberOfCells() > 128 and set(covered) == set(area) and worst < 1e-9,
        "defaults split into %d faces covering each joint's Area (worst %.1e)" % (faces.GetNumberOfCells(), worst))

# ---- end to end ---------------------------------------------------------------------------------
if args.mesh:
    src, pd, _ = generate(Count=[4, 4, 0], RandomSeed=3)
    mesher = JointParticleMesher(Input=src, ClipToDomain=1, MaximumNumberOfSteps=300)
    mesher.UpdatePipeline()
    mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
    jid = mesh.GetCellData().GetArray("JointId")
    meshed = set() if jid is None else {jid.GetValue(i) for i in range(mesh.GetNumberOfCells())}
    c.check(mesh.GetNumberOfCells() > 0 and meshed == set(range(1, 9)),
            "a generated network of 8 joints meshes, every joint has triangles")
    # The relaxer bounds a node's offset from its seed by 2r normal and 10r in-plane (E14,
    # docs/METHOD.md), so the nodes of clipped joints stay within 10.2r (+1%) of the box.
    mb, tol = mesh.GetBounds(), 1.01 * math.hypot(2, 10) * jt.field(mesh, "ParticleRadius")
    c.check(all(-tol <= x <= 10 + tol for x in mb), "the mesh %s within 10.2r of the domain [0, 10]^3" % (mb,))
    print({k: jt.field(mesh, k) for k in ("ParticleRadius", "NumberOfParticles", "NumberOfSteps", "Converged")},
          flush=True)

c.exit()
