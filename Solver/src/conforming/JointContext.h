// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file JointContext.h
/// @brief What one joint's interior steps read (JointContext) and what they make (JointMesh).

#include "conforming/DiscretizeGraphs.h"
#include "geometry/PolygonLocator.h"
#include "jointmesh/MeshOptions.h"
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "relax/RelaxParticles.h"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace jointmesh {

/// An acute graph angle of a joint, where the local refinement stays out: the wedge is narrower
/// than 2r within `reach` of its apex.
struct AcuteWedge {
  Vec2 apex;  ///< in the joint's plane frame
  double reach = 0.0;
};

/// One joint's inputs, shared by its steps. Per-joint results depend on these only, never on
/// another joint's steps, so they do not depend on the thread count.
struct JointContext {
  const ValidJoint& joint;
  const detail::PolygonLocator& locator;    ///< joint.polygon.Contains2d, fast for many vertices
  std::size_t index;                        ///< into NetworkGeometry::joints (keys its random stream)
  const Discretization1D& d;                ///< the network's 1D nodes (3D positions, sizes, vertex flags)
  const JointNodes1D& jn;                   ///< this joint's 1D nodes and constraint pieces
  const std::vector<char>& boundaryShared;  ///< per jn.boundaryEdges: 1 when another joint has the piece
  const std::vector<AcuteWedge>& acute;     ///< the joint's acute graph angles
  double r;                                 ///< particle radius (the spacing is 2r)
  double dMax;                              ///< the network's largest joint diameter
  const MeshOptions& options;
  const ConformingOptions& conf;  ///< options.conforming
};

/// A joint's 2D nodes between steps: its 1D nodes [0, n1) then the interior nodes, and which
/// of them do not move (the 1D nodes, corner nodes).
struct JointNodes2D {
  std::vector<Vec2> pts;
  std::vector<char> pinned;
};

/// What one joint's interior meshing produced.
struct JointMesh {
  std::vector<Vec2> interior;                ///< interior node positions (2D)
  std::vector<char> interiorOnBoundary;      ///< per interior node: 1 for a boundary split node
  std::vector<Vec2> smoothed;                ///< interior nodes after relaxation and smoothing
  std::vector<std::array<int, 2>> requests;  ///< shared 1D pieces (global ids) refinement would split
  /// the joint's own boundary 1D nodes that the star smoothing slid along their boundary edge
  /// (local 1D index, new 2D position); AssembleConforming lifts them into the result
  std::vector<std::pair<int, Vec2>> moved1D;
  std::vector<std::array<int, 3>> triangles;  ///< local: [0, n1D) the joint's 1D nodes, then interior
  /// FinishJoint's constrained Delaunay triangles of the 1D and smoothed nodes (before the
  /// refinement), numbered as `triangles`: the start of the joint's finish again after a shared
  /// split (by flips, not from scratch). Empty when there are no split passes; MeshConforming
  /// frees it before the assembly.
  std::vector<std::array<int, 3>> smoothTriangles;
  std::size_t requested = 0, seeded = 0, removed = 0, onLattice = 0;
  RelaxReport relax;
  bool stalled = false;                ///< the relaxation stopped on ConformingOptions' stall criterion
  int sweeps = 0, triangulations = 0;  ///< smoothing sweeps done, triangulations during them
  double secondsSeed = 0, secondsRelax = 0, secondsTriangulate = 0, secondsSmooth = 0;
  std::vector<Diagnostic> diagnostics;
};

}  // namespace jointmesh
