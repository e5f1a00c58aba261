// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SmallFeatures.h
/// @brief The conforming method's small features: what they are, how they are reported, and the
/// ones found inside a joint's graph (a vertex close to an edge it is not on, acute angles).

#include "conforming/BuildJointGraphs.h"
#include "jointmesh/MeshResult.h"
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <string>
#include <vector>

namespace jointmesh {

/// A small feature found while discretising (reported as a Warning diagnostic too).
struct SmallFeature {
  enum class Kind { ShortEdge, CloseVertices, AcuteAngle, CollapsedEdge };
  Kind kind = Kind::ShortEdge;
  int joint = 0;        ///< joint index where it was seen
  int otherJoint = -1;  ///< the other joint of the intersection involved, -1 if none
  Vec3 where = Vec3::Zero();
  double size = 0.0;  ///< a length (ShortEdge, CloseVertices) or an angle in degrees (AcuteAngle)
};

const char* ToString(SmallFeature::Kind kind);

/// What the conforming method reports as a small feature (issue 12): a graph angle opening into
/// the joint under kSmallAngleDeg, and an edge or a vertex-edge distance under kSmallSizeFactor
/// times the joint's spacing (DiscretizeGraphs' smallFeatureFactor).
inline constexpr double kSmallAngleDeg = 25.0;
inline constexpr double kSmallSizeFactor = 1.0;
/// A triangle is "at" a small feature when one of its vertices is within this many local
/// spacings of the feature's position (SmallFeature::where: the vertex, the apex, the short
/// edge's midpoint), or for an acute angle of theta within that of the part of its wedge
/// narrower than the spacing (h / tan(theta) from the apex). Three spacings: the 1D nodes and the
/// local refinement grade the mesh over about that distance (dfn128: a segment 0.2 r from a
/// boundary edge over 10 r, reported at its two ends, has its thin triangles up to 3.0 spacings
/// from either end).
inline constexpr double kFeatureReach = 3.0;

/// The report's SmallFeatureCounts of a conforming mesh: the features by kind, and every
/// triangle with an angle under kSmallAngleDeg classed as explained (a vertex within
/// kFeatureReach spacings of a feature, spacing = jointSpacing[triangleFace]) or not.
SmallFeatureCounts CountSmallFeatures(const std::vector<SmallFeature>& features, const MeshResult& mesh,
                                      const std::vector<double>& jointSpacing);

/// "(x, y, z)" with 6 significant digits, as the diagnostics write positions.
std::string FormatPoint(const Vec3& p);

/// Appends each small feature to `features` and a Warning to `diagnostics` naming the joint, the
/// other joint of the intersection involved (if any), the position and the size.
class FeatureLog {
 public:
  FeatureLog(const NetworkGeometry& geometry, std::vector<SmallFeature>& features,
             std::vector<Diagnostic>& diagnostics)
      : geometry_(geometry),
        features_(features),
        diagnostics_(diagnostics),
        listed_(geometry.joints.size(), 0) {}
  /// Warnings listed per joint; beyond it one more says the rest are counted, not listed (a
  /// finely divided boundary of 2e4 vertices made 2e4 warnings, most of the run's time).
  static constexpr int kListedPerJoint = 100;
  void Add(SmallFeature::Kind kind, int joint, int other, const Vec3& where, double size);
  /// The joint on the other side of graph edge label `label` (JointGraph::edgeSegment) of joint
  /// `joint`; -1 for a boundary edge.
  int OtherJoint(std::size_t joint, int label) const;

 private:
  const NetworkGeometry& geometry_;
  std::vector<SmallFeature>& features_;
  std::vector<Diagnostic>& diagnostics_;
  std::vector<int> listed_;  // per joint: warnings listed so far
};

/// A graph vertex closer than the spacing to a graph edge it is not on.
struct CloseVertex {
  int vertex = 0;  ///< JointGraph vertex index
  int edge = 0;    ///< JointGraph edge index
  double distance = 0.0;
};

/// Thresholds of FindJointFeatures.
struct FeatureThresholds {
  double near = 0.0;           ///< vertex-to-edge distances below this are returned (the spacing)
  double length = 0.0;         ///< ... and reported below this (CloseVertices)
  double acuteAngleDeg = 0.0;  ///< angles opening into the joint below this are reported (AcuteAngle)
};

/// The small features inside joint `joint`'s graph `g`, vertex by vertex (in this order, so the
/// diagnostics come in a fixed order): every vertex closer than `limits.near` to an edge it is
/// not on, unless an edge joins it to one of that edge's ends (that short edge is reported as
/// such), reported below `limits.length`; then every angle under `limits.acuteAngleDeg` between
/// consecutive edges at the vertex that opens into the joint. Returns the close vertex-edge pairs
/// found below `limits.near` (reported or not), in vertex then edge order: they set local sizes.
std::vector<CloseVertex> FindJointFeatures(const JointGraph& g, const PlanarPolygon& poly, std::size_t joint,
                                           const FeatureThresholds& limits, FeatureLog& log);

}  // namespace jointmesh
