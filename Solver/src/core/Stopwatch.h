// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Stopwatch.h
/// @brief Wall-clock seconds since a start, for the run report's phase timings.

#include <chrono>

namespace jointmesh::detail {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  /// Seconds since construction or the last Restart().
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  /// Seconds since the start, and starts again.
  double Lap() {
    const Clock::time_point now = Clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }
  void Restart() { start_ = Clock::now(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace jointmesh::detail
