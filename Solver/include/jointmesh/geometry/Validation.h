// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Validation.h
/// @brief Checks each input joint and turns it into an exactly planar polygon.

#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PlanarPolygon.h"

#include <cstddef>
#include <vector>

namespace jointmesh {

/// The largest |coordinate| validation accepts: beyond it squares and cross products of
/// coordinate differences come near overflow (1e154 squared is out of double's range).
constexpr double kMaxAbsCoordinate = 1e100;

struct ValidationOptions {
  /// Largest distance of a vertex from the joint's least-squares plane, relative to the joint's
  /// diameter; joints within it are projected onto the plane, joints beyond it are rejected.
  double planarityTolerance = 1e-6;
  /// Joints with more vertices are rejected (named, with the count); every step after
  /// validation is O(n log n) or better in the vertices of a joint, this bounds the memory.
  std::size_t maxVerticesPerJoint = 1000000;
};

/// A joint that passed validation.
struct ValidJoint {
  int index = 0;  ///< position in JointNetwork::joints
  int id = 0;     ///< Joint::id
  int setId = 0;  ///< Joint::setId
  PlanarPolygon polygon;
};

struct ValidationResult {
  std::vector<ValidJoint> joints;       ///< the joints that passed, in input order
  std::vector<Diagnostic> diagnostics;  ///< one error per rejected joint, naming it
};

/// Validates one joint. Rejects: more than options.maxVerticesPerJoint vertices, a coordinate
/// beyond kMaxAbsCoordinate or whose products overflow, fewer than 3 distinct vertices,
/// non-finite coordinates, zero
/// area, self-intersection, a vertex off the best-fit plane beyond the tolerance (the distance is
/// reported). Removes repeated consecutive vertices and collinear ones. Returns false and appends
/// an error to `diagnostics` when rejected.
bool ValidateJoint(const Joint& joint, const ValidationOptions& options, PlanarPolygon& polygon,
                   std::vector<Diagnostic>& diagnostics);

/// Validates every joint of the network (joint ids must be unique; duplicates are an error).
ValidationResult ValidateNetwork(const JointNetwork& network, const ValidationOptions& options);

}  // namespace jointmesh
