// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: the time integration of one free particle, semi-implicit
// (symplectic) Euler, v += F h / m; x += v h, with the optional velocity quench and step cap.
// The damping terms are forces (ContactLaw, the gather's global damping); FIRE's mixing (Fire.h)
// gives the velocity the step starts from.

#include "relax/RangeLimits.h"
#include "relax/RelaxState.h"

#include <cmath>

namespace jointmesh::detail {

// The constants of one time step h, computed once per chunk rather than per particle (two
// divisions).
struct StepSize {
  double h, hOverMass, cap2;
  bool quench;  // stop a particle whose new velocity points against its force
};

// What the step sizes derive from: the mass, the base time step dt and the velocity cap
// (maxStepDisplacement r / dt, squared; a huge value when off).
struct EulerSettings {
  double mass = 1.0, dt = 0.0, vcap2 = 0.0;
  bool capped = false;  // maxStepDisplacement > 0: the cap scales with the step, (dt / h)^2
  StepSize At(double h, bool quench) const {
    return StepSize{h, h / mass, capped ? vcap2 * (dt * dt) / (h * h) : vcap2, quench};
  }
};

// The Euler step of a particle at x with total force f, from velocity q: the new position and
// velocity (before the range limits).
inline Motion EulerStep(const Xyz& x, const Xyz& f, Xyz q, const StepSize& hs) {
  const double h = hs.h;
  q.x += f.x * hs.hOverMass;
  q.y += f.y * hs.hOverMass;
  q.z += f.z * hs.hOverMass;
  // Velocity quenching (FIRE-style, per particle): a particle moving against its force is
  // stopped, so kinetic energy cannot pile up in crowded spots.
  if (hs.quench && q.x * f.x + q.y * f.y + q.z * f.z < 0.0) {
    q.x = 0.0;
    q.y = 0.0;
    q.z = 0.0;
  }
  const double q2 = q.x * q.x + q.y * q.y + q.z * q.z;
  const double cap2 = hs.cap2;
  if (q2 > cap2) {
    const double s = std::sqrt(cap2 / q2);
    q.x *= s;
    q.y *= s;
    q.z *= s;
  }
  return Motion{x.x + q.x * h, x.y + q.y * h, x.z + q.z * h, q.x, q.y, q.z};
}

}  // namespace jointmesh::detail
