// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: where two particles of different radii touch (the Paper method's
// size field, a radius per face). docs/METHOD.md, "Size field: a radius per face".

#include <algorithm>

namespace jointmesh::detail {

// The contact distance of particles of radii ri and rj: 2 min(r_i, r_j). Equal radii (every
// pair on one joint, and every pair of a uniform run) touch at r_i + r_j as in E6; particles of
// two joints of different sizes touch at the finer joint's spacing. At r_i + r_j a particle of
// a large joint reaches r_large into a crossing small joint, whose particles then have nowhere
// to go (E15 allows them 10 r_small) and are crushed against it: the 1,000-joint power-law
// network stalled at 0.287 that way, on small joints crossed by joints 25-40 times coarser.
inline double ContactDistance(double ri, double rj) { return 2.0 * std::min(ri, rj); }

}  // namespace jointmesh::detail
