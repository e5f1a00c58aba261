// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared helpers of the solver tests: loading the bundled cases, making joints and faces.

#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PlanarPolygon.h"

#include <string>
#include <vector>

namespace jointmesh::test {

/// Path of a bundled benchmark case file, e.g. CasePath("two_joints.csv").
std::string CasePath(const std::string& file);
/// Path of a file in Testing/Data.
std::string TestDataPath(const std::string& file);
/// Loads Examples/Data/<name>.csv.
JointNetwork LoadCase(const std::string& name);
/// A joint from a flat coordinate list.
Joint MakeJoint(int id, std::initializer_list<double> xyz, int setId = 0);
/// The validated polygon of a joint (a test failure if the joint is invalid).
PlanarPolygon ValidFace(const Joint& j);
/// The paper's 3 faces of two_joints (a smaller copy): joint A (x = 0, 6 x 6) split at z = 0 into
/// two halves, joint B (z = 0, 4 x 4) whole, crossed by the halves' shared chord.
std::vector<PlanarPolygon> SplitTwoJoints();
/// The size field's power-law network (issue 12), from the stochastic source: `joints` joints in
/// three Fisher sets (kappa 10, dips 80/60/30 at dip directions 0/120/240), radii 0.25 to 12.5 on
/// a truncated power law of the source's `alpha` (density r^-(alpha + 1)), in a cube of side
/// `side`, seed 12.
JointNetwork PowerLawNetwork(int joints, double alpha, double side);

}  // namespace jointmesh::test
