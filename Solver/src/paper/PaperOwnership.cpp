// SPDX-License-Identifier: GPL-3.0-or-later
// The Paper method's ownership on several ranks (issue 15): a recursive coordinate bisection of
// the joints, written here (a few lines; a graph or geometric partitioner library would be a
// new dependency for a cut that every rank must compute identically anyway).
#include "paper/PaperDistributed.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace jointmesh::detail {
namespace {

struct Partition {
  const std::vector<std::array<double, 3>>& points;
  const std::vector<double>& weights;
  std::vector<int>& owner;

  void Bisect(std::vector<int> joints, int firstRank, int ranks) const {
    if (ranks <= 1 || joints.size() <= 1) {
      for (int j : joints) owner[static_cast<std::size_t>(j)] = firstRank;
      return;
    }
    // The longest side of the points' box (the lowest axis on a tie).
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
      lo[a] = hi[a] = points[static_cast<std::size_t>(joints[0])][static_cast<std::size_t>(a)];
    for (int j : joints)
      for (int a = 0; a < 3; ++a) {
        const double v = points[static_cast<std::size_t>(j)][static_cast<std::size_t>(a)];
        lo[a] = std::min(lo[a], v);
        hi[a] = std::max(hi[a], v);
      }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
    const std::size_t ua = static_cast<std::size_t>(axis);
    std::sort(joints.begin(), joints.end(), [&](int a, int b) {
      const double pa = points[static_cast<std::size_t>(a)][ua], pb = points[static_cast<std::size_t>(b)][ua];
      return pa < pb || (pa == pb && a < b);
    });
    // The cut nearest the left ranks' share of the weight, one joint at least on each side.
    const int left = ranks / 2;
    double total = 0.0;
    for (int j : joints) total += weights[static_cast<std::size_t>(j)];
    const double target = total * left / ranks;
    std::size_t cut = 1;
    double sum = weights[static_cast<std::size_t>(joints[0])], best = std::abs(sum - target);
    for (std::size_t k = 1; k + 1 < joints.size(); ++k) {
      sum += weights[static_cast<std::size_t>(joints[k])];
      if (std::abs(sum - target) < best) {
        best = std::abs(sum - target);
        cut = k + 1;
      }
    }
    Bisect(std::vector<int>(joints.begin(), joints.begin() + static_cast<std::ptrdiff_t>(cut)), firstRank,
           left);
    Bisect(std::vector<int>(joints.begin() + static_cast<std::ptrdiff_t>(cut), joints.end()),
           firstRank + left, ranks - left);
  }
};

}  // namespace

std::vector<int> PartitionJointsSpatially(const std::vector<std::array<double, 3>>& points,
                                          const std::vector<double>& weights, int ranks) {
  if (ranks < 1) throw std::invalid_argument("PartitionJointsSpatially: ranks must be >= 1");
  if (points.size() != weights.size())
    throw std::invalid_argument("PartitionJointsSpatially: one weight per point");
  std::vector<int> owner(points.size(), 0);
  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  Partition{points, weights, owner}.Bisect(std::move(all), 0, ranks);
  return owner;
}

bool PaperDistributed(const RankExchange& ex) { return ex.ranks > 1 && ex.allGather && ex.sumAll; }

// Every rank's doubles concatenated in rank order, through RankExchange's gather of ints (two
// ints a double, bit for bit: the halo positions must arrive exactly).
std::vector<double> AllGatherDoubles(const RankExchange& ex, const std::vector<double>& v) {
  static_assert(sizeof(double) == 2 * sizeof(int), "a double travels as two ints");
  std::vector<int> words(2 * v.size());
  if (!v.empty()) std::memcpy(words.data(), v.data(), sizeof(double) * v.size());
  const std::vector<int> all = ex.allGather(words);
  std::vector<double> out(all.size() / 2);
  if (!out.empty()) std::memcpy(out.data(), all.data(), sizeof(double) * out.size());
  return out;
}

PaperOwnership OwnPaperJoints(const RankExchange& ex, const NetworkGeometry& geometry,
                              const SplitResult& split, const Particles& particles) {
  const std::size_t joints = geometry.joints.size();
  std::vector<std::array<double, 3>> points(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    const Vec3 c = geometry.joints[j].polygon.Centroid();
    points[j] = {c.x(), c.y(), c.z()};
  }
  std::vector<double> weights(joints, 0.0);
  for (int f : particles.face)
    weights[static_cast<std::size_t>(split.faces[static_cast<std::size_t>(f)].joint)] += 1.0;
  PaperOwnership own;
  own.jointOwner = PartitionJointsSpatially(points, weights, ex.ranks);
  RelaxExchange& rx = own.relax;
  rx.rank = ex.rank;
  rx.ranks = ex.ranks;
  for (const Face& f : split.faces) rx.faceOwner.push_back(own.jointOwner[static_cast<std::size_t>(f.joint)]);
  rx.sumAll = ex.sumAll;
  rx.allGather = [ex](const std::vector<double>& v) { return AllGatherDoubles(ex, v); };
  rx.allGatherInts = ex.allGather;
  return own;
}

Particles OwnedParticles(const Particles& all, const RelaxExchange& relax,
                         std::vector<std::int64_t>& globalIndex) {
  Particles mine;
  mine.radius = all.radius;
  globalIndex.clear();
  for (std::size_t i = 0; i < all.Size(); ++i) {
    if (relax.faceOwner[static_cast<std::size_t>(all.face[i])] != relax.rank) continue;
    mine.Add(all.Position(i), all.face[i], all.boundary[i] != 0, all.fixed[i] != 0);
    globalIndex.push_back(static_cast<std::int64_t>(i));
  }
  return mine;
}

void NumberPaperPiece(const RankExchange& ex, const RelaxExchange& relax, std::size_t allParticles,
                      MeshResult& result) {
  // Triangles per face (every face's from its owner), their offsets in face order.
  const std::size_t faces = relax.faceOwner.size();
  std::vector<double> count(faces, 0.0);
  for (int f : result.triangleFace) count[static_cast<std::size_t>(f)] += 1.0;
  count = ex.sumAll(count);
  std::vector<std::int64_t> offset(faces + 1, 0);
  for (std::size_t f = 0; f < faces; ++f) offset[f + 1] = offset[f] + static_cast<std::int64_t>(count[f]);
  result.triangleGlobalId.resize(result.triangles.size());
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    // The piece lists its faces in order, each face's triangles together.
    const std::size_t f = static_cast<std::size_t>(result.triangleFace[t]);
    result.triangleGlobalId[t] = offset[f]++;
  }
  result.nodeOwnerRank.assign(result.nodes.size(), ex.rank);
  result.globalNodes = allParticles;
  std::int64_t total = 0;
  for (double c : count) total += static_cast<std::int64_t>(c);
  result.globalTriangles = static_cast<std::size_t>(total);
}

}  // namespace jointmesh::detail
