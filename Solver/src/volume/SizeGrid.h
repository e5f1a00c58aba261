// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SizeGrid.h
/// @brief A graded size field on a box: the joints' spacing at their nodes, growing by the
/// gradation per unit distance, capped at the maximum size.

#include "jointmesh/core/Types.h"
#include "volume/TetGenCall.h"

#include <array>
#include <vector>

namespace jointmesh {

/// Size (target edge length) on a regular grid of at most 64 cells a side over the box.
/// h(cell) = min(hmax, min over seeded cells c' of h(c') + gradation |cell - c'|), computed by
/// two chamfer sweeps over the 26 neighbours (a small overestimate of the Euclidean distance).
class SizeGrid {
 public:
  /// @param seeds #S positions, @param sizes #S their sizes (each cell keeps the smallest)
  SizeGrid(const Box& box, const std::vector<Vec3>& seeds, const std::vector<double>& sizes, double gradation,
           double maximumSize);
  /// The size of the cell holding p (p clamped into the box).
  double At(const Vec3& p) const;

 private:
  int Index(int i, int j, int k) const { return (k * n_[1] + j) * n_[0] + i; }
  void Sweep(int direction);

  Box box_;
  std::array<int, 3> n_{};
  Vec3 cell_;
  double gradation_ = 0.0;
  std::vector<double> h_;
};

/// A background mesh for TetGen: the box's lattice of `cells` cells along its longest side, each
/// cube cut into 6 tetrahedra (Freudenthal), the size at each node `scale` times `size`'s.
TetGenBackground BackgroundLattice(const Box& box, const SizeGrid& size, int cells, double scale);

/// The mean length of the joint mesh's edges at each node (#N), the joints' local spacing.
std::vector<double> NodeSpacing(const std::vector<Vec3>& nodes,
                                const std::vector<std::array<int, 3>>& triangles);

}  // namespace jointmesh
