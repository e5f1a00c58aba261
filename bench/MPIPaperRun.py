# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch script of bench/mpi_paper_bench.py: the Paper method on dfn128 (every joint read on
rank 0, gathered by the mesher), saved as .pvtp; rank 0 reads every piece back and prints each
rank's SecondsRelax, SecondsTotal, points and its Relaxation text (with the halo figures)."""
import argparse
import os
import re
import tempfile

p = argparse.ArgumentParser()
p.add_argument("--plugin", required=True)
p.add_argument("--data", required=True)
p.add_argument("--case", default="dfn128")
a = p.parse_args()
from paraview.simple import *  # noqa: E402,F401,F403

LoadPlugin(a.plugin, ns=globals())
joints = XMLPolyDataReader(FileName=os.path.join(a.data, a.case + ".vtp"))
mesher = JointParticleMesher(Input=joints)
mesher.Method = "Paper"
mesher.NumberOfThreads = 1
mesher.UpdatePipeline()
out = tempfile.mkdtemp(prefix="jointmesh-paper-bench-")
pvtp = os.path.join(out, "mesh.pvtp")
SaveData(pvtp, proxy=OutputPort(mesher, 0))
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

for rank, src in enumerate(re.findall(r'<Piece\s+Source="([^"]+)"', open(pvtp).read())):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(out, src))
    r.Update()
    fd = r.GetOutput().GetFieldData()
    print("bench-rank %d points %d steps %d seconds-relax %.3f seconds-total %.3f relaxation: %s" % (
        rank, r.GetOutput().GetNumberOfPoints(), fd.GetArray("NumberOfSteps").GetValue(0),
        fd.GetArray("RankSecondsRelax").GetValue(rank), fd.GetArray("RankSecondsTotal").GetValue(rank),
        fd.GetAbstractArray("Relaxation").GetValue(0)), flush=True)
