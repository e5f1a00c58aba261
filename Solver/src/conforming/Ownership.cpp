// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/Distributed.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace jointmesh {

std::vector<int> BalanceJoints(const std::vector<double>& weights, int ranks) {
  if (ranks < 1) throw std::invalid_argument("BalanceJoints: ranks must be >= 1");
  std::vector<int> order(weights.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return weights[static_cast<std::size_t>(a)] > weights[static_cast<std::size_t>(b)];
  });
  std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
  std::vector<int> owner(weights.size(), 0);
  for (int k : order) {
    const auto lightest = std::min_element(load.begin(), load.end()) - load.begin();
    owner[static_cast<std::size_t>(k)] = static_cast<int>(lightest);
    load[static_cast<std::size_t>(lightest)] += weights[static_cast<std::size_t>(k)];
  }
  return owner;
}

}  // namespace jointmesh
