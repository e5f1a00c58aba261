// SPDX-License-Identifier: GPL-3.0-or-later
#include "volume/TetGenCall.h"

#include "jointmesh/core/Diagnostics.h"

#define TETLIBRARY
#include <tetgen.h>

#include <string>

namespace jointmesh {
namespace {

std::string TetGenReason(int code) {
  switch (code) {
    case 1:
      return "out of memory";
    case 2:
      return "internal error of TetGen";
    case 3:
      return "the joint triangles intersect each other (a joint mesh that is not conforming: joints "
             "that cross must share the intersection's edges)";
    case 4:
      return "a very small input feature (nodes or triangles closer than TetGen's tolerance)";
    case 5:
      return "two very close input facets";
    case 10:
      return "an input error";
    default:
      return "error code " + std::to_string(code);
  }
}

void FillInput(tetgenio& in, const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& facets) {
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < 3; ++d) in.pointlist[3 * i + static_cast<std::size_t>(d)] = points[i][d];
  in.numberoffacets = static_cast<int>(facets.size());
  in.facetlist = new tetgenio::facet[facets.size()];
  for (std::size_t f = 0; f < facets.size(); ++f) {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (std::size_t c = 0; c < 3; ++c) facet.polygonlist[0].vertexlist[c] = facets[f][c];
  }
}

void FillBackground(tetgenio& bg, const TetGenBackground& b) {
  bg.firstnumber = 0;
  bg.numberofpoints = static_cast<int>(b.nodes.size());
  bg.pointlist = new REAL[3 * b.nodes.size()];
  bg.numberofpointmtrs = 1;
  bg.pointmtrlist = new REAL[b.nodes.size()];
  for (std::size_t i = 0; i < b.nodes.size(); ++i) {
    for (int d = 0; d < 3; ++d) bg.pointlist[3 * i + static_cast<std::size_t>(d)] = b.nodes[i][d];
    bg.pointmtrlist[i] = b.sizes[i];
  }
  bg.numberofcorners = 4;
  bg.numberoftetrahedra = static_cast<int>(b.tets.size());
  bg.tetrahedronlist = new int[4 * b.tets.size()];
  for (std::size_t t = 0; t < b.tets.size(); ++t)
    for (std::size_t c = 0; c < 4; ++c) bg.tetrahedronlist[4 * t + c] = b.tets[t][c];
}

}  // namespace

TetGenResult RunTetGen(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& facets,
                       const std::string& switches, const TetGenBackground* background) {
  tetgenio in, out, bg;  // tetgenio frees its arrays with delete[] in its destructor
  FillInput(in, points, facets);
  if (background) FillBackground(bg, *background);
  tetgenbehavior behaviour;
  std::string copy = switches;
  if (!behaviour.parse_commandline(copy.data()))
    throw JointMeshError("MeshVolume: TetGen rejected the switches -" + switches);
  try {
    tetrahedralize(&behaviour, &in, &out, nullptr, background ? &bg : nullptr);
  } catch (int code) {
    throw JointMeshError("MeshVolume: TetGen failed: " + TetGenReason(code));
  }
  TetGenResult result;
  result.nodes.resize(static_cast<std::size_t>(out.numberofpoints));
  for (std::size_t i = 0; i < result.nodes.size(); ++i)
    result.nodes[i] = Vec3(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  if (out.numberofcorners != 4)
    throw JointMeshError("MeshVolume: TetGen returned elements that are not linear tetrahedra");
  result.tets.resize(static_cast<std::size_t>(out.numberoftetrahedra));
  for (std::size_t t = 0; t < result.tets.size(); ++t)
    for (std::size_t c = 0; c < 4; ++c) result.tets[t][c] = out.tetrahedronlist[4 * t + c];
  return result;
}

}  // namespace jointmesh
