// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace jointmesh {
namespace detail {

/// Where each phase of a run ends on MeshNetwork's progress scale [0, 1] (the fractions passed
/// to its ProgressCallback; never decreasing over a run). Shared by the entry (the geometry) and
/// both methods; the Paper method's relaxation and triangulation shares are in PaperProgress.h
/// (its relaxation starts at PaperProgress::kRelaxStart, after these).
struct ProgressShares {
  /// PrepareNetwork: validation, clipping, the pairwise intersections.
  static constexpr double kGeometryEnd = 0.05;
  /// Paper: the splitting into faces, then the seeding.
  static constexpr double kPaperSplitEnd = 0.06;
  static constexpr double kPaperSeedEnd = 0.07;
  /// Conforming: the joint graphs, then the 1D discretisation of edges and intersections.
  static constexpr double kGraphsEnd = 0.07;
  static constexpr double kDiscretizationEnd = 0.10;
  /// Conforming: every joint's interior (seeding, relaxation, triangulation, smoothing), weighted
  /// by the joint's area in r^2 (about its node count), then the shared-piece split passes.
  static constexpr double kInteriorsEnd = 0.85;
  static constexpr double kSplitPassesEnd = 0.92;
  /// The assembly of the joints' meshes into one ends the run at 1.
};

}  // namespace detail
}  // namespace jointmesh
