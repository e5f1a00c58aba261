# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch (any number of MPI ranks): each rank reads every joint but keeps only its share
(cell i on rank i % ranks); the Paper method gathers them to every rank, and each rank meshes
its spatial share (the distributed runs are checked in TestMPIPaper.py and TestMPIConforming.py). Writes the
global counts and bounds as JSON (--json) for RunMPI.py to compare between 1 and 2 ranks."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jointmesh_testing as jt  # noqa: E402

args = jt.parse_args({"--case": {"required": True}, "--json": {"required": True}})
from paraview.simple import *  # noqa: E402,F401,F403

jt.load_plugin(args.plugin, globals())
path = os.path.join(args.data, args.case + ".vtp")
joints = ProgrammableSource(OutputDataSetType="vtkPolyData")
joints.ScriptRequestInformation = """
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
self.GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
"""
joints.Script = """
from vtkmodules.vtkCommonCore import vtkIdList, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
info = self.GetOutputInformation(0)
piece, pieces = info.Get(sddp.UPDATE_PIECE_NUMBER()), info.Get(sddp.UPDATE_NUMBER_OF_PIECES())
reader = vtkXMLPolyDataReader()
reader.SetFileName(%r)
reader.Update()
full = reader.GetOutput()
out = self.GetPolyDataOutput()
out.SetPoints(full.GetPoints())
polys = vtkCellArray()
arrays = {}
for name in ("JointId", "SetId"):
    arrays[name] = vtkIntArray()
    arrays[name].SetName(name)
ids = vtkIdList()
for cell in range(full.GetNumberOfCells()):
    if cell %% pieces != piece:
        continue
    full.GetCellPoints(cell, ids)
    polys.InsertNextCell(ids)
    for name, a in arrays.items():
        a.InsertNextValue(int(full.GetCellData().GetArray(name).GetTuple1(cell)))
out.SetPolys(polys)
for a in arrays.values():
    out.GetCellData().AddArray(a)
""" % path
mesher = JointParticleMesher(Input=joints)
mesher.Method = "Paper"
mesher.UpdatePipeline()
mesh_info, nodes_info = mesher.GetDataInformation(0), mesher.GetDataInformation(1)
ranks = mesh_info.DataInformation.GetFieldDataInformation().GetArrayInformation("NumberOfRanks")
result = {
    "ranks": servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions(),
    "meshed_on_ranks": ranks.GetComponentRange(0)[1] if ranks else None,
    "input_cells": joints.GetDataInformation().GetNumberOfCells(),
    "mesh_points": mesh_info.GetNumberOfPoints(),
    "mesh_triangles": mesh_info.GetNumberOfCells(),
    "nodes_vertices": nodes_info.GetNumberOfCells(),
    "bounds": list(mesh_info.GetBounds()),
}
print(result, flush=True)
with open(args.json, "w") as f:
    json.dump(result, f)
