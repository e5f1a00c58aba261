// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>

namespace jointmesh {
namespace detail {

/// The Paper method's progress fraction in [0, 1], never decreasing. Each phase has a share:
/// the geometry and splitting, then the seeding, are done before the relaxation's first check
/// (kRelaxStart), the relaxation takes kRelaxShare, the triangulation the rest. The relaxation's
/// part is the larger of steps / maxSteps and the max overlap's approach to the criterion in log
/// space, log(o0 / o) / log(o0 / criterion), from the first reported max overlap o0 (a run that
/// converges after 200 of 20,000 steps moves steadily instead of jumping from 1% to done).
/// Observation only: it reads what the relaxation reports and changes nothing.
class PaperProgress {
 public:
  static constexpr double kRelaxStart = 0.08;  ///< geometry, splitting and seeding
  static constexpr double kRelaxShare = 0.82;  ///< the relaxation; the triangulation is the rest

  explicit PaperProgress(double convergenceOverlap) : criterion_(convergenceOverlap) {}

  /// At a relaxation check: `stepFraction` = steps / maxSteps, `overlap` = max overlap / r.
  double AtCheck(double stepFraction, double overlap) {
    if (!(first_ > 0.0)) first_ = overlap;
    double estimate = 0.0;
    if (first_ > criterion_ && overlap > 0.0 && std::isfinite(overlap))
      estimate = std::log(first_ / overlap) / std::log(first_ / criterion_);
    if (std::isfinite(stepFraction)) estimate = std::max(estimate, stepFraction);
    relax_ = std::max(relax_, std::clamp(estimate, 0.0, 1.0));
    return kRelaxStart + kRelaxShare * relax_;
  }
  /// When the relaxation is over (the triangulation starts).
  static double RelaxationDone() { return kRelaxStart + kRelaxShare; }

 private:
  double criterion_;
  double first_ = 0.0;
  double relax_ = 0.0;
};

}  // namespace detail
}  // namespace jointmesh
