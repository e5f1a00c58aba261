// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Diagnostics.h
/// @brief Messages about the input and the run: every problem names the joint(s) concerned.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace jointmesh {

enum class Severity { Info, Warning, Error };

/// One message of a run. Joint ids are the user's ids (Joint::id), -1 when not about a joint.
struct Diagnostic {
  Severity severity = Severity::Info;
  int jointId = -1;
  int otherJointId = -1;
  std::string message;
};

/// Formats a diagnostic as one line, e.g. "error: joint 7: fewer than 3 distinct vertices".
std::string Format(const Diagnostic& d);

/// True when any diagnostic is an error.
bool HasErrors(const std::vector<Diagnostic>& diagnostics);

/// A face the Paper method's small-face rule removed: reported, like a diagnostic, so every
/// input joint is accounted for.
struct RemovedFace {
  int jointId = 0;  ///< the user's joint id
  double area = 0.0;
  std::string reason;
};

/// The conforming method's small features by kind and the triangles with an angle under 25
/// degrees they explain (issue 12, docs/CONFORMING.md "Small features and bad triangles"): a
/// triangle is explained when one of its vertices lies within kFeatureReach local spacings of a
/// reported small feature. All 0 for the Paper method.
struct SmallFeatureCounts {
  std::size_t smallAngle = 0;  ///< graph angles under 25 degrees opening into a joint (AcuteAngle)
  std::size_t smallSize = 0;   ///< short edges, close vertex-edge pairs, collapsed edges under the spacing
  std::size_t trianglesUnder25 = 0;  ///< triangles with an angle under 25 degrees
  std::size_t explained = 0;         ///< ... with a vertex at a small feature
  std::size_t unexplained = 0;       ///< ... without (trianglesUnder25 - explained)
  /// The largest distance, in local spacings, from a triangle under 25 degrees to the nearest
  /// small feature (the smallest over its vertices), among the distances measured: features are
  /// looked for within 6 of the largest spacings (every acute angle whatever its distance), so a
  /// triangle with none near does not count here. 0 when there is none.
  double farthest = 0;
};

/// Thrown by the solver's entry points for input it cannot mesh; the text names the joint(s).
class JointMeshError : public std::runtime_error {
 public:
  explicit JointMeshError(const std::string& what, std::vector<Diagnostic> diagnostics = {})
      : std::runtime_error(what), Diagnostics(std::move(diagnostics)) {}
  std::vector<Diagnostic> Diagnostics;
};

}  // namespace jointmesh
