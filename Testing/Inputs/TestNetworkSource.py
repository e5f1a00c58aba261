# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the JointNetworkSource proxy. Its defaults (the paper's 128-joint example, a Sets
table of three rows: counts, sets, sizes, orientations within the spread, every joint in the
box), the output arrays and DomainBounds, same seed same network, a table of five sets (the
count and mean of each honoured, the sets' independent streams, an empty table), the constant
size law, the Fisher switch, rectangles and vertex counts, P32, invalid parameters as errors
naming the set, the default network split by JointSplitter, and, with --mesh, a small generated
network meshed end to end."""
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


# The columns of a row of the Sets table (vtkJointNetworkSource::SetParameter).
COLUMNS = ["Count", "P32", "MeanDipDirection", "MeanDip", "Spread", "Kappa", "SizeLaw", "Size",
           "SizeMin", "SizeMax", "SizeLogMean", "SizeLogStdDev", "SizeAlpha", "Shape", "VertexCount",
           "AspectRatio"]
# dfn128's set 1, the row the other rows are written against.
ROW = dict(Count=43, P32=0, MeanDipDirection=0, MeanDip=30, Spread=10, Kappa=0, SizeLaw=1, Size=1,
           SizeMin=1, SizeMax=2, SizeLogMean=0, SizeLogStdDev=0.5, SizeAlpha=2, Shape=0, VertexCount=6,
           AspectRatio=1)


def row(**changes):
    """One row of the Sets table: dfn128's set 1 with `changes`."""
    assert set(changes) <= set(ROW), changes
    return [changes.get(k, ROW[k]) for k in COLUMNS]


def table(*rows):
    return [x for r in rows for x in r]


def dfn128(k, **changes):
    """Row k (1..3) of the default table, with `changes`."""
    means = {1: (43, 0, 30), 2: (43, 120, 60), 3: (42, 240, 80)}[k]
    return row(**dict(dict(zip(("Count", "MeanDipDirection", "MeanDip"), means)), **changes))


def values(pd, name):
    a = pd.GetCellData().GetArray(name)
    return None if a is None else [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def polygons(pd):
    return [jt.cell_points(pd, i)[0] for i in range(pd.GetNumberOfCells())]


def inside(p, lo, hi, eps=1e-9):
    return all(lo + eps < x < hi - eps for x in p)


# ---- defaults: the paper's 128-joint example ------------------------------------------------------
src, pd, text = generate()
c.check(list(src.Sets) == table(dfn128(1), dfn128(2), dfn128(3)),
        "defaults: the Sets table is dfn128's three rows")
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

# ---- five sets: the count and the mean of each row; each set its own random stream ----------------
counts, means5 = [5, 0, 7, 3, 9], [(0, 10), (45, 20), (90, 40), (200, 70), (300, 85)]
five = [row(Count=n, MeanDipDirection=dd, MeanDip=dip, Spread=0) for n, (dd, dip) in zip(counts, means5)]
s5, a, text = generate(Sets=table(*five))
sid = values(a, "SetId")
c.check(len(s5.Sets) == 5 * 16 and text == "", "five sets: a table of 5 rows, no error")
c.check(sid == [1] * 5 + [3] * 7 + [4] * 3 + [5] * 9, "five sets: counts 5 0 7 3 9 per set, in set order")
c.check(all(abs(dip - means5[k - 1][1]) < 1e-9 and angle_diff(dd, means5[k - 1][0]) < 1e-9
            for k, dip, dd in zip(sid, values(a, "Dip"), values(a, "DipDirection"))),
        "five sets: every pole at its own row's mean (Spread 0)")
_, again5, _ = generate(Sets=table(*five))
c.check(polygons(again5) == polygons(a) and len(polygons(a)) == 24, "five sets: same seed, the same network")
_, other5, _ = generate(Sets=table(*five), RandomSeed=2)
c.check(polygons(other5) != polygons(a), "five sets: another seed, another network")
five[1] = row(Count=4, MeanDipDirection=45, MeanDip=20, Spread=0)
_, bb, _ = generate(Sets=table(*five))
c.check(values(bb, "SetId") == [1] * 5 + [2] * 4 + [3] * 7 + [4] * 3 + [5] * 9, "set 2 given 4 joints")
c.check(polygons(a)[:5] == polygons(bb)[:5] and polygons(a)[5:] == polygons(bb)[9:],
        "the other sets do not change when set 2 does")
# Editing the table in place (as the GUI does) regenerates the network.
s5.Sets = table(*five[:2])
s5.UpdatePipeline()
c.check(values(s5.GetClientSideObject().GetOutputDataObject(0), "SetId") == [1] * 5 + [2] * 4,
        "a table cut to its first 2 rows: only sets 1 and 2")
_, empty, text = generate(Sets=[])
c.check(empty.GetNumberOfCells() == 0 and text == "", "an empty table: an empty output, no error")
_, empty, text = generate(Sets=table(dfn128(1, Count=0), dfn128(2, Count=0)))
c.check(empty.GetNumberOfCells() == 0 and text == "", "no joints asked: an empty output, no error")

# ---- size law, orientation law, shape ----------------------------------------------------------
_, pd, _ = generate(Sets=row(Count=20, SizeLaw=0, Size=1.5, Spread=0))
c.check(all(s == 1.5 for s in values(pd, "Size")), "constant size law: every Size 1.5")
c.check(all(abs(d - 30) < 1e-9 for d in values(pd, "Dip")) and
        all(angle_diff(d, 0) < 1e-9 for d in values(pd, "DipDirection")), "Spread 0: every pole at the mean")
_, pd, _ = generate(Sets=row(Count=200, MeanDip=45, Spread=0, Kappa=100))
d = values(pd, "Dip")
mean = sum(d) / len(d)
c.check(max(d) - min(d) > 5 and abs(mean - 45) < 2,
        "Kappa 100: Fisher poles, dips spread (%.1f..%.1f) around 45 (mean %.2f)" % (min(d), max(d), mean))
_, pd, _ = generate(Sets=table(row(Count=30, Shape=1, AspectRatio=2, SizeLaw=0, Size=0.5),
                                   row(Count=30, VertexCount=9, SizeLaw=0, Size=0.5)),
                    DomainBounds=[0, 20, 0, 20, 0, 20])
polys, sets = polygons(pd), values(pd, "SetId")
rect = [p for p, s in zip(polys, sets) if s == 1 and all(inside(v, 0, 20) for v in p)]
disks = [p for p, s in zip(polys, sets) if s == 2 and all(inside(v, 0, 20) for v in p)]
print("unclipped: %d rectangles, %d nonagons of 30 each" % (len(rect), len(disks)), flush=True)
c.check(len(rect) > 20 and all(len(p) == 4 for p in rect), "Shape 1: rectangles (%d unclipped)" % len(rect))
c.check(all(abs(jt.polygon_area_perimeter(p)[0] - 2.0) < 1e-9 for p in rect),
        "rectangles of half-lengths 0.5 by 1 (AspectRatio 2): area 2")
c.check(len(disks) > 20 and all(len(p) == 9 for p in disks), "VertexCount 9: nonagons (%d unclipped)" % len(disks))

# ---- P32 ----------------------------------------------------------------------------------------
_, pd, _ = generate(Sets=row(Count=0, P32=0.5))
areas = values(pd, "Area")
realised = sum(areas) / 1000.0
print("P32 0.5 requested, %.4f realised with %d joints" % (realised, len(areas)), flush=True)
c.check(0.5 <= realised < 0.5 + max(areas) / 1000.0,
        "P32 0.5: realised %.4f, above by less than one joint (%d joints)" % (realised, len(areas)))
c.check(all(abs(a - jt.polygon_area_perimeter(p)[0]) < 1e-9 for a, p in zip(areas, polygons(pd))),
        "Area is the clipped polygon's area")

# ---- invalid parameters ---------------------------------------------------------------------------
for props, expected in (
        ({"Sets": table(dfn128(1), dfn128(2, MeanDip=95), dfn128(3))}, "set 2: meanDip must be in [0, 90]"),
        ({"Sets": table(dfn128(1), dfn128(2), dfn128(3, SizeLaw=7))},
         "set 3: SizeLaw must be a whole number in [0, 3] (got 7)"),
        ({"Sets": table(dfn128(1), dfn128(2), dfn128(3), row(), row(Count=2.5))},
         "set 5: Count must be a whole number"),
        ({"Sets": table(row(), row(Shape=2))}, "set 2: Shape must be a whole number in [0, 1]"),
        ({"Sets": row(VertexCount=2)}, "set 1: VertexCount must be a whole number in [3, "),
        ({"Sets": table(dfn128(1, SizeMin=0), dfn128(2), dfn128(3))}, "set 1: uniform size needs 0 < min <= max"),
        ({"DomainBounds": [0, 10, 5, 5, 0, 10]}, "the domain box needs lo < hi on every axis")):
    _, pd, text = generate(**props)
    c.check("ERROR" in text and expected in text and pd.GetNumberOfCells() == 0,
            "%s: error '%s' (got: %s)" % (props, expected, text.strip()[-200:]))
# An unused set is not checked.
_, pd, text = generate(Sets=table(row(Count=4), row(Count=0, MeanDip=95, SizeLaw=9)))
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

# ---- hydraulic properties: T = a r^b exactly, the cubic-law aperture, the geometry unchanged ------
_, plain, _ = generate(RandomSeed=5)
c.check(values(plain, "Transmissivity") is None, "no TransmissivityModel, no Transmissivity array")
_, hyd, _ = generate(RandomSeed=5, TransmissivityModel=3, TransmissivityCoefficient=2e-8, TransmissivityExponent=1.5)
t, e, size = values(hyd, "Transmissivity"), values(hyd, "Aperture"), values(hyd, "Size")
rho, g, mu = 998.2, 9.80665, 1.002e-3  # water at 20 C, the defaults
c.check(t is not None and e is not None and all(ti == 2e-8 * si ** 1.5 for ti, si in zip(t, size)),
        "size-correlated Transmissivity = a r^b on every joint")
c.check(e is not None and all(abs(rho * g * ei ** 3 / (12 * mu) - ti) <= 1e-12 * ti for ti, ei in zip(t, e)),
        "Aperture from the cubic law T = rho g e^3 / (12 mu)")
c.check(polygons(hyd) == polygons(plain), "the same seed gives the same geometry with hydraulic properties")
_, logn, _ = generate(RandomSeed=5, TransmissivityModel=2)
_, logn2, _ = generate(RandomSeed=5, TransmissivityModel=2)
c.check(values(logn, "Transmissivity") == values(logn2, "Transmissivity") and len(set(values(logn, "Transmissivity"))) > 100,
        "log-normal: same seed, same values (and they differ between joints)")
_, bad, text = generate(TransmissivityModel=1, Transmissivity=-1)
c.check("set 1: constant transmissivity must be positive" in text and bad.GetNumberOfCells() == 0,
        "a negative constant transmissivity is an error naming the set (got: %s)" % text.strip()[-200:])

# ---- per-set hydraulic models: set 1 constant, set 2 T = a r^b, set 3 the global log-normal -------
_, per, _ = generate(RandomSeed=5, TransmissivityModel=2,
                     SetHydraulics=[1, 3e-5, 0, 0, 0, 0,    # set 1: constant 3e-5 m^2/s
                                    3, 0, 0, 0, 4e-8, 2.0])  # set 2: T = 4e-8 r^2
t, sets, size, e = values(per, "Transmissivity"), values(per, "SetId"), values(per, "Size"), values(per, "Aperture")
c.check(t is not None and polygons(per) == polygons(plain), "per-set models: the same geometry, a Transmissivity array")
c.check(all(ti == 3e-5 for ti, si in zip(t, sets) if si == 1) and sum(1 for si in sets if si == 1) == 43,
        "per-set models: set 1's 43 joints have the constant 3e-5")
c.check(all(ti == 4e-8 * zi ** 2.0 for ti, si, zi in zip(t, sets, size) if si == 2),
        "per-set models: set 2 has T = 4e-8 r^2 exactly")
t3 = [ti for ti, si in zip(t, sets) if si == 3]
c.check(len(set(t3)) == len(t3) == 42 and all(ti > 0 for ti in t3), "per-set models: set 3 keeps the global log-normal")
c.check(all(abs(rho * g * ei ** 3 / (12 * mu) - ti) <= 1e-12 * ti for ti, ei in zip(t, e)),
        "per-set models: every Aperture from the cubic law")
_, none2, _ = generate(RandomSeed=5, SetHydraulics=[0, 0, 0, 0, 0, 0, 1, 2e-6, 0, 0, 0, 0])
t = values(none2, "Transmissivity")
sets = values(none2, "SetId")
c.check(t is not None and all(math.isnan(ti) == (si != 2) for ti, si in zip(t, sets)),
        "per-set models: only set 2 has a model, the others NaN")
_, bad, text = generate(SetHydraulics=[1, 1e-6, 0, 0, 0, 0] * 4)
c.check("SetHydraulics has 4 rows but Sets only 3" in text and bad.GetNumberOfCells() == 0,
        "more SetHydraulics rows than sets is an error (got: %s)" % text.strip()[-200:])
_, bad, text = generate(SetHydraulics=[1, 1e-6, 0, 0, 0, 0, 1.5, 1e-6, 0, 0, 0, 0])
c.check("set 2: the SetHydraulics Model must be a whole number" in text and bad.GetNumberOfCells() == 0,
        "a fractional SetHydraulics Model is an error naming the set (got: %s)" % text.strip()[-200:])
_, bad, text = generate(SetHydraulics=[1, -1, 0, 0, 0, 0])
c.check("set 1: constant transmissivity must be positive" in text and bad.GetNumberOfCells() == 0,
        "a negative per-set transmissivity is an error naming the set (got: %s)" % text.strip()[-200:])

# ---- end to end ---------------------------------------------------------------------------------
if args.mesh:
    src, pd, _ = generate(Sets=table(dfn128(1, Count=4), dfn128(2, Count=4)), RandomSeed=3, TransmissivityModel=2)
    mesher = JointParticleMesher(Input=src, ClipToDomain=1, MaximumNumberOfSteps=300)
    mesher.UpdatePipeline()
    mesh = mesher.GetClientSideObject().GetOutputDataObject(0)
    jid = mesh.GetCellData().GetArray("JointId")
    meshed = set() if jid is None else {jid.GetValue(i) for i in range(mesh.GetNumberOfCells())}
    c.check(mesh.GetNumberOfCells() > 0 and meshed == set(range(1, 9)),
            "a generated network of 8 joints meshes, every joint has triangles")
    # The generated Transmissivity reaches every triangle of its joint.
    joint_t = dict(zip(values(pd, "JointId"), values(pd, "Transmissivity")))
    tri_t = mesh.GetCellData().GetArray("Transmissivity")
    c.check(tri_t is not None and all(tri_t.GetValue(i) == joint_t[jid.GetValue(i)]
                                      for i in range(mesh.GetNumberOfCells())),
            "every triangle carries its joint's generated Transmissivity")
    # The relaxer bounds a node's offset from its seed by 2r normal and 10r in-plane (E14,
    # docs/METHOD.md), so the nodes of clipped joints stay within 10.2r (+1%) of the box.
    mb, tol = mesh.GetBounds(), 1.01 * math.hypot(2, 10) * jt.field(mesh, "ParticleRadius")
    c.check(all(-tol <= x <= 10 + tol for x in mb), "the mesh %s within 10.2r of the domain [0, 10]^3" % (mb,))
    print({k: jt.field(mesh, k) for k in ("ParticleRadius", "NumberOfParticles", "NumberOfSteps")},
          flush=True)

c.exit()
