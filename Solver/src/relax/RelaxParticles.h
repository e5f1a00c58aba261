// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file RelaxParticles.h
/// @brief The discrete-element relaxer of the balanced-particle method (paper §2.3,
/// METHOD.md §4, E5-E16), OpenMP, gather style, bitwise independent of the thread count.
///
/// Model (docs/RELAXATION.md gives the reasoning and the measurements behind the defaults):
/// every particle is a disk of radius r and mass m; all particles of all faces interact (the
/// cross-face contacts open the paper's gap where faces meet). The force on particle i is
///   sum_j [ -k_n delta n + c_n ((v_j - v_i) . n) n ]          (E6-E8, contacts delta > 0)
///   + k_g (x_c - x_i)                                          (E9-E13, x_c the face centroid)
///   - c_g m v_i                                                (global damping, project addition)
/// with delta = 2r - |x_j - x_i| and n the unit vector from i to j. Time integration is
/// semi-implicit (symplectic) Euler. After each step: E14/E15 range limits from the initial
/// position x_0 and initial face normal n_0 (normal offset <= 2r, in-plane offset <= 10r, by
/// clamping), then E16: every face's particles are projected onto the face's least-squares plane
/// (mean point, smallest-eigenvalue direction of the covariance), and their velocity loses its
/// normal component. Lengths are absolute (the faces' unit); m, k_n, c_n, c_g and dt are
/// non-dimensional (time in units of sqrt(m / k_n)).

#include "core/Particles.h"
#include "jointmesh/geometry/PlanarPolygon.h"
#include "jointmesh/relax/RelaxOptions.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace jointmesh {

struct RelaxReport {
  int steps = 0;                   ///< steps performed
  bool converged = false;          ///< max overlap < convergenceOverlap r at a check
  bool aborted = false;            ///< the progress callback returned false
  bool stepLimitReached = false;   ///< maxSteps performed without convergence
  double maxOverlap = 0.0;         ///< max(delta) / r of the returned state (exact)
  double initialMaxOverlap = 0.0;  ///< max(delta) / r of the input state
  double maxNormalTurn = 0.0;      ///< largest angle (degrees) between a face's fitted and initial normal
  double tractionStiffness = 0.0;  ///< the k_g of E13 at the start
  double finalTractionStiffness = 0.0;  ///< the k_g at the end (lower after a traction relief)
  int tractionReliefs = 0;              ///< times Traction::reliefSteps lowered k_g
  int firstReliefStep = -1;             ///< the step of the first relief (-1: none)
  int neighbourBuilds = 0;              ///< neighbour-list (cell grid) builds
  double neighbourBuildSeconds = 0.0;   ///< wall time of those builds
  std::size_t normalClamps = 0;         ///< times E14 clamped a particle
  std::size_t inPlaneClamps = 0;        ///< times E15 clamped a particle
  std::size_t planeCorrections = 0;     ///< face planes moved back inside E14 (keepPlaneWithinNormalLimit)
  int fireRestarts = 0;                 ///< FIRE: steps with P <= 0 (velocities zeroed)
  /// Particle-steps actually integrated (sleeping particles not counted): steps x particles
  /// without sleepingFaces.
  double awakeParticleSteps = 0.0;
  double finalTimeStep = 0.0;  ///< the time step of the last step, in units of sqrt(m / k_n)
  /// On several ranks (RelaxHalo, this rank's figures): the halo particles sent after the steps
  /// (summed over the steps), and the bytes sent to the other ranks (halo and list builds).
  double haloParticleSteps = 0.0;
  double bytesSent = 0.0;
};

namespace detail {
struct RelaxExchange;
}

/// Relaxes `particles` (#P entries, any order; particle i lives on faces[particles.face[i]] and
/// its input position is its x_0) in place. Particles with fixed = 1 never move. `progress`, when
/// set, is called every checkInterval steps with (steps / maxSteps, current max overlap / r);
/// returning false stops the run within that check interval (report.aborted). Throws
/// std::invalid_argument for a radius <= 0 or a face index out of range.
///
/// With `exchange` (several ranks, RelaxHalo.h; every rank passes the same particles and
/// options): this rank relaxes the faces it owns, the others' particles are read-only and
/// exchanged, and its owned particles come out as the one-rank run's, bit for bit (the others
/// are left stale). The report is the whole run's on every rank, but for the halo figures.
RelaxReport RelaxParticles(const std::vector<PlanarPolygon>& faces, Particles& particles,
                           const RelaxOptions& options,
                           const std::function<bool(double fraction, double maxOverlap)>& progress = {},
                           const detail::RelaxExchange* exchange = nullptr);

}  // namespace jointmesh
