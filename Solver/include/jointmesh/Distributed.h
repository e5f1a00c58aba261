// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Distributed.h
/// @brief Distributed meshing (issue 15), conforming method: every rank holds the whole network,
/// computes the same geometry and 1D discretisation, and meshes only the joints it owns. The
/// solver knows no MPI: the caller gives the rank, the rank count and two collective operations.

#include <cstddef>
#include <functional>
#include <vector>

namespace jointmesh {

/// The rank this run is and how it talks to the others. ranks == 1 (the default) is the
/// ordinary one-process run; the operations are then never called.
struct RankExchange {
  int rank = 0;
  int ranks = 1;
  /// Collective: every rank's values concatenated in rank order, returned on every rank.
  std::function<std::vector<int>(const std::vector<int>&)> allGather;
  /// Collective: the element-wise sum over ranks (every rank passes the same length).
  std::function<std::vector<double>(const std::vector<double>&)> sumAll;
};

/// The owner rank of every joint: joints weighted by their expected node count (area / (2r)^2),
/// taken heaviest first (ties by index) and given to the rank with the least weight so far (ties
/// to the lowest rank). Deterministic: every rank computes the same owners.
std::vector<int> BalanceJoints(const std::vector<double>& weights, int ranks);

}  // namespace jointmesh
