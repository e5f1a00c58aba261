// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes a network file with MeshNetwork (conforming, the default) and writes it with WriteGmsh,
// for the gmsh round trip of TestGmshRead.py. Usage:
//   MeshToGmsh <network file> <out.msh> [radius (0: automatic)] [joint|set]
// Writes <out.msh>, the same in binary <out.msh>.binary.msh, its groups CSV <out.msh>.csv, and
// <out.msh>.json with the counts of the MeshResult that the test compares gmsh's reading with.
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/outputs/WriteGmsh.h"

#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <set>
#include <string>

int main(int argc, char** argv) {
  using namespace jointmesh;
  if (argc < 3) {
    std::cerr << "usage: MeshToGmsh <network file> <out.msh> [radius] [joint|set]\n";
    return 2;
  }
  try {
    const std::string out = argv[2];
    MeshOptions options;
    if (argc > 3) options.particleRadius = std::atof(argv[3]);
    GmshOptions gmsh;
    if (argc > 4 && std::string(argv[4]) == "set") gmsh.grouping = GmshOptions::Grouping::Set;
    const MeshResult mesh = MeshNetwork(ReadNetworkFile(argv[1]).network, options);
    WriteGmsh(mesh, gmsh, out);
    WriteGmshGroupsCsv(mesh, gmsh, out + ".csv");
    GmshOptions binary = gmsh;
    binary.binary = true;
    WriteGmsh(mesh, binary, out + ".binary.msh");
    std::size_t lines = 0;
    std::set<std::pair<int, int>> pairs;
    for (const IntersectionLine& line : mesh.intersections) {
      if (line.nodes.size() < 2) continue;
      lines += line.nodes.size() - 1;
      pairs.insert(std::minmax(line.jointIdA, line.jointIdB));
    }
    std::ofstream json(out + ".json");
    json << "{\"nodes\": " << mesh.nodes.size() << ", \"triangles\": " << mesh.triangles.size()
         << ", \"lines\": " << lines << ", \"joints\": [";
    const std::set<int> joints(mesh.triangleJointId.begin(), mesh.triangleJointId.end());
    const std::set<int> sets(mesh.triangleSetId.begin(), mesh.triangleSetId.end());
    const char* sep = "";
    for (int j : joints) json << sep << j, sep = ", ";
    json << "], \"sets\": [";
    sep = "";
    for (int s : sets) json << sep << s, sep = ", ";
    json << "], \"pairs\": [";
    sep = "";
    for (const auto& [a, b] : pairs) json << sep << "[" << a << ", " << b << "]", sep = ", ";
    json << "]}\n";
    std::cout << "MeshToGmsh: " << mesh.nodes.size() << " nodes, " << mesh.triangles.size() << " triangles, "
              << lines << " lines, " << pairs.size() << " intersecting pairs -> " << out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "MeshToGmsh: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
