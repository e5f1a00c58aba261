// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Seeding.h
/// @brief Initial particle placement on the faces (paper §2.2, METHOD.md §2-§3, E2-E4).

#include "core/Particles.h"
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/geometry/PlanarPolygon.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace jointmesh {

/// E2: number of boundary particles of a face, `ceil(L / (2 r))`, `L` the perimeter.
std::size_t BoundaryParticleCount(const PlanarPolygon& face, double r);

/// E3: number of particles of a face, boundary ones included, `ceil(S / (pi r^2) + n_edge / 2)`,
/// `S` the area and `n_edge` from E2 (the 4 x 4 joint at r = 0.1 gets 550).
std::size_t ParticleCount(const PlanarPolygon& face, double r);

struct SeedOptions {
  /// Particle radius `r` (> 0), in the faces' length unit.
  double radius = 0.0;
  /// A radius per face (issue 12; #faces entries, each > 0), or empty (default) = `radius` for
  /// every face. Every rule in r below (E2-E4, the offsets and distances) then uses the face's
  /// own radius; the cross-face distance of face f is crossFaceDistance r_f. Particles::radius is
  /// then the largest one.
  std::vector<double> faceRadius;
  /// Fixes every random choice; each face uses its own generator derived from (seed, face index),
  /// so the result does not depend on the number of threads.
  std::uint32_t seed = 1;
  /// E4: interior particles start at least `minDistanceFactor * r` apart from the particles
  /// already placed on the same face (the paper's r_min = 1.3 r).
  double minDistanceFactor = 1.3;
  /// Tries for one interior particle at the current r_min before the fallback lowers r_min.
  int maxTriesPerParticle = 1000;
  /// Fallback: r_min is multiplied by this factor (in (0, 1)) after `maxTriesPerParticle`
  /// consecutive rejections, and the tries start again.
  double fallbackFactor = 0.9;
  /// Fallback floor, relative to r: below it the face's remaining particles are not placed, and a
  /// warning names the face (the paper warns that too large an r_min never finishes; this bounds
  /// the work, so seeding never hangs).
  double minDistanceFloor = 0.5;
  /// OpenMP threads over faces; 0 = all cores. The result does not depend on it.
  int threads = 0;

  /// How the interior particles are placed (the E3 count and E4's r_min hold for both).
  enum class Interior {
    /// The paper's random placement (default): uniform points in the cube of side D around the
    /// centroid, projected, kept when inside and r_min clear.
    PaperRandom,
    /// Project addition: a hexagonal lattice with a random orientation and offset (from the
    /// seed), every point jittered by up to `latticeJitter` r, its spacing chosen so that the
    /// r_min-clear points inside the face just exceed the count; the surplus is dropped at random
    /// and any shortfall is filled by the paper's random placement. The relaxation then starts
    /// near the crystalline minimum instead of a random jammed state (docs/RELAXATION.md).
    JitteredHexagonal,
  };
  Interior interior = Interior::PaperRandom;
  /// JitteredHexagonal: largest random offset of a lattice point, in r.
  double latticeJitter = 0.1;
  /// Project addition, 0 = off (the paper): boundary particles on an edge that an edge of another
  /// coplanar face overlaps (the two halves of a split joint share their chord) are moved this
  /// far (in r) into their own face, so the two rows do not start on top of each other.
  double sharedEdgeOffset = 0.0;
  /// Project addition, 0 = off (the paper): interior particles also keep this distance (in r)
  /// from the boundary particles of every other face (the split chords that lie on a face where
  /// another joint meets it), so the paper's gap between faces is partly open from the start.
  double crossFaceDistance = 0.0;
};

struct SeedReport {
  std::size_t requested = 0;  ///< sum of E3 counts over the faces
  std::size_t placed = 0;     ///< particles placed (== requested unless a face hit the floor)
  std::size_t boundary = 0;   ///< of which on the face boundaries (E2)
  std::size_t tries = 0;      ///< random points drawn for interior particles
  std::size_t fallbacks = 0;  ///< number of r_min reductions, over all faces
  /// Smallest r_min used on any face, relative to r (== minDistanceFactor without fallback).
  double minDistanceUsed = 0.0;
  std::vector<Diagnostic> warnings;  ///< one per face that used the fallback or missed particles
};

/// Places the particles of every face. Per face `f`: `BoundaryParticleCount` particles evenly by
/// arc length along the boundary from vertex 0 (flag `boundary`), then the remaining
/// `ParticleCount - BoundaryParticleCount` interior ones: a point uniform in the cube of side `D`
/// (the face diameter) centred on the face centroid, projected onto the face plane, kept if it is
/// inside the face and at least r_min from every particle of the face placed so far (a 2D cell
/// grid answers the distance check). Bounded tries and the r_min fallback of `SeedOptions`.
/// The project additions of SeedOptions (lattice interior, shared-edge offset, cross-face
/// distance) are off by default.
/// Output: particles ordered face by face (#P entries), `face` = index into `faces`,
/// `fixed` = 0, `radius` = options.radius (the largest face radius with faceRadius). Throws
/// std::invalid_argument for radius <= 0 or a faceRadius of the wrong size or with a radius <= 0.
Particles SeedParticles(const std::vector<PlanarPolygon>& faces, const SeedOptions& options,
                        SeedReport& report);

}  // namespace jointmesh
