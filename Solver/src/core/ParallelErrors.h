// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the solver: exceptions out of OpenMP regions. An exception may not leave an OpenMP
// structured block (the runtime calls std::terminate: ParaView aborts on a std::bad_alloc in the
// seeding). Every region's body runs through ParallelErrors::Run, which keeps the first exception
// thrown by any thread; the calling thread rethrows it after the region with Rethrow().

#include <atomic>
#include <exception>
#include <mutex>
#include <utility>

namespace jointmesh::detail {

/// Usage (the region keeps its shape; iterations after a failure are skipped):
///   ParallelErrors errors;
///   #pragma omp parallel for
///   for (int i = 0; i < n; ++i) errors.Run([&] { Work(i); });
///   errors.Rethrow();
class ParallelErrors {
 public:
  /// Runs body() unless some thread already failed; never throws.
  template <class Body>
  void Run(Body&& body) noexcept {
    if (failed_.load(std::memory_order_relaxed)) return;
    try {
      std::forward<Body>(body)();
    } catch (...) {
      Capture(std::current_exception());
    }
  }

  /// True once some body has thrown.
  bool Failed() const { return failed_.load(std::memory_order_relaxed); }

  /// Rethrows the first captured exception on the calling thread (call after the region).
  void Rethrow() {
    if (!Failed()) return;
    std::exception_ptr e;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      e = first_;
    }
    if (e) std::rethrow_exception(e);
  }

 private:
  void Capture(std::exception_ptr e) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!first_) first_ = std::move(e);
    failed_.store(true, std::memory_order_relaxed);
  }

  std::mutex mutex_;
  std::exception_ptr first_;
  std::atomic<bool> failed_{false};
};

}  // namespace jointmesh::detail
