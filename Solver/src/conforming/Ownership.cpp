// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/Distributed.h"

#include "jointmesh/core/Diagnostics.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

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

void AgreeOnFailure(const RankExchange& ex, const std::string& failure) {
  if (ex.ranks <= 1) {
    if (!failure.empty()) throw JointMeshError(failure);
    return;
  }
  // Each failing rank contributes [rank, length, characters...]; the others nothing.
  std::vector<int> mine;
  if (!failure.empty()) {
    mine.push_back(ex.rank);
    mine.push_back(static_cast<int>(failure.size()));
    for (char ch : failure) mine.push_back(static_cast<unsigned char>(ch));
  }
  const std::vector<int> all = ex.allGather(mine);
  if (all.empty()) return;
  std::string text;
  for (std::size_t i = 0; i + 1 < all.size();) {
    const int rank = all[i];
    const auto length = static_cast<std::size_t>(all[i + 1]);
    std::string message;
    for (std::size_t c = 0; c < length && i + 2 + c < all.size(); ++c)
      message.push_back(static_cast<char>(all[i + 2 + c]));
    text += (text.empty() ? "meshing failed on rank " : "; on rank ") + std::to_string(rank) + ": " + message;
    i += 2 + length;
  }
  throw JointMeshError(text);
}

}  // namespace jointmesh
