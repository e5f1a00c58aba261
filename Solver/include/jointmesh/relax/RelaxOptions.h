// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file RelaxOptions.h
/// @brief The options of the discrete-element relaxer (relax/RelaxParticles.h, E5-E16), with
/// their defaults and meaning, in groups: run control, contact law, traction, time integration,
/// range limits (E14/E15), plane fit (E16) and speed.

#include <vector>

namespace jointmesh {

/// Defaults shared with MeshOptions: the relaxation step limit, the paper's convergence
/// criterion (max overlap 0.2 r) and the paper's E13 traction factor.
constexpr int kDefaultMaximumNumberOfSteps = 20000;
constexpr double kDefaultConvergenceOverlap = 0.2;
constexpr double kDefaultTractionFactor = 0.02;

/// Time integration. `Damped` (default): semi-implicit Euler with the damping terms of
/// RelaxOptions::Contact, a fixed time step. `Fire` (project addition, Bitzek et al. 2006, FIRE):
/// the same Euler step, but before it the velocities are mixed toward the force direction,
/// v <- (1 - alpha) v + alpha |v| F / |F| (norms over all free particles), the time step grows
/// by Fire::increase (up to Fire::maxTimeStep) and alpha decays by Fire::alphaDecay while the
/// global power P = F . v stays positive for more than Fire::delay steps; when P <= 0 every
/// velocity is zeroed, the time step is multiplied by Fire::decrease and alpha restarts at
/// Fire::alphaStart. It keeps the collective (long-wave) motion that spreads a crowded cloud,
/// which per-particle damping or quenching kills. The global sums are taken per fixed chunk and
/// the chunks added in order, so the result stays bitwise independent of the thread count.
/// MeshNetwork's paper path uses it (docs/RELAXATION.md); Integration::quenchVelocity is ignored
/// with it.
enum class Integrator { Damped, Fire };

struct RelaxOptions {
  /// When the run stops, how often it is checked, on how many threads.
  struct Run {
    /// Step limit; reaching it unconverged is reported (RelaxReport::converged = false).
    int maxSteps = kDefaultMaximumNumberOfSteps;
    /// Convergence: the largest overlap max(delta) / r below this (the paper's 0.2).
    double convergenceOverlap = kDefaultConvergenceOverlap;
    /// Steps between convergence checks and progress calls (the paper's 10).
    int checkInterval = 10;
    /// OpenMP threads; 0 = all cores, but at most one per 8192 particles (small runs are faster
    /// on one thread). The result is identical for every value.
    int threads = 0;
  };

  /// The particles and their contact law (E6-E8), and the global damping.
  struct Contact {
    /// Particle mass m (all particles equal).
    double mass = 1.0;
    /// Cundall linear normal spring stiffness k_n (E6).
    double normalStiffness = 1.0;
    /// Normal viscous contact damping c_n (E7), in units of sqrt(m k_n). Critical damping of one
    /// two-particle contact is sqrt(2) (reduced mass m/2); the default is 0.57 of it. With six
    /// contacts the explicit damping term is near its stability edge (6 c_n dt ~ 2): this keeps
    /// the start lively enough for particles to cross the walls of crossing faces
    /// (docs/RELAXATION.md).
    double normalDamping = 0.8;
    /// Global velocity damping c_g (force -c_g m v), in units of sqrt(k_n / m): it damps the
    /// collective (long-wave) motions that contact damping cannot reach. 0 disables it.
    double globalDamping = 0.05;
    /// A radius per face (issue 12, the size field of the Paper method): #faces entries, each
    /// finite and > 0, or empty (default) = every particle of radius Particles::radius. With it a
    /// contact is at 2 min(r_i, r_j) (r_i + r_j for equal radii; particles of different sizes
    /// touch at the finer one's spacing), the overlap of a pair counts relative to min(r_i, r_j)
    /// (the convergence criterion, RelaxReport's overlaps and the sleeping faces' test), E13's k_g, E14 and
    /// E15 use the face's own radius, and the neighbour list's cells and skin the largest radius
    /// (docs/METHOD.md, "Size field"). Particles::radius is then ignored. Contact::mass stays one mass for
    /// every particle.
    std::vector<double> faceRadius;
  };

  /// E9-E13: the traction toward the face centroid.
  struct Traction {
    /// E13: k_g = factor * k_n * r / D_max (the paper's 0.02).
    double factor = kDefaultTractionFactor;
    /// D_max of E13; 0 = the largest face diameter.
    double maxDiameter = 0.0;
    /// Final phase with the traction relaxed (project addition, 0 = off): when the max overlap
    /// has not fallen by 1% over this many steps, k_g is multiplied by `reliefMultiplier`, at
    /// most down to `minimumFactor` k_n r / D_max (then the watch starts again). E13 sizes k_g
    /// for the particle at a face's edge, but the pull of every particle between the centre and
    /// the edge adds up: the centre of a face of diameter D is squeezed by about
    /// factor D^2 / (24 D_max) r on top of the packing, which on the largest faces holds
    /// lattice defects (a row with one particle too many) above the criterion for good
    /// (docs/METHOD.md, "Traction relief"). Only the faces still awake feel the change.
    int reliefSteps = 0;
    double reliefMultiplier = 0.5;
    double minimumFactor = 0.005;
  };

  /// The FIRE controller (Integrator::Fire).
  struct Fire {
    /// Largest time step, in units of sqrt(m / k_n) (Integration::timeStep is the starting one).
    double maxTimeStep = 0.8;
    /// Smallest time step after repeated P <= 0 restarts, in units of sqrt(m / k_n).
    double minTimeStep = 0.02;
    double alphaStart = 0.1;   ///< mixing factor alpha after a restart
    double alphaDecay = 0.99;  ///< alpha multiplier per step of positive power
    double increase = 1.1;     ///< time-step multiplier per step of positive power
    double decrease = 0.5;     ///< time-step multiplier at a restart (P <= 0)
    int delay = 5;             ///< steps of positive power before dt grows again
    /// One controller (power, time step, alpha, restarts) per face instead of one for the whole
    /// run. The faces are nearly independent systems: with one global controller a P <= 0
    /// anywhere stops every face. Measured on split dfn128: no faster (docs/RELAXATION.md).
    bool perFace = false;
  };

  /// Time integration: the integrator, its time step and its per-particle additions.
  struct Integration {
    /// Damped or Fire (see Integrator).
    Integrator kind = Integrator::Damped;
    /// Time step in units of sqrt(m / k_n). The one-contact stability limit is 2 sqrt(m / k_n);
    /// a particle with six contacts has an effective stiffness of about 3 k_n, so the limit there
    /// is about 1.15 sqrt(m / k_n); the default keeps a safety factor of about 3 on that and 5 on
    /// the one-contact limit.
    double timeStep = 0.4;
    /// Largest displacement of a particle in one step, in r (velocity cap, project addition):
    /// the seeded state can hold nearly coincident particles of crossing faces, whose full spring
    /// force would throw them far. Measured on dfn128: a cap of 0.1 r keeps the start
    /// quasi-static but then the max overlap plateaus near 0.25 r (crowded cells between crossing
    /// faces never empty), so the default is 0 = no cap.
    double maxStepDisplacement = 0.0;
    /// Per-particle velocity quenching (project addition, FIRE-style): after the velocity
    /// update, a particle whose new velocity points against its total force (F . v < 0) is
    /// stopped. It removes the energy of local oscillations (hot spots at the damping stability
    /// edge) and of particles thrown out at the start. Off by default; MeshNetwork turns it on
    /// (split faces).
    bool quenchVelocity = false;
    /// The FIRE controller's settings (kind = Fire only).
    Fire fire;
  };

  /// E14/E15: how far a particle may move from its initial position x_0.
  struct Limits {
    /// E14: largest offset along the initial face normal, in r (the paper's 2).
    double normalOffset = 2.0;
    /// E15: largest in-plane offset from the initial position, in r (the paper's 10).
    double inPlaneOffset = 10.0;
    /// At the E15 limit, remove the outward (radial) part of the clamped particle's velocity, so
    /// it slides along the limit instead of pushing against it every step. Off by default (the
    /// whole-joint dfn128 run is then denser, 1.997 r against 2.004 r); MeshNetwork turns it on
    /// for the split faces of paper mode, which do not converge without it (docs/RELAXATION.md).
    bool slideAtInPlaneLimit = false;
  };

  /// E16: the least-squares plane each face's particles are projected onto.
  struct Plane {
    /// E16 per joint instead of per face (project addition; empty = the paper's one plane per
    /// face): faces with the same `group[f]` share one least-squares plane, E14 check and turn
    /// bound. The halves of a split joint are one plane; with a plane each they settle at
    /// different offsets along the normal and slide over each other. Faces of a group must start
    /// coplanar (#faces entries).
    std::vector<int> group;
    /// E16 with a bound on the turn (project addition, degrees, 0 = off): a face's fitted normal
    /// is kept within this angle of its initial normal n_0 (rotated back onto the cone). The
    /// paper reports turns below 4 degrees; small split faces (a few particles between crossing
    /// faces) otherwise tumble by tens of degrees.
    double maxNormalTurn = 0.0;
    /// E14 after E16 (project addition, off by default): the plane projection moves a particle
    /// along the face's current normal, which has turned from n_0, so a particle clamped at the
    /// E14 limit can end up beyond it (2.06 r measured on split dfn128). When on, a fitted plane
    /// that would put some particle of its face beyond the limit is shifted back along n_0 (or,
    /// if its tilt alone spans more than the 2 x 2r slab over the face, laid flat at n_0) before
    /// the projection, so E14 holds for every returned particle. (Moving the offending particles
    /// back within the plane instead needs in-plane moves of excess / sin(turn), tens of r, and
    /// was measured to blow faces apart in long runs.)
    bool keepWithinNormalLimit = false;
  };

  /// Speed-ups: the skin changes only the speed; sleeping faces trade a slightly different
  /// trajectory (balanced groups stop moving) for far fewer particle-steps.
  struct Speed {
    /// Verlet skin of the neighbour list, in r: pairs closer than (2 + skin) r are listed from a
    /// cell grid (cells >= (2 + skin) r, 27 neighbours, counting sort), and the list is rebuilt
    /// when some particle has moved more than skin r / 2 since the last build. Only speed depends
    /// on it (dfn128: 0.5 -> 62 builds in 110 steps, 1.5 -> 24; the list build then costs about
    /// as much as the steps).
    double skin = 1.5;
    /// Sleeping faces (project addition, off by default; the "sleeping bodies" of physics
    /// engines): once the max overlap is below twice the criterion, at every check a plane group
    /// (a face, or the faces of one Plane::group) sleeps unless one of its faces holds a contact
    /// above the criterion or touches a particle of a face that does. A sleeping group does not
    /// move (its particles act as fixed, velocities zero) until that changes. The last part of a
    /// run is a few hot spots in an otherwise balanced network, so the steps then cost a fraction
    /// of a full step. The convergence check stays exact: contacts between two sleeping particles
    /// have not changed since they were measured, all others are measured every step.
    bool sleepingFaces = false;
  };

  Run run;
  Contact contact;
  Traction traction;
  Integration integrator;
  Limits limits;
  Plane plane;
  Speed speed;
};

/// Switches `o` to the FIRE integrator with the settings measured best on split dfn128 (no
/// contact or global damping, time step up to 0.6, alpha 0.2; docs/RELAXATION.md).
void UseMeasuredFire(RelaxOptions& o);

}  // namespace jointmesh
