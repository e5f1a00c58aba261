// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper/PaperRecipes.h"

namespace jointmesh {

SeedOptions FaithfulPaperSeedOptions(double radius, std::uint32_t seed, int threads) {
  SeedOptions o;
  o.radius = radius;
  o.seed = seed;
  o.threads = threads;
  return o;
}

SeedOptions PaperMethodSeedOptions(double radius, std::uint32_t seed, int threads) {
  SeedOptions o = FaithfulPaperSeedOptions(radius, seed, threads);
  // A start near the crystalline minimum, without the two rows of a split chord on top of each
  // other: the random start quenches into a disordered packing whose force chains keep the max
  // overlap near 0.2 r for thousands of steps (docs/RELAXATION.md).
  o.interior = SeedOptions::Interior::JitteredHexagonal;
  o.sharedEdgeOffset = 1.0;
  // The whole face that a split chord crosses starts with its particles 1.8 r (3D) from the
  // chord's rows, so they do not sit on the line between the two rows (a saddle they leave
  // slowly) and the gap is nearly open from the start. With one plane per joint (the faces of a
  // joint can no longer dodge along the normal) dfn128 needs a median of 280 steps over 16
  // seeds (170-1020) against 410 (200-1300, 14 seeds) with 1.4 r (docs/RELAXATION.md).
  o.crossFaceDistance = 1.8;
  return o;
}

RelaxOptions PaperMethodRelaxOptions() {
  RelaxOptions o;
  // FIRE keeps the collective motion that spreads the crowded faces, which damping or
  // per-particle quenching kill; dt up to 0.6 and alpha 0.2 measured best on dfn128 (median
  // steps over six seeds 175 against 370 with Bitzek's alpha 0.1 on one lattice realisation,
  // 275 against 305 on another). Contact and global damping off: FIRE's mixing and restarts
  // take the energy out.
  UseMeasuredFire(o);
  // Split faces: boundary particles that reach E15 slide along it; E14 holds after the plane
  // projection; small faces squeezed between crossing faces do not tumble (< 4 degrees).
  o.limits.slideAtInPlaneLimit = true;
  o.plane.keepWithinNormalLimit = true;
  o.plane.maxNormalTurn = 3.0;
  // Verlet skin 1.5 r: with sleeping faces the steps got cheap and the list builds dominated;
  // dfn128 (seeds 1 and 10, 180 and 240 steps): 49-51 builds and 0.97-1.08 s of relaxation
  // with 1 r, 32-33 builds and 0.64-0.65 s with 1.5 r, 24-26 builds and 0.59-0.64 s with 2 r.
  o.speed.skin = 1.5;
  // The last part of a run is a few hot spots where faces meet: the balanced faces around them
  // sleep. dfn128 over 16 seeds: a median of 121 full-step equivalents (100-162) against 280
  // steps (170-1020) awake (docs/RELAXATION.md).
  o.speed.sleepingFaces = true;
  // E13's k_g sizes the pull on a face's edge particle, but the pull of every particle between
  // the centre and the edge adds up, so the squeeze grows with the face's width: with thousands
  // of faces some crossing or lattice defect on a wide face is held above the criterion
  // (hexagons:1800 stalled at 0.224 r). A final phase halves k_g once the max overlap has not
  // improved by 1% in 500 steps (dfn128's seeds 1, 3, 8, 10, 12, up to 580 steps, converge
  // without it; hexagons:1800 converges 30 steps after the relief at step 960; docs/METHOD.md).
  o.traction.reliefSteps = 500;
  return o;
}

RelaxOptions FaithfulPaperRelaxOptions() {
  RelaxOptions o;
  // The split chords' coincident rows throw particles to their E15 limit, and the crowded spots
  // oscillate at the damping's stability edge: without these two the run never converges.
  o.limits.slideAtInPlaneLimit = true;
  o.integrator.quenchVelocity = true;
  return o;
}

}  // namespace jointmesh
