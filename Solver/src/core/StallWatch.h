// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the solver: the stall criterion of a relaxation, fed one max overlap per check.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace jointmesh::detail {

/// Stalled when the best of the last `checks` values has not fallen below (1 - improvement)
/// times the best of the values before them. checks <= 0: never stalled.
class StallWatch {
 public:
  StallWatch(int checks, double improvement)
      : window_(static_cast<std::size_t>(std::max(checks, 0))), improvement_(improvement) {}

  /// Records one check's value; true when the run has stalled.
  bool Stalled(double overlap) {
    history_.push_back(overlap);
    if (window_ == 0 || history_.size() <= window_) return false;
    const auto split = history_.end() - static_cast<std::ptrdiff_t>(window_);
    const double before = *std::min_element(history_.begin(), split);
    const double recent = *std::min_element(split, history_.end());
    return !(recent < (1.0 - improvement_) * before);
  }

 private:
  std::size_t window_;
  double improvement_;
  std::vector<double> history_;
};

}  // namespace jointmesh::detail
