# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch: the bad-input catalogue (Testing/BadInput/README.md) through the real plugin.

Every entry is run on a fresh pipeline; the text of every VTK error, warning and message printed
while it runs is captured from the output window. An entry passes when its outcome is the one
listed: refused (an ERROR containing the listed text, and an empty output), or read / meshed to
the listed number of joints (with the listed text among the messages, when one is listed).
--print shows what each entry gave instead of checking (to write a new entry)."""
import argparse
import math
import os
import stat
import sys

p = argparse.ArgumentParser()
p.add_argument("--plugin", required=True)
p.add_argument("--catalogue", required=True, help="Testing/BadInput")
p.add_argument("--data", required=True, help="Examples/Data")
p.add_argument("--out", required=True)
p.add_argument("--print", action="store_true")
args = p.parse_args()

from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402
from vtkmodules.vtkCommonCore import (vtkDoubleArray, vtkFloatArray, vtkIntArray,  # noqa: E402
                                      vtkOutputWindow, vtkStringArray)
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

LoadPlugin(args.plugin, remote=False, ns=globals())
os.makedirs(args.out, exist_ok=True)

captured = []


@calldata_type(VTK_STRING)
def _on_text(obj, event, text):
    captured.append(text)


vtkOutputWindow.GetInstance().AddObserver("MessageEvent", _on_text)

failures = []
count = 0


def run(update):
    """Runs `update`, returns (its result, the captured text)."""
    del captured[:]
    result = update()
    text = "".join(captured)
    del captured[:]
    return result, text


def joints_of(pd):
    """Distinct JointIds of the cells (the mesh's triangles, or the reader's polygons)."""
    a = pd.GetCellData().GetArray("JointId")
    if a is None:
        return pd.GetNumberOfCells()
    return len({a.GetValue(i) for i in range(a.GetNumberOfTuples())})


def expect(name, pd, text, joints, message):
    """`joints` None: refused (an ERROR with `message`, nothing output); else that many joints."""
    global count
    count += 1
    n = joints_of(pd) if pd is not None else 0
    if args.print:
        print("== %s: %d joints\n%s" % (name, n, text.strip()[:1500]), flush=True)
        return
    if joints is None:
        ok = "ERROR" in text and message in text and (pd is None or pd.GetNumberOfCells() == 0)
        what = "refused with '%s'" % message
    else:
        ok = n == joints and message in text
        what = "%d joints%s" % (joints, " and the message '%s'" % message if message else "")
    # Quoted input is cut: no message line carries more than a few hundred characters.
    longest = max((len(line) for line in text.splitlines()), default=0)
    if longest > 600:
        ok, what = False, what + ", no message line above 600 characters (longest %d)" % longest
    if not ok:
        failures.append(name)
        print("FAIL: %s: expected %s; got %d joints and:\n%s" % (name, what, n, text.strip()[:1500]), flush=True)


def read_file(path, props):
    r = JointNetworkReader(FileName=path, **props)
    r.UpdatePipeline()
    return r


def mesh(source, props):
    m = JointParticleMesher(Input=source, **props)
    m.UpdatePipeline()
    return m


def output(proxy, port=0):
    return proxy.GetClientSideObject().GetOutputDataObject(port)


def parse_value(text):
    values = []
    for v in text.split(","):
        v = v.strip()
        try:
            values.append(int(v))
        except ValueError:
            try:
                values.append(float(v))  # nan, inf, 1e10, 0.5
            except ValueError:
                values.append(v)  # a name (SizeArrayName)
    return values[0] if len(values) == 1 else values


def parse_props(text):
    props = {}
    for item in filter(None, (t.strip() for t in text.split(";"))):
        key, value = item.split("=", 1)
        props[key.strip()] = parse_value(value)
    return props


def rows(table):
    with open(os.path.join(args.catalogue, table)) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                yield [c.strip() for c in line.rstrip("\n").split("\t")]


def joints_column(text):
    return None if text == "-" else int(text)


# ---- 1. bad files (files/, files.tsv): file, stage, joints, message ------------------------------
MESH_RADIUS = {"ParticleRadius": 0.1}
for name, stage, joints, message, *rest in rows("files.tsv"):
    path = os.path.join(args.catalogue, "files", name)
    props = parse_props(rest[0]) if rest else {}
    if stage == "read":
        r, text = run(lambda: read_file(path, {}))
        expect(name, output(r), text, joints_column(joints), message)
    else:  # mesh: read, then mesh with the listed properties
        def both():
            r = read_file(path, {})
            return mesh(r, dict(MESH_RADIUS, **props))
        m, text = run(both)
        expect(name + " (meshed)", output(m), text, joints_column(joints), message)

# ---- 2. inputs made here: FIFO, /dev/zero, a directory, a missing file, huge lines ---------------
fifo = os.path.join(args.out, "network.fifo")
if os.path.exists(fifo):
    os.remove(fifo)
os.mkfifo(fifo)
made = [
    ("FIFO as FileName", fifo, "is a FIFO (named pipe)"),
    ("/dev/zero as FileName", "/dev/zero", "is a character device"),
    ("directory as FileName", args.out, "is a directory, not a file"),
    ("missing file", os.path.join(args.out, "no-such-file.fab"), "no-such-file.fab: cannot open file"),
]
huge = os.path.join(args.out, "huge_line.csv")
with open(huge, "w") as f:  # a 2 MB field on line 2 of a PorePy CSV
    f.write("0,0,0,1,0,0,1,1,0\n0,0,0,1,0,0,1,1," + "7" * 2000000 + "x\n")
made.append(("huge line (2 MB field)", huge, "(2000001 characters)"))
huge_fab = os.path.join(args.out, "huge_key.fab")
with open(huge_fab, "w") as f:  # a 1 MB key in a FORMAT section
    f.write("BEGIN FORMAT\n" + "K" * 1000000 + "\nEND FORMAT\n")
made.append(("huge FORMAT line (1 MB)", huge_fab, "(1000000 characters)"))
for name, path, message in made:
    r, text = run(lambda: read_file(path, {}))
    expect(name, output(r), text, None, message)
os.remove(fifo)

# ---- 3. id arrays of each bad kind, through the mesher -------------------------------------------
base_reader = vtkXMLPolyDataReader()
base_reader.SetFileName(os.path.join(args.data, "two_joints.vtp"))
base_reader.Update()
base = base_reader.GetOutput()
n_cells = base.GetNumberOfCells()


def with_array(kind, name, values, components=1, field=False):
    pd = vtkPolyData()
    pd.DeepCopy(base)
    a = {"int": vtkIntArray, "double": vtkDoubleArray, "float": vtkFloatArray, "string": vtkStringArray}[kind]()
    a.SetName(name)
    if kind != "string":
        a.SetNumberOfComponents(components)
    for v in values:
        a.InsertNextValue(v)
    (pd.GetFieldData() if field else pd.GetCellData()).AddArray(a)
    return pd


def producer(pd):
    t = TrivialProducer()
    t.GetClientSideObject().SetOutput(pd)
    return t


FILTERS = {"JointParticleMesher": JointParticleMesher, "JointSplitter": JointSplitter,
           "JointConnectivity": JointConnectivity, "JointMeshToUnstructuredGrid": JointMeshToUnstructuredGrid}
ids = list(range(1, n_cells + 1))
id_cases = [
    ("JointId two components", with_array("int", "JointId", [v for i in ids for v in (i, i)], 2),
     "JointId has 2 components"),
    ("JointId NaN", with_array("double", "JointId", [1.0] + [math.nan] * (n_cells - 1)), "not a finite number"),
    ("JointId 2.5", with_array("double", "JointId", [2.5] * n_cells), "JointId has 2.5 at cell 0: not an integer"),
    ("JointId 1e10", with_array("double", "JointId", [1e10] * n_cells), "outside the int range"),
    ("JointId -1e10", with_array("float", "JointId", [-1e10] * n_cells), "outside the int range"),
    ("JointId shorter than the cells", with_array("int", "JointId", ids[:-1]),
     "JointId has %d values for %d cells" % (n_cells - 1, n_cells)),
    ("JointId longer than the cells", with_array("int", "JointId", ids + [99]),
     "JointId has %d values for %d cells" % (n_cells + 1, n_cells)),
    ("JointId a string array", with_array("string", "JointId", [str(i) for i in ids]), "not a numeric array"),
    ("SetId NaN", with_array("double", "SetId", [math.nan] * n_cells), "SetId has nan at cell 0"),
    ("SetId two components", with_array("double", "SetId", [0.0] * (2 * n_cells), 2), "SetId has 2 components"),
    ("DomainBounds with NaN", with_array("double", "DomainBounds", [0, 1, 0, math.nan, 0, 1], field=True),
     "DomainBounds must be 6 finite numbers"),
    ("DomainBounds of 4 values", with_array("double", "DomainBounds", [0, 1, 0, 1], field=True),
     "DomainBounds must be 6 finite numbers"),
]
for name, pd, message in id_cases:
    for filt in ("JointParticleMesher", "JointSplitter", "JointConnectivity", "JointMeshToUnstructuredGrid"):
        if filt == "JointMeshToUnstructuredGrid" and "DomainBounds" in name:
            continue  # reads no DomainBounds
        def go():
            f = FILTERS[filt](Input=producer(pd))
            if filt == "JointParticleMesher":
                f.ParticleRadius = 0.1
            f.UpdatePipeline()
            return f
        f, text = run(go)
        expect("%s (%s)" % (name, filt), output(f), text, None, message)

# ---- 3b. non-finite coordinates in a polydata input (the text readers refuse them earlier) ---------
for value in (math.nan, math.inf, -math.inf):
    pd = vtkPolyData()
    pd.DeepCopy(base)
    pd.GetPoints().SetPoint(0, value, 0, 0)
    for skip, joints, message in ((0, None, "error: joint 1: vertex 0 has a non-finite coordinate"),
                                  (1, 1, "Skipped 1 bad joint(s): 1")):
        def go():
            f = JointParticleMesher(Input=producer(pd), ParticleRadius=0.3, SkipBadJoints=skip)
            f.UpdatePipeline()
            return f
        f, text = run(go)
        expect("point 0 at x = %g (SkipBadJoints %d)" % (value, skip), output(f), text, joints, message)

# ---- 4. property sets (properties.tsv): proxy, properties, joints, message -----------------------
two_joints = os.path.join(args.data, "two_joints.vtp")
for proxy, props, joints, message in rows("properties.tsv"):
    props = parse_props(props)

    def go():
        if proxy == "JointNetworkReader":
            return read_file(two_joints.replace(".vtp", ".csv"), props)
        if proxy == "JointNetworkSource":
            s = JointNetworkSource(**props)
            s.UpdatePipeline()
            return s
        source = XMLPolyDataReader(FileName=[two_joints])
        f = FILTERS[proxy](Input=source)
        for k, v in dict(MESH_RADIUS if proxy == "JointParticleMesher" else {}, **props).items():
            setattr(f, k, v)
        f.UpdatePipeline()
        return f
    f, text = run(go)
    expect("%s %s" % (proxy, props), output(f), text, joints_column(joints), message)

print("%d catalogue entries, %d failed" % (count, len(failures)), flush=True)
sys.exit(1 if failures and not args.print else 0)
