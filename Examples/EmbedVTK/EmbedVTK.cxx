// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes a joint network (.vtp, one polygon cell per joint) with vtkJointParticleMesher in a
// plain VTK pipeline and writes the triangles.
//   EmbedVTK network.vtp mesh.vtp [particle radius]
#include <vtkJointParticleMesher.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[]) {
  if (argc < 3) {
    std::cerr << "usage: " << argv[0] << " network.vtp mesh.vtp [particle radius]\n";
    return 2;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(argv[1]);

  vtkNew<vtkJointParticleMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  if (argc > 3) mesher->SetParticleRadius(std::atof(argv[3]));

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(mesher->GetOutputPort(0));  // port 0: Mesh, 1: Nodes, 2: Intersections
  writer->SetFileName(argv[2]);
  if (writer->Write() != 1) {
    std::cerr << "meshing failed\n";
    return 1;
  }
  vtkPolyData* mesh = mesher->GetOutput(0);
  auto report = [mesh](const char* name) {
    vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
    return a ? a->GetTuple1(0) : -1.0;
  };
  auto* relaxation = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("Relaxation"));
  std::cout << "nodes: " << mesh->GetNumberOfPoints() << "\ntriangles: " << mesh->GetNumberOfCells()
            << "\nparticle radius: " << report("ParticleRadius")
            << "\nrelaxation: " << (relaxation ? relaxation->GetValue(0) : std::string("?"))
            << "\nwritten: " << argv[2] << "\n";
  return mesh->GetNumberOfCells() > 0 ? 0 : 1;
}
