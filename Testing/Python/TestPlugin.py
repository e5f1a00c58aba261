# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the plugin loads by path, both proxies appear with the XML's properties and
defaults, an empty input gives empty outputs, bad inputs give their messages."""
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--xml": {"required": True}})
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
c.check("JointParticleMesher" in globals() and "JointSplitter" in globals(), "proxies after LoadPlugin")

# Every XML property exists on the proxy with the XML's default.
def source(script):
    s = ProgrammableSource(OutputDataSetType="vtkPolyData")
    s.Script = script
    return s


class Errors:
    """Collects the ErrorEvent texts of a filter's VTK object (builtin session)."""

    def __init__(self, proxy):
        from vtkmodules.vtkCommonCore import VTK_STRING
        from vtkmodules.util.misc import calldata_type
        self.texts = []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, text):
            self.texts.append(text)
        self.callback = on_error
        proxy.GetClientSideObject().AddObserver("ErrorEvent", on_error)


# Empty input: empty outputs, no error.
empty = source("")

# Every XML property exists on the proxy with the XML's default.
root = ET.parse(args.xml).getroot()
for proxy_xml in root.iter("SourceProxy"):
    name = proxy_xml.get("name")
    proxy = globals()[name](Input=empty)
    for prop in proxy_xml:
        if not prop.tag.endswith("VectorProperty"):
            continue
        sm = proxy.SMProxy.GetProperty(prop.get("name"))
        c.check(sm is not None, "%s has property %s" % (name, prop.get("name")))
        if prop.tag == "StringVectorProperty":  # a name (SizeArrayName): empty elements are no value
            default = (prop.get("default_values") or "").split()
            value = [v for v in (sm.GetElement(i) for i in range(sm.GetNumberOfElements())) if v] if sm else None
        else:
            default = [float(v) for v in prop.get("default_values").split()]
            value = [float(sm.GetElement(i)) for i in range(sm.GetNumberOfElements())] if sm else None
        c.check(value == default, "%s.%s = %s, XML default %s" % (name, prop.get("name"), value, default))
    Delete(proxy)

for name in ("JointParticleMesher", "JointSplitter"):
    f = globals()[name](Input=empty)
    errors = Errors(f)
    f.UpdatePipeline()
    c.check(f.GetDataInformation(0).GetNumberOfCells() == 0 and f.GetDataInformation(1).GetNumberOfCells() == 0,
            name + ": empty input gives empty outputs")
    c.check(not errors.texts, name + ": no error on empty input: %s" % errors.texts)

# A line and a polygon with a missing point, through the proxies.
bad = source("""
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
out = self.GetPolyDataOutput()
pts = vtkPoints()
for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]:
    pts.InsertNextPoint(p)
out.SetPoints(pts)
lines = vtkCellArray(); lines.InsertNextCell(2, [0, 2]); out.SetLines(lines)
polys = vtkCellArray(); polys.InsertNextCell(4, [0, 1, 2, 9]); out.SetPolys(polys)
""")
m = JointParticleMesher(Input=bad)
errors = Errors(m)
m.UpdatePipeline()
text = "\n".join(errors.texts)
c.check("joint 0: input cell 0 is a line, not a polygon" in text, "line cell message: " + text)
c.check("joint 1: input cell 1 refers to point 9, which is missing (the input has 4 points)" in text,
        "missing point message: " + text)
c.check(m.GetDataInformation(0).GetNumberOfCells() == 0, "no output after an error")

# The panel as ParaView reads it: the Paper method's properties carry a visibility decorator on
# Method's Paper entry, and no other property does.
# (Not Input=empty: running a ProgrammableSource's script star-imports numpy into this
# namespace, whose `empty` then hides ours.)
two = XMLPolyDataReader(FileName=[os.path.join(args.data, "two_joints.vtp")])
m = JointParticleMesher(Input=two)
paper = m.GetProperty("Method").FindDomain("vtkSMEnumerationDomain").GetEntryValueForText("Paper")
for name in m.ListProperties():
    hints = m.GetProperty(name).GetHints()
    decorator = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
    on_method = decorator is not None and decorator.GetAttribute("property") == "Method"
    paper_only = name in ("RemoveSmallFaces", "FaithfulPaper", "StallSteps", "TractionFactor")
    c.check(on_method == paper_only, "%s shown %s" % (name, "for Paper only" if paper_only else "always"))
    if on_method:
        c.check(decorator.GetAttribute("mode") == "visibility" and decorator.GetAttribute("value") == str(paper),
                "%s: visible when Method = %d (Paper)" % (name, paper))
# Plain entry boxes: a range domain with a min and no max (ParaView 5.11 draws a slider for both).
for name in ("PlanarityTolerance", "NumberOfThreads"):
    domain = m.GetProperty(name).FindDomain("vtkSMDoubleRangeDomain") or \
        m.GetProperty(name).FindDomain("vtkSMIntRangeDomain")
    c.check(domain is not None and domain.GetMinimumExists(0) and not domain.GetMaximumExists(0),
            name + ": an entry box (min, no max)")
Delete(m)

# The radius actually used, as an information property after the run; a negative radius is an
# error, not "automatic".
m = JointParticleMesher(Input=two)
m.UpdatePipeline()
m.UpdatePropertyInformation()
used = m.GetProperty("ParticleRadiusUsed").GetElement(0)
c.check(abs(used - 0.1) < 1e-12, "ParticleRadiusUsed = E1's 0.1 for ParticleRadius 0 (%s)" % used)
m.ParticleRadius = 0.25
m.UpdatePipeline()
m.UpdatePropertyInformation()
used = m.GetProperty("ParticleRadiusUsed").GetElement(0)
c.check(abs(used - 0.25) < 1e-12, "ParticleRadiusUsed = ParticleRadius 0.25 (%s)" % used)
m.ParticleRadius = -1
errors = Errors(m)
m.UpdatePipeline()
m.UpdatePropertyInformation()
text = "\n".join(errors.texts)
c.check("ParticleRadius is -1: give a radius above 0, or 0 for the automatic radius" in text,
        "negative radius refused: " + text)
c.check(m.GetDataInformation(0).GetNumberOfCells() == 0, "no mesh for a negative radius")
c.check(m.GetProperty("ParticleRadiusUsed").GetElement(0) == 0, "ParticleRadiusUsed 0 after the refusal")
c.exit()
