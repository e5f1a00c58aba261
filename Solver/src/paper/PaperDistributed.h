// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the Paper method: its run on several ranks (issue 15). Every rank splits and seeds
// every face alike (seeding is per face), the joints go to ranks by a spatial partition
// (PartitionJointsSpatially, weighted by their particles), the relaxation exchanges a halo
// (RelaxHalo.h), and every rank triangulates and outputs its own faces: its nodes keep their
// one-rank index as global id, its triangles the one-rank triangle index.

#include "core/Particles.h"
#include "jointmesh/Distributed.h"
#include "jointmesh/MeshResult.h"
#include "jointmesh/paper/SplitPaper.h"
#include "relax/RelaxHalo.h"

#include <array>
#include <cstdint>
#include <vector>

namespace jointmesh::detail {

// The owner rank of every joint by a spatial partition (few joints next to a rank border, so a
// small halo): recursive bisection of the joints' points (their centroids) across the longest
// side of their bounding box, at the weight share of the ranks on each side (ties by index).
// Deterministic: every rank computes the same owners.
std::vector<int> PartitionJointsSpatially(const std::vector<std::array<double, 3>>& points,
                                          const std::vector<double>& weights, int ranks);

// Whether the run is distributed: several ranks and the collectives to use.
bool PaperDistributed(const RankExchange& ex);

// The owner rank of every prepared joint, and the relaxer's exchange (faceOwner from it).
struct PaperOwnership {
  std::vector<int> jointOwner;
  RelaxExchange relax;
};
PaperOwnership OwnPaperJoints(const RankExchange& ex, const NetworkGeometry& geometry,
                              const SplitResult& split, const Particles& particles);

// The particles of this rank's faces, in their order; `globalIndex` gets their index in `all`.
Particles OwnedParticles(const Particles& all, const RelaxExchange& relax,
                         std::vector<std::int64_t>& globalIndex);

// Collective: global ids of this rank's triangles (one-rank order: faces in order, each face's
// triangles as TriangulateFaces sorts them), the node owners and the whole network's counts.
void NumberPaperPiece(const RankExchange& ex, const RelaxExchange& relax, std::size_t allParticles,
                      MeshResult& result);

}  // namespace jointmesh::detail
