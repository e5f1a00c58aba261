# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch under MPI (2 ranks): the reader and the source give the whole network as piece 0 and
empty pieces elsewhere, so the ranks together hold every joint once (the mesher gathers the
ranks' joints to rank 0: a network on every rank would be meshed once per rank). The script
runs on rank 0 and ends normally (an exit status from one rank upsets mpiexec); CTest reads the
verdict from the output."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--samples": {"required": True, "help": "Testing/Data"}})
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
c = jt.Checks()
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
c.check(ranks == 2, "pvbatch runs on 2 ranks (%d)" % ranks)
for proxy, total in ((JointNetworkReader(FileName=os.path.join(args.samples, "porepy_example2.fab")), 10),
                     (JointNetworkSource(), 128)):
    proxy.UpdatePipeline()
    n = proxy.GetDataInformation().GetNumberOfCells()
    c.check(n == total, "%s: %d joints over the ranks, each once (%d)" % (proxy.GetXMLName(), total, n))
print("%d checks, %d failed" % (c.count, c.failures), flush=True)
