# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch script of bench/mpi_conforming_bench.py: meshes a network with the Conforming method
on the MPI ranks pvbatch runs on (1 thread each, input all on rank 0) and prints one line with
the node and triangle counts, the fastest and slowest rank's SecondsTotal and the pieces' points.
With --baseline it only loads the plugin and makes the network (ParaView's own memory)."""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "Testing", "Python"))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--case": {"required": True}, "--radius": {"type": float, "required": True},
                      "--baseline": {"action": "store_true"}})
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
joints = jt.distributed_network(ProgrammableSource, args.case, os.path.join(args.data, args.case + ".vtp"), "root")
if args.baseline:
    # The same pvbatch with the plugin and the network, no mesher: ParaView's own memory.
    joints.UpdatePipeline()
    print("bench-baseline", flush=True)
else:
    mesher = JointParticleMesher(Input=joints)
    mesher.Method = "Conforming"
    mesher.ParticleRadius = args.radius
    mesher.NumberOfThreads = 1
    mesher.UpdatePipeline()
    info = mesher.GetDataInformation(0).DataInformation.GetFieldDataInformation()
    value_range = lambda name: info.GetArrayInformation(name).GetComponentRange(0)  # noqa: E731
    print("bench-result nodes %d triangles %d rank-seconds %.2f %.2f" % (
        value_range("NumberOfParticles")[0], value_range("NumberOfTriangles")[0], *value_range("RankSecondsTotal")),
        flush=True)
    # The points of every piece summed (a shared node counted on each of its ranks).
    print("bench-piece-nodes %d" % mesher.GetDataInformation(0).GetNumberOfPoints(), flush=True)
    print("geometry-seconds %.2f" % value_range("SecondsGeometry")[1], flush=True)
