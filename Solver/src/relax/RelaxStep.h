// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: the two parallel passes of one step, built from the units (contact
// law, integrator, range limits, FIRE, plane fit). Pass 1 gathers every particle's forces (and,
// damped, integrates it); pass 2 runs plane group by plane group: FIRE's Euler step, the plane
// fit, E14 for the plane, the projection.

#include "relax/ContactLaw.h"
#include "relax/Fire.h"
#include "relax/Integrator.h"
#include "relax/NeighbourList.h"
#include "relax/PlaneFit.h"
#include "relax/RangeLimits.h"
#include "relax/RelaxState.h"

#include <cstddef>
#include <vector>

namespace jointmesh::detail {

// The constants of every step, derived once from the options.
struct StepParams {
  ContactLaw contact;
  double kg = 0.0;  // E13 traction stiffness
  double cg = 0.0;  // global damping, absolute (c_g m)
  EulerSettings euler;
  bool quench = false;  // damped integrator only
  RangeLimits limits;
  TurnBound turn;
  bool fire = false;
  bool keepPlaneWithinNormalLimit = false;
  int threads = 1;
};

// A face's E14/E15 limits: the run's, scaled by r_f / r_ref with a radius per face.
inline RangeLimits FaceLimits(const StepParams& P, const StateView& s, const FaceState& F) {
  if (s.rad == nullptr) return P.limits;
  return RangeLimits{P.limits.normal * F.scale, P.limits.inPlane * F.scale, P.limits.slide};
}

// What the passes hand on: per chunk its plane sums, FIRE power and largest overlap, per group
// its largest displacement since the last list build (kept while it sleeps), FIRE's forces, one
// contact scratch per thread.
struct StepBuffers {
  std::vector<PlaneSums> sums;
  std::vector<PowerSums> power;    // FIRE only
  std::vector<double> fx, fy, fz;  // FIRE only
  std::vector<double> chunkMax;
  std::vector<double> groupDisp2;
  std::vector<ContactScratch> contacts;
  StepBuffers(const StepParams& P, const FaceLayout& layout, std::size_t n);
};

// Benchmark instrumentation, off unless a benchmark turns it on (one relaxation at a time: the
// figures are global). Per pass (0 gather, 1 group): the regions' wall time times their thread
// count, and the time the threads spent inside work units (omp_get_wtime around each); the
// difference is what the threads lost at the fork, at the barrier ending the region (waiting for
// the slowest) and to the scheduler.
struct PassTiming {
  bool enabled = false;
  double regionThreadSeconds[2] = {0.0, 0.0};
  double busySeconds[2] = {0.0, 0.0};
  long long regions[2] = {0, 0};
};
PassTiming& RelaxPassTiming();

struct GatherResult {
  double maxDelta = 0.0;  // the state's largest overlap (sleeping chunks: when they fell asleep)
  ClampCounts clamps;
};

// Pass 1 (gather, chunks in parallel): forces on each awake particle from its own list and the
// largest overlap. Damped: integration, E14/E15 and the chunk's plane-fit sums in the same pass.
// FIRE: the forces and the chunk's power sums are kept for pass 2.
GatherResult GatherPass(const StepParams& P, const FaceLayout& layout, const NeighbourList& list,
                        const std::vector<char>& awake, RelaxState& st, StepBuffers& buf);

struct GroupResult {
  double maxDisp2 = 0.0;  // largest squared displacement since the last list build
  ClampCounts clamps;
  std::size_t planeCorrections = 0;
  double awakeParticles = 0.0;
};

// Pass 2 (plane groups in parallel, sleeping ones skipped): FIRE's mixing and Euler step, the
// group's least-squares plane (E16), E14 for the plane (keepPlaneWithinNormalLimit), the
// projection. Each needs only the group's own particles and plane (the FIRE mixing only the
// controller), so a face's particles stay in cache from the update through the projection.
GroupResult GroupPass(const StepParams& P, const std::vector<char>& awake, const FireController& fire,
                      RelaxState& st, FaceLayout& layout, StepBuffers& buf);

}  // namespace jointmesh::detail
