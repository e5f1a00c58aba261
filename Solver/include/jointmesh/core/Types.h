// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Types.h
/// @brief The input of JointMesh: a network of planar joint polygons and an optional domain box.

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace jointmesh {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// Axis-aligned box `[lo, hi]`.
struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();

  bool IsValid() const { return (lo.array() <= hi.array()).all() && lo.allFinite() && hi.allFinite(); }
  bool Overlaps(const Box& other) const {
    return (lo.array() <= other.hi.array()).all() && (other.lo.array() <= hi.array()).all();
  }
  static Box Empty();
  void Extend(const Vec3& p);
};

/// One input joint (rock joint, fracture): a planar polygon, convex or not, any orientation.
struct Joint {
  int id = 0;                  ///< the user's joint id, carried to every face, node and triangle
  int setId = 0;               ///< the joint set the joint belongs to
  std::vector<Vec3> vertices;  ///< #V by 3, in order around the polygon, V >= 3
};

/// A joint network: the joints and, optionally, the model domain they are clipped to.
struct JointNetwork {
  std::vector<Joint> joints;
  std::optional<Box> domain;
};

}  // namespace jointmesh
