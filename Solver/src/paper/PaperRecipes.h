// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file PaperRecipes.h
/// @brief The seeding and relaxation settings of the Paper method, project defaults and the
/// paper's faithful ones.

#include "jointmesh/relax/RelaxOptions.h"
#include "paper/Seeding.h"

#include <cstdint>

namespace jointmesh {

/// The seeding options of MeshNetwork's Paper method: the paper's E2-E4 counts and r_min, with
/// the project's gentler start (docs/RELAXATION.md, "Paper method defaults"): interior from a
/// jittered hexagonal lattice, the two halves' rows on a split chord moved 1 r into their own
/// faces, and interior particles kept 1.8 r from other faces' boundary particles. SeedOptions{}
/// (radius and seed set) is the paper's random placement.
SeedOptions PaperMethodSeedOptions(double radius, std::uint32_t seed, int threads);

/// The options of MeshNetwork's Paper method with MeshOptions::faithfulPaper: the paper's random
/// placement and the damped integrator with sliding at E15 and velocity quenching.
SeedOptions FaithfulPaperSeedOptions(double radius, std::uint32_t seed, int threads);
RelaxOptions FaithfulPaperRelaxOptions();

/// The relaxation options of MeshNetwork's Paper method: E5-E16 with the paper's k_g, limits
/// and convergence rule, integrated by FIRE (no contact or global damping, dt up to 0.6, alpha 0.2),
/// sliding at the E15 limit, E14 restored after the plane projection, face normals kept
/// within 3 degrees of their initial direction, sleeping faces and a 1.5 r skin
/// (docs/RELAXATION.md), and a final phase with the traction halved when the max overlap has
/// stalled for 500 steps (Traction::reliefSteps, docs/METHOD.md). MeshNetwork adds one E16 plane per joint
/// (planeGroup). RelaxOptions{} is the plain damped integrator (what the conforming method uses).
RelaxOptions PaperMethodRelaxOptions();

}  // namespace jointmesh
