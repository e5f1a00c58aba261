# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython client of RunClientServer.py (issue 15): connects to a pvserver on 2 MPI ranks,
loads the plugin on the server, meshes dfn128 with the Conforming method and fetches the
report; writes the figures as JSON (--json)."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--port": {"type": int, "required": True}, "--json": {"required": True}})
from paraview.simple import *  # noqa: E402,F401,F403

Connect("localhost", args.port)
LoadPlugin(args.plugin, remote=True, ns=globals())
reader = XMLPolyDataReader(FileName=[os.path.join(args.data, "dfn128.vtp")])
mesher = JointParticleMesher(Input=reader)
mesher.Method = "Conforming"
mesher.ParticleRadius = 0.2
mesher.UpdatePipeline()
info = mesher.GetDataInformation(0).DataInformation.GetFieldDataInformation()


def value_range(name):
    a = info.GetArrayInformation(name)
    return list(a.GetComponentRange(0)) if a else None


mesh = servermanager.Fetch(mesher)  # the pieces appended on the client
result = {"NumberOfRanks": value_range("NumberOfRanks"), "Rank": value_range("Rank"),
          "NumberOfParticles": value_range("NumberOfParticles"),
          "NumberOfTriangles": value_range("NumberOfTriangles"),
          "fetched_triangles": mesh.GetNumberOfCells(),
          "has_global_ids": mesh.GetPointData().GetGlobalIds() is not None
          or mesh.GetPointData().GetArray("GlobalNodeIds") is not None}
print(result, flush=True)
with open(args.json, "w") as f:
    json.dump(result, f)
Disconnect()
