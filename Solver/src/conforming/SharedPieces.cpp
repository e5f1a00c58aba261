// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/SharedPieces.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace jointmesh {

std::vector<std::vector<char>> SharedBoundaryPieces(const Discretization1D& d) {
  // Every joint's pieces as sorted keys (a std::map of pairs before: ~1% of a dense network's
  // run, serial, once per split pass); a boundary piece is shared when its key is there twice.
  auto key = [&](const JointNodes1D& jn, const std::array<int, 2>& e) {
    const auto a = static_cast<std::uint32_t>(jn.nodes[static_cast<std::size_t>(e[0])]);
    const auto b = static_cast<std::uint32_t>(jn.nodes[static_cast<std::size_t>(e[1])]);
    return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
  };
  std::vector<std::uint64_t> keys;
  for (const JointNodes1D& jn : d.joints) {
    for (const auto& e : jn.boundaryEdges) keys.push_back(key(jn, e));
    for (const auto& e : jn.innerEdges) keys.push_back(key(jn, e));
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::vector<char>> shared(d.joints.size());
  for (std::size_t k = 0; k < d.joints.size(); ++k) {
    shared[k].reserve(d.joints[k].boundaryEdges.size());
    for (const auto& e : d.joints[k].boundaryEdges) {
      const auto range = std::equal_range(keys.begin(), keys.end(), key(d.joints[k], e));
      shared[k].push_back(range.second - range.first > 1);
    }
  }
  return shared;
}

std::vector<std::array<int, 2>> CollectRequests(const std::vector<JointMesh>& meshes) {
  std::vector<std::array<int, 2>> requests;
  for (const JointMesh& m : meshes) requests.insert(requests.end(), m.requests.begin(), m.requests.end());
  for (auto& q : requests)
    if (q[0] > q[1]) std::swap(q[0], q[1]);
  std::sort(requests.begin(), requests.end());
  requests.erase(std::unique(requests.begin(), requests.end()), requests.end());
  return requests;
}

namespace {

// Which joints and polylines have each requested piece (increasing index): a split only touches
// those, instead of every edge of every joint per request. Splitting one piece never creates or
// removes another requested one (new pieces end at new nodes), so the lists hold.
struct RequestUsers {
  std::vector<std::vector<std::size_t>> joints, polylines;
};

RequestUsers UsersOf(const std::vector<std::array<int, 2>>& requests, const Discretization1D& d) {
  auto requestIndex = [&](int a, int b) -> std::ptrdiff_t {
    const std::array<int, 2> q{std::min(a, b), std::max(a, b)};
    const auto it = std::lower_bound(requests.begin(), requests.end(), q);
    return it != requests.end() && *it == q ? it - requests.begin() : -1;
  };
  RequestUsers users{std::vector<std::vector<std::size_t>>(requests.size()),
                     std::vector<std::vector<std::size_t>>(requests.size())};
  for (std::size_t k = 0; k < d.joints.size(); ++k) {
    const JointNodes1D& jn = d.joints[k];
    for (const auto* edges : {&jn.boundaryEdges, &jn.innerEdges})
      for (const auto& e : *edges) {
        const std::ptrdiff_t r =
            requestIndex(jn.nodes[static_cast<std::size_t>(e[0])], jn.nodes[static_cast<std::size_t>(e[1])]);
        auto& list = users.joints[static_cast<std::size_t>(std::max<std::ptrdiff_t>(r, 0))];
        if (r >= 0 && (list.empty() || list.back() != k)) list.push_back(k);
      }
  }
  for (std::size_t l = 0; l < d.polylines.size(); ++l) {
    const auto& nodes = d.polylines[l].nodes;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      const std::ptrdiff_t r = requestIndex(nodes[i], nodes[i + 1]);
      auto& list = users.polylines[static_cast<std::size_t>(std::max<std::ptrdiff_t>(r, 0))];
      if (r >= 0 && (list.empty() || list.back() != l)) list.push_back(l);
    }
  }
  return users;
}

// Gives joint jn the new node `id` in the middle of its piece q (global ids, q[0] < q[1]), the
// first such piece of its boundary pieces and the first of its inner ones; sets `boundary` or
// `inner` after the piece's kind. True when it had it.
bool SplitInJoint(const std::array<int, 2>& q, int id, JointNodes1D& jn, bool& boundary, bool& inner) {
  bool used = false;
  for (int list = 0; list < 2; ++list) {
    auto& edges = list == 0 ? jn.boundaryEdges : jn.innerEdges;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const int a = jn.nodes[static_cast<std::size_t>(edges[e][0])];
      const int b = jn.nodes[static_cast<std::size_t>(edges[e][1])];
      if (std::min(a, b) != q[0] || std::max(a, b) != q[1]) continue;
      const int lm = static_cast<int>(jn.nodes.size());
      jn.nodes.push_back(id);
      jn.nodes2d.push_back(0.5 * (jn.nodes2d[static_cast<std::size_t>(edges[e][0])] +
                                  jn.nodes2d[static_cast<std::size_t>(edges[e][1])]));
      const int second = edges[e][1];
      edges[e][1] = lm;
      edges.push_back({lm, second});
      (list == 0 ? boundary : inner) = true;
      used = true;
      break;
    }
  }
  return used;
}

}  // namespace

std::size_t SplitSharedPieces(const std::vector<std::array<int, 2>>& requests, Discretization1D& d,
                              std::vector<char>& changed) {
  const RequestUsers users = UsersOf(requests, d);
  std::size_t splits = 0;
  for (std::size_t qi = 0; qi < requests.size(); ++qi) {
    const auto& q = requests[qi];
    const int id = static_cast<int>(d.nodes.size());
    const Vec3 mid =
        0.5 * (d.nodes[static_cast<std::size_t>(q[0])] + d.nodes[static_cast<std::size_t>(q[1])]);
    bool inner = false, boundary = false, used = false;
    for (std::size_t k : users.joints[qi])
      if (SplitInJoint(q, id, d.joints[k], boundary, inner)) {
        used = true;
        changed[k] = 1;
      }
    if (!used) continue;
    d.nodes.push_back(mid);
    d.onBoundary.push_back(boundary ? 1 : 0);
    d.onIntersection.push_back(inner ? 1 : 0);
    d.isVertex.push_back(0);
    d.nodeSize.push_back(
        0.5 * (d.nodes[static_cast<std::size_t>(q[0])] - d.nodes[static_cast<std::size_t>(q[1])]).norm());
    for (std::size_t l : users.polylines[qi]) {
      IntersectionPolyline& pl = d.polylines[l];
      for (std::size_t i = 0; i + 1 < pl.nodes.size(); ++i)
        if (std::min(pl.nodes[i], pl.nodes[i + 1]) == q[0] &&
            std::max(pl.nodes[i], pl.nodes[i + 1]) == q[1]) {
          pl.nodes.insert(pl.nodes.begin() + static_cast<std::ptrdiff_t>(i) + 1, id);
          d.onIntersection.back() = 1;
          break;
        }
    }
    ++splits;
  }
  return splits;
}

}  // namespace jointmesh
