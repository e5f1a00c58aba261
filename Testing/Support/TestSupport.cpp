// SPDX-License-Identifier: GPL-3.0-or-later
#include "TestSupport.h"
#include "jointmesh/geometry/Validation.h"
#include "jointmesh/inputs/NetworkCsv.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <gtest/gtest.h>

#include <vector>

namespace jointmesh::test {

std::string CasePath(const std::string& file) { return std::string(JOINTMESH_CASES_DIR) + "/" + file; }
std::string TestDataPath(const std::string& file) { return std::string(JOINTMESH_TESTDATA_DIR) + "/" + file; }

JointNetwork LoadCase(const std::string& name) { return ReadNetworkCsv(CasePath(name + ".csv")); }

Joint MakeJoint(int id, std::initializer_list<double> xyz, int setId) {
  Joint j;
  j.id = id;
  j.setId = setId;
  const std::vector<double> c(xyz);
  for (std::size_t i = 0; i + 2 < c.size(); i += 3) j.vertices.emplace_back(c[i], c[i + 1], c[i + 2]);
  return j;
}

PlanarPolygon ValidFace(const Joint& j) {
  PlanarPolygon poly;
  std::vector<Diagnostic> diags;
  EXPECT_TRUE(ValidateJoint(j, ValidationOptions{}, poly, diags));
  return poly;
}

std::vector<PlanarPolygon> SplitTwoJoints() {
  return {ValidFace(MakeJoint(1, {0, -3, 0, 0, 3, 0, 0, 3, 3, 0, -3, 3})),
          ValidFace(MakeJoint(2, {0, -3, -3, 0, 3, -3, 0, 3, 0, 0, -3, 0})),
          ValidFace(MakeJoint(3, {2, 0, 0, -2, 0, 0, -2, 4, 0, 2, 4, 0}))};
}

JointNetwork PowerLawNetwork(int joints, double alpha, double side) {
  NetworkSpec spec;
  spec.domain = Box{Vec3::Zero(), Vec3::Constant(side)};
  spec.seed = 12;
  const double dips[3][2] = {{0, 80}, {120, 60}, {240, 30}};
  for (int s = 0; s < 3; ++s) {
    JointSetSpec set;
    set.count = joints / 3 + (s < joints % 3 ? 1 : 0);
    set.meanDipDirection = dips[s][0];
    set.meanDip = dips[s][1];
    set.orientation = OrientationDistribution::Fisher;
    set.kappa = 10;
    set.size.distribution = SizeDistribution::TruncatedPowerLaw;
    set.size.min = 0.25;
    set.size.max = 12.5;
    set.size.alpha = alpha;
    spec.sets.push_back(set);
  }
  return GenerateNetwork(spec);
}

}  // namespace jointmesh::test
