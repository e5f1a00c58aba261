// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MeshVolume.h
/// @brief A tetrahedral mesh of the domain box around a conforming joint mesh (discrete
/// fracture-matrix models): every joint triangle is a face of the tetrahedra on both sides.

#include "jointmesh/MeshOptions.h"
#include "jointmesh/MeshResult.h"
#include "jointmesh/core/Types.h"

#include <array>
#include <vector>

namespace jointmesh {

/// Options of MeshVolume. Sizes are lengths (edge lengths of the tetrahedra).
struct VolumeOptions {
  /// The size grows by this much per unit distance away from the joints (h = h_joint + g d, h_joint
  /// the mean edge length of the joint mesh at its nodes), up to the maximum size: in the box
  /// faces' meshes and, with gradeInside, inside the box. Above about 0.5 the quality drops at the
  /// box faces, whose coarse triangles TetGen may not split (-Y): one joint in a 4 m box, maximum
  /// size 1.5, 98.0 % good at 0.6 with gradeInside, 93.1 % at 1.0, 87.5 % at 1.0 without.
  double gradation = 0.3;
  /// Follow that size field inside the box too (TetGen's -m with a background lattice of the
  /// sizes). Off (the default): TetGen's quality refinement grades from the joints' triangles by
  /// itself, as fast as the quality bounds let it, up to the maximum size (-a), and gradation acts
  /// on the box faces only. dfn128 (r = 0.06): 0.80 M tetrahedra off, 1.34 M on (gradation 0.3),
  /// 1.42 M at gradation 1 with the size at 0.7 of h; about 2,500 bad ones in each case.
  bool gradeInside = false;
  /// Largest tetrahedron edge length; 0: automatic, a tenth of the box's longest side.
  double maximumSize = 0.0;
  /// Quality bound of the refinement: circumradius / shortest edge (TetGen's -q). TetGen needs
  /// at least 1.0 here; 2.0 is this project's acceptance bound, 1.5 its default target.
  double radiusEdgeRatio = 1.5;
  /// Quality bound of the refinement: smallest dihedral angle in degrees (TetGen's -q/).
  double minimumDihedralDeg = 10.0;
};

/// The run report of MeshVolume.
struct VolumeReport {
  std::size_t tetrahedra = 0, nodes = 0;
  std::size_t inputNodes = 0;     ///< the joint mesh's nodes (the first nodes of the volume mesh)
  std::size_t boxFaceNodes = 0;   ///< nodes MeshVolume put on the box faces (not joint nodes)
  std::size_t steinerPoints = 0;  ///< nodes TetGen added (inside the box; see the two below)
  /// TetGen's nodes on the box faces, and joint triangles that are not a face of two
  /// tetrahedra (split by a Steiner point); both 0 by construction (-Y keeps every input facet),
  /// reported (with the positions of the box ones) if it ever happens.
  std::size_t steinerOnBox = 0, jointTrianglesLost = 0;
  std::vector<Vec3> steinerOnBoxPositions;
  double worstDihedralDeg = 0.0;  ///< the smallest dihedral angle of all tetrahedra
  double worstRadiusEdge = 0.0;   ///< the largest circumradius / shortest edge
  /// Fraction of tetrahedra with a dihedral angle >= 5 degrees and radius-edge <= 2.
  double fractionGood = 0.0;
  double maximumSize = 0.0;  ///< the maximum size used
  /// Seconds: the intersection check of the joint mesh (FindCrossings), the box faces' meshes (with
  /// the size field), TetGen's meshing, the whole call.
  double secondsCheck = 0.0, secondsBoxFaces = 0.0, secondsTetGen = 0.0, secondsTotal = 0.0;
};

/// A tetrahedral mesh of the box. Node i < report.inputNodes is node i of the joint mesh, at the
/// same coordinates; tetrahedra are positively oriented ((b-a) x (c-a) . (d-a) > 0).
struct VolumeMesh {
  std::vector<Vec3> nodes;                ///< #N by 3
  std::vector<std::array<int, 4>> tets;   ///< #T by 4 node indices
  std::vector<double> tetMinDihedralDeg;  ///< #T smallest dihedral angle, degrees
  std::vector<double> tetRadiusEdge;      ///< #T circumradius / shortest edge (regular: 0.612)
  /// #F (one per joint triangle, in the joint mesh's order) the two tetrahedra sharing it; the
  /// second is -1 for a triangle on the box boundary.
  std::vector<std::array<int, 2>> jointFaceTets;
  VolumeReport report;
};

/// Meshes `box` with tetrahedra that keep every triangle and node of `joints` (the conforming
/// method's result, joints clipped to the box: GeometryOptions::clipToDomain) unchanged, by
/// TetGen's constrained Delaunay refinement with the input surface preserved (-pYq). The box
/// faces are triangulated first, with the joints' traces on them as constraints and a size that
/// grows with `options.gradation` from the joints' spacing up to the maximum size; inside, the
/// tetrahedra grow from the joints' spacing by TetGen's refinement, bounded by the maximum size.
/// Throws JointMeshError on an empty joint mesh, a node outside the box, a joint triangle lying
/// in a box face, or joints that cross without shared edges (a non-conforming mesh).
/// `progress` (fraction, 0) is called between the phases; returning false aborts (throws
/// JointMeshError "aborted").
VolumeMesh MeshVolume(const MeshResult& joints, const Box& box, const VolumeOptions& options,
                      const ProgressCallback& progress = {});

/// Smallest dihedral angle (degrees) and circumradius / shortest edge of a tetrahedron.
std::array<double, 2> TetQuality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace jointmesh
