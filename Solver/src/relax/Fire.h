// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: the FIRE controller (Bitzek et al. 2006). From the power P = F . v and
// the norms of F and v it sets, before each Euler step, how the velocities are mixed toward the
// forces, grows or cuts the time step and restarts (zeroes every velocity) when P <= 0. One
// controller for the whole run, or one per face (perFace).

#include "relax/RelaxState.h"

#include <vector>

namespace jointmesh::detail {

// F . v, F . F and v . v over a chunk's free particles (the chunks are added in order, so the
// totals do not depend on the thread count).
struct PowerSums {
  double fv = 0.0, ff = 0.0, vv = 0.0;
  void Add(const Xyz& f, const Xyz& v) {
    fv += f.x * v.x + f.y * v.y + f.z * v.z;
    ff += f.x * f.x + f.y * f.y + f.z * f.z;
    vv += v.x * v.x + v.y * v.y + v.z * v.z;
  }
};

// The controller's settings, time steps absolute.
struct FireSettings {
  double maxTimeStep = 0.0, minTimeStep = 0.0;
  double alphaStart = 0.1, alphaDecay = 0.99, increase = 1.1, decrease = 0.5;
  int delay = 5;
  bool perFace = false;
};

// One controller's state, and the mixing it set for this step: v <- keep v + toForce F, or
// every velocity zeroed after a restart.
struct FireState {
  double dt = 0.0, alpha = 0.0, keep = 1.0, toForce = 0.0;
  int positiveSteps = 0;
  bool zero = false;
};

// The velocity the Euler step starts from: v mixed toward the force f, or zero after a restart.
inline Xyz MixedVelocity(const FireState& S, const Xyz& v, const Xyz& f) {
  if (S.zero) return {0.0, 0.0, 0.0};
  return {S.keep * v.x + S.toForce * f.x, S.keep * v.y + S.toForce * f.y, S.keep * v.z + S.toForce * f.z};
}

// One controller's step from its total power sums; returns whether it restarted (P <= 0).
bool UpdateFire(const FireSettings& settings, const PowerSums& total, FireState& S);

class FireController {
 public:
  // Starts every controller at time step dt and alpha = alphaStart.
  FireController(const FireSettings& settings, double dt, int faceCount);
  // All controllers, from the chunks' power sums (one per chunk of `layout`, added in chunk
  // order); returns the number of restarts.
  int Update(const std::vector<PowerSums>& power, const FaceLayout& layout);
  // The controller of a face.
  const FireState& Of(int face) const {
    return states_[settings_.perFace ? static_cast<std::size_t>(face) : 0];
  }
  // The time step reported (the first controller's).
  double TimeStep() const { return states_[0].dt; }

 private:
  FireSettings settings_;
  std::vector<FireState> states_;
};

}  // namespace jointmesh::detail
