// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 15's distributed Conforming benchmark in a plain VTK application (no ParaView): the
// product embedded in any VTK program that runs under MPI. vtkMPIController is the global
// controller, the network is made (or read) on rank 0 only, and every rank runs
// vtkJointParticleMesher (Conforming, 1 thread) with UpdatePiece(rank, ranks, 0).
//   mpiexec --allow-run-as-root --oversubscribe -np 1|2 BenchMPIConforming [hexagons:N | network.vtp]
//       [radius = 0.04]
// hexagons:N is bench/RandomHexagons.h's network (seed 7; N = 1800 at r = 0.04: about a
// million nodes). Prints one line a rank (wall and CPU seconds of the update, the nodes of its
// piece, the resident set before the update, the peak resident set) and one summary line (the
// whole network's nodes, the slowest rank, the largest peak; at one rank the whole process's
// bytes per output node). Peak: getrusage's ru_maxrss, the whole process's high-water mark;
// above the baseline: the peak minus the resident set before the update (MB here are MiB).
#include "RandomHexagons.h"

#include <vtkJointParticleMesher.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <sys/resource.h>
#include <sys/time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

// The resident set now (VmRSS of /proc/self/status), in kB; 0 where there is none.
double ResidentKb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  double kb = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> kb;
      return kb;
    }
    in.ignore(1 << 16, '\n');
  }
  return 0;
}

double PeakKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss);
}

double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return s(u.ru_utime) + s(u.ru_stime);
}

// hexagons:N as vtkPolyData: one polygon a joint with the JointId and SetId cell arrays.
vtkSmartPointer<vtkPolyData> Hexagons(int n) {
  const jointmesh::JointNetwork net =
      jointmesh::bench::RandomHexagons(n, jointmesh::bench::DefaultSide(n), 7);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> jointId, setId;
  jointId->SetName("JointId");
  setId->SetName("SetId");
  for (const jointmesh::Joint& j : net.joints) {
    polys->InsertNextCell(static_cast<int>(j.vertices.size()));
    for (const auto& v : j.vertices) polys->InsertCellPoint(points->InsertNextPoint(v.x(), v.y(), v.z()));
    jointId->InsertNextValue(j.id);
    setId->InsertNextValue(j.setId);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(jointId);
  pd->GetCellData()->AddArray(setId);
  return pd;
}

vtkSmartPointer<vtkPolyData> Network(const std::string& source) {
  const std::string prefix = "hexagons:";
  if (source.rfind(prefix, 0) == 0) return Hexagons(std::atoi(source.c_str() + prefix.size()));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(source.c_str());
  reader->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(reader->GetOutput());
  return pd;
}

// Per rank: wall s, CPU s, piece nodes, resident kB before, peak kB.
constexpr int kFigures = 5;

}  // namespace

int main(int argc, char** argv) {
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId(), ranks = controller->GetNumberOfProcesses();
  const std::string source = argc > 1 ? argv[1] : "hexagons:1800";
  const double radius = argc > 2 ? std::atof(argv[2]) : 0.04;

  {
    // The input all on rank 0 (the mesher gathers it to every rank); empty elsewhere.
    auto input = rank == 0 ? Network(source) : vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkJointParticleMesher> mesher;
    mesher->SetInputData(input);
    mesher->SetMethod(vtkJointParticleMesher::CONFORMING);
    mesher->SetParticleRadius(radius);
    mesher->SetNumberOfThreads(1);

    double mine[kFigures] = {0, 0, 0, ResidentKb(), 0};
    const double cpu0 = CpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    mesher->UpdatePiece(rank, ranks, 0);
    mine[0] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    mine[1] = CpuSeconds() - cpu0;
    vtkPolyData* mesh = mesher->GetOutput(0);
    mine[2] = static_cast<double>(mesh->GetNumberOfPoints());
    mine[4] = PeakKb();
    vtkDataArray* whole = mesh->GetFieldData()->GetArray("NumberOfParticles");
    const double nodes = whole ? whole->GetTuple1(0) : 0.0;

    std::vector<double> all(static_cast<std::size_t>(kFigures * ranks));
    controller->Gather(mine, all.data(), kFigures, 0);
    if (rank == 0) {
      double slowest = 0, cpuMax = 0, peakMax = 0, aboveMax = 0, pieceNodes = 0;
      for (int r = 0; r < ranks; ++r) {
        const double* f = &all[static_cast<std::size_t>(kFigures * r)];
        std::printf(
            "rank %d/%d: update %.2f s wall %.2f s CPU, piece nodes %.0f, RSS before %.0f MB, peak RSS %.0f "
            "MB\n",
            r, ranks, f[0], f[1], f[2], f[3] / 1024.0, f[4] / 1024.0);
        slowest = std::max(slowest, f[0]);
        cpuMax = std::max(cpuMax, f[1]);
        peakMax = std::max(peakMax, f[4]);
        aboveMax = std::max(aboveMax, f[4] - f[3]);
        pieceNodes += f[2];
      }
      std::printf(
          "summary: %s r=%g ranks=%d threads=1 nodes=%.0f piece-nodes=%.0f slowest-update-s=%.2f "
          "max-cpu-s=%.2f max-peak-rss-MB=%.1f max-above-baseline-MB=%.1f baseline-rss-MB(rank0)=%.1f",
          source.c_str(), radius, ranks, nodes, pieceNodes, slowest, cpuMax, peakMax / 1024.0,
          aboveMax / 1024.0, all[3] / 1024.0);
      if (ranks == 1 && nodes > 0) std::printf(" bytes/node(whole-process)=%.0f", peakMax * 1024.0 / nodes);
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  controller->Finalize();
  return 0;
}
