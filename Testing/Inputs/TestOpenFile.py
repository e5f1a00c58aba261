# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: File > Open's view of the JointNetworkReader. ParaView's reader factory (the one
the GUI's File > Open asks, vtkSMReaderFactory::GetReaders) lists the reader for every network
file it understands (.csv in each CSV format, .fab, .dat), beside ParaView's own CSV reader for
a .csv (the GUI then asks which reader), and not for a table CSV or a .dat that is no network
(its content-based CanReadFile says no); the reader the GUI creates for the choice, with the
file in its file-name property, reads the network; OpenDataFile opens a .fab with it."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--samples": {"required": True, "help": "Testing/Data"},
                      "--examples": {"required": True, "help": "Examples/Data"}})
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
os.makedirs(args.out, exist_ok=True)

session = servermanager.ActiveConnection.Session
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
factory.UpdateAvailableReaders()


def readers(path):
    """(group, name) of every reader File > Open offers for `path`."""
    found = factory.GetReaders(path, session)
    return [(found.GetString(i), found.GetString(i + 1)) for i in range(0, found.GetNumberOfStrings(), 3)]


OURS = ("sources", "JointNetworkReader")
networks = {  # file -> joints in it
    os.path.join(args.examples, "two_joints.csv"): 2,                     # the project's CSV
    os.path.join(args.examples, "dfn128.csv"): 128,
    os.path.join(args.samples, "porepy_benchmark_3d_case_3.csv"): None,  # PorePy CSV
    os.path.join(args.samples, "porepy_example2.fab"): None,             # FracMan
    os.path.join(args.samples, "dfnworks_user_polygons.dat"): None,      # dfnWorks
}
disk = os.path.join(args.out, "disks.csv")  # the disk CSV
with open(disk, "w") as f:
    f.write("id,cx,cy,cz,radius,dip_direction,dip,set\n1,0,0,0,1,0,90,1\n2,0,0,0,1,90,90,2\n")
networks[disk] = 2

for path, joints in networks.items():
    name = os.path.basename(path)
    offered = readers(path)
    c.check(OURS in offered, "File > Open offers the Joint Network Reader for %s (%s)" % (name, offered))
    if path.endswith(".csv"):
        c.check(("sources", "CSVReader") in offered,
                "%s: ParaView's CSV reader is offered too, so the GUI asks which reader" % name)
    # The GUI creates the chosen reader and sets the file in its file-name property.
    prototype = servermanager.ProxyManager().GetPrototypeProxy(*OURS)
    pname = servermanager.vtkSMCoreUtilities.GetFileNameProperty(prototype)
    c.check(pname == "FileName", "the reader's file-name property is %s" % pname)
    reader = getattr(servermanager.sources, OURS[1])(**{pname: path})
    reader.UpdatePipeline()
    cells = reader.GetDataInformation(0).GetNumberOfCells()
    c.check(cells > 0 and (joints is None or cells == joints), "%s: %d joints read" % (name, cells))
    Delete(reader)

# Files that are no network: left to the other readers.
table = os.path.join(args.out, "table.csv")
with open(table, "w") as f:
    f.write("x,y,z,temperature\n0,0,0,1\n1,0,0,2\n")
tecplot = os.path.join(args.out, "tecplot.dat")
with open(tecplot, "w") as f:
    f.write('TITLE = "not a network"\nVARIABLES = "X", "Y"\nZONE I=2\n0 0\n1 1\n')
for path in (table, tecplot):
    offered = readers(path)
    c.check(OURS not in offered, "%s is not offered to the Joint Network Reader (%s)" % (os.path.basename(path),
                                                                                       offered))
c.check(("sources", "CSVReader") in readers(table), "a table CSV still opens with ParaView's CSV reader")

# OpenDataFile (File > Open without the dialog) opens a .fab, which only this reader claims.
fab = OpenDataFile(os.path.join(args.samples, "porepy_example2.fab"))
c.check(fab is not None and fab.GetXMLName() == "JointNetworkReader",
        "OpenDataFile gives a JointNetworkReader for a .fab (%s)" % (fab.GetXMLName() if fab else None))
c.exit()
