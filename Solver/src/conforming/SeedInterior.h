// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SeedInterior.h
/// @brief Interior particles of one joint: how many (E3 or hexagonal count), then where (a
/// hexagonal lattice at the count's density, the rest at random; docs/CONFORMING.md step 3).

#include "conforming/ConstraintGrid.h"
#include "conforming/JointContext.h"
#include "conforming/SizeField.h"
#include "geometry/Grid2.h"

#include <cstddef>
#include <vector>

namespace jointmesh {

/// A joint's nodes while it is seeded: its 1D nodes [0, n1) then the interior particles, each
/// with its local size and whether the relaxation holds it fixed, in a point grid of cells r.
struct Seeds {
  /// The joint's 1D nodes (their DiscretizeGraphs sizes, pinned) in a grid over `box`.
  Seeds(const JointContext& ctx, const Box2& box);
  void Add(const Vec2& q, double size, char pin) {
    grid.Add(q, q, static_cast<int>(pts.size()));
    pts.push_back(q);
    sizes.push_back(size);
    pinned.push_back(pin);
  }
  Box2 box;
  std::vector<Vec2> pts;
  std::vector<double> sizes;
  std::vector<char> pinned;
  Grid2 grid;
};

/// Per 1D node of the joint: 1 when it is on the joint's boundary.
std::vector<char> BoundaryNodes(const JointNodes1D& jn);

/// Interior particles for a joint of area `area` with `nBoundary` boundary and `nInner` inner
/// 1D nodes (boundary nodes carry half a cell inside, the others a whole one): E3
/// ceil(S / (pi r^2) + n_b / 2) - n_b - n_i, or hexagonal round(S / (2 sqrt(3) r^2) - n_b / 2 - n_i);
/// 0 when negative.
std::size_t InteriorCountOf(InteriorCount rule, double area, double r, std::size_t nBoundary,
                            std::size_t nInner);

/// The joint's count (ConformingOptions::count), plus the extra for graded sizes.
std::size_t RequestedCount(const JointContext& ctx, const SizeField& size, const Box2& box,
                           std::size_t nBoundary);

/// Seeds out.requested interior particles (less the corner nodes already in `seeds`): with the
/// size field active and graded 1D nodes, first rows parallel to every graded intersection line
/// (blocks of two rows at one spacing, each block 1.5 times the one before, from the line's
/// spacing up to the joint's; pinned; docs/CONFORMING.md), then on
/// the lattice (ConformingSeeding::Lattice), then uniform points in the joint's box from the
/// joint's own generator (seed, joint index), each kept inside the joint, 0.65 (h_q + h_j) from
/// every node j so far and the clearance from the constraint pieces; after 2000 misses the
/// factor drops by 0.9, never below 0.25 (0.5 r). Fills out.requested (net of corner nodes),
/// out.onLattice, out.seeded and a diagnostic when fewer were placed.
void SeedInterior(const JointContext& ctx, const ConstraintGrid& edges, const SizeField& size,
                  std::size_t nBoundary, Seeds& seeds, JointMesh& out);

}  // namespace jointmesh
