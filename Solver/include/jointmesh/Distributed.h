// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Distributed.h
/// @brief Distributed meshing (issue 15), conforming method: every rank holds the whole network,
/// computes the same geometry and 1D discretisation, and meshes only the joints it owns. The
/// solver knows no MPI: the caller gives the rank, the rank count and two collective operations.
/// A failure while meshing on some ranks is agreed on (AgreeOnFailure) before the next collective.

#include <cstddef>
#include <functional>
#include <string>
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
  /// Test hook: the interior meshing of the joint with this id throws (on the rank that owns
  /// it), to show that a failure on one rank stops every rank with the same error instead of
  /// leaving them waiting at the next collective. -1 (the default): none.
  int failJointIdForTesting = -1;
};

/// Collective when ex.ranks > 1: every rank passes its failure (empty when it has none) and,
/// when any rank failed, every rank throws the same JointMeshError naming each failing rank and
/// its message ("meshing failed on rank 1: joint 17: ..."); otherwise it returns. With one rank
/// it throws a JointMeshError with `failure` when that is not empty.
void AgreeOnFailure(const RankExchange& ex, const std::string& failure);

/// The owner rank of every joint: joints weighted by their expected node count (area / (2r)^2),
/// taken heaviest first (ties by index) and given to the rank with the least weight so far (ties
/// to the lowest rank). Deterministic: every rank computes the same owners.
std::vector<int> BalanceJoints(const std::vector<double>& weights, int ranks);

}  // namespace jointmesh
