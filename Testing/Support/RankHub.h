// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Issue 15's solver tests: several ranks simulated in one process, one thread per rank, the
// RankExchange collectives through a barrier.
#include "jointmesh/Distributed.h"
#include "jointmesh/MeshNetwork.h"

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace jointmesh::test {

// The collectives of `ranks` threads: every rank deposits its values, waits for the others,
// reads all, waits again (so that the slots can be reused by the next call).
class Hub {
 public:
  explicit Hub(int ranks) : ranks_(ranks), ints_(static_cast<std::size_t>(ranks)), sums_(ints_.size()) {}

  RankExchange Exchange(int rank) {
    RankExchange ex;
    ex.rank = rank;
    ex.ranks = ranks_;
    ex.allGather = [this, rank](const std::vector<int>& v) {
      ints_[static_cast<std::size_t>(rank)] = v;
      Barrier();
      std::vector<int> all;
      for (const auto& s : ints_) all.insert(all.end(), s.begin(), s.end());
      Barrier();
      return all;
    };
    ex.sumAll = [this, rank](const std::vector<double>& v) {
      sums_[static_cast<std::size_t>(rank)] = v;
      Barrier();
      std::vector<double> sum(v.size(), 0.0);
      for (const auto& s : sums_)
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += s[i];
      Barrier();
      return sum;
    };
    return ex;
  }

 private:
  void Barrier() {
    std::unique_lock<std::mutex> lock(mutex_);
    const long generation = generation_;
    if (++arrived_ == ranks_) {
      arrived_ = 0;
      ++generation_;
      cv_.notify_all();
    } else {
      cv_.wait(lock, [&] { return generation_ != generation; });
    }
  }

  const int ranks_;
  std::vector<std::vector<int>> ints_;
  std::vector<std::vector<double>> sums_;
  std::mutex mutex_;
  std::condition_variable cv_;
  int arrived_ = 0;
  long generation_ = 0;
};

// MeshNetwork of `net` on `ranks` simulated ranks (a thread each) with `options`, every
// rank's piece.
inline std::vector<MeshResult> MeshOnRanks(const JointNetwork& net, int ranks, const MeshOptions& options) {
  Hub hub(ranks);
  std::vector<MeshResult> pieces(static_cast<std::size_t>(ranks));
  std::vector<std::thread> threads;
  for (int k = 0; k < ranks; ++k)
    threads.emplace_back([&, k] {
      MeshOptions o = options;
      o.distributed = hub.Exchange(k);
      pieces[static_cast<std::size_t>(k)] = MeshNetwork(net, o);
    });
  for (std::thread& t : threads) t.join();
  return pieces;
}

}  // namespace jointmesh::test
