// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/MeshJointInterior.h"

#include "conforming/ConstraintGrid.h"
#include "conforming/CornerNodes.h"
#include "conforming/ImproveStars.h"
#include "conforming/InsertInBadTriangles.h"
#include "conforming/RefineLocally.h"
#include "conforming/RelaxInterior.h"
#include "conforming/SeedInterior.h"
#include "conforming/SizeField.h"
#include "conforming/SmoothInterior.h"
#include "core/Stopwatch.h"
#include "geometry/Grid2.h"
#include "mesh/RetriangulateConstrained.h"
#include "mesh/TriangulateConstrained.h"

#include <algorithm>

namespace jointmesh {

JointMesh MeshJointInterior(const JointContext& ctx, const std::function<bool()>& keepGoing) {
  JointMesh out;
  detail::Stopwatch watch;
  const Box2 box = BoundingBox(ctx.joint.polygon.vertices2d);
  const std::vector<char> onJointBoundary = BoundaryNodes(ctx.jn);
  std::size_t nB = 0;
  for (char c : onJointBoundary) nB += c;
  const ConstraintGrid edges(ctx.jn, box, ctx.r);
  const SizeField size(ctx);

  out.requested = RequestedCount(ctx, size, box, nB);
  Seeds seeds(ctx, box);
  if (ctx.conf.cornerNodes) AddCornerNodes(ctx, edges, seeds);
  SeedInterior(ctx, edges, size, nB, seeds, out);
  out.secondsSeed = watch.Lap();

  RelaxInterior(ctx, onJointBoundary, keepGoing, seeds, out);
  JointNodes2D nodes = KeepInside(ctx, edges, size, seeds, out);
  out.secondsRelax = watch.Lap();

  TriangulateConstrained(nodes.pts, ctx.jn.boundaryEdges, ctx.jn.innerEdges, out.triangles);
  SmoothInterior(ctx, edges, size, nodes, out);
  out.smoothed = out.interior;
  if (ctx.conf.refineRounds > 0 || ctx.conf.starSweeps > 0)
    FinishJoint(ctx, out);
  else
    out.interiorOnBoundary.assign(out.interior.size(), 0);
  out.secondsTriangulate = watch.Seconds();
  return out;
}

// The star smoothing before the refinement treats the stars under this radius ratio (the one
// after it, ConformingOptions::starBelow): 0.99 gave dfn128 p01 0.884, 0.9 0.879 (a constant
// rather than an option so that the public MeshOptions stay as they are; docs/CONFORMING.md).
constexpr double kStarBelowBeforeRefinement = 0.99;
// The last star smoothing (with the search) treats the stars under at least this ratio: dfn128
// p01 0.9005 against 0.9000 with starBelow's 0.9. InsertInBadTriangles then tries the
// triangles under kInsertBelow (p01 is the share of the triangles under 0.9).
constexpr double kStarBelowAfterRefinement = 0.92;
constexpr double kInsertBelow = 0.9;

// What ImproveStars may do with each of the joint's nodes (its 1D nodes, then the interior ones
// with their boundary split flags): interior nodes are free, boundary split nodes and the
// boundary 1D nodes no other joint has (not a graph vertex, not on an intersection, both
// boundary pieces of this joint alone) slide along their boundary edge, the rest stays.
static std::vector<char> StarMoves(const JointContext& ctx, const std::vector<char>& onBoundary) {
  const JointNodes1D& jn = ctx.jn;
  const std::size_t n1 = jn.nodes.size();
  std::vector<char> move(n1 + onBoundary.size(), kStarFixed);
  for (std::size_t i = 0; i < onBoundary.size(); ++i) move[n1 + i] = onBoundary[i] ? kStarSlide : kStarFree;
  std::vector<char> shared(n1, 0);
  for (std::size_t e = 0; e < jn.boundaryEdges.size(); ++e)
    if (ctx.boundaryShared[e])
      for (int v : jn.boundaryEdges[e]) shared[static_cast<std::size_t>(v)] = 1;
  for (std::size_t i = 0; i < n1; ++i) {
    const auto g = static_cast<std::size_t>(jn.nodes[i]);
    if (ctx.d.onBoundary[g] && !ctx.d.isVertex[g] && !ctx.d.onIntersection[g] && !shared[i])
      move[i] = kStarSlide;
  }
  return move;
}

void FinishJoint(const JointContext& ctx, JointMesh& out) {
  const JointNodes1D& jn = ctx.jn;
  const ConformingOptions& conf = ctx.conf;
  const std::size_t n1 = jn.nodes.size();
  std::vector<Vec2> pts(jn.nodes2d.begin(), jn.nodes2d.end());
  pts.insert(pts.end(), out.smoothed.begin(), out.smoothed.end());
  // From the smoothing's last triangles by flips where they still fit (issue 18).
  RetriangulateConstrained(pts, jn.boundaryEdges, jn.innerEdges, out.triangles);
  if (conf.splitPasses > 0) out.smoothTriangles = out.triangles;
  out.interiorOnBoundary.assign(out.smoothed.size(), 0);
  out.requests.clear();
  // Star smoothing before the refinement too (issue 12), of every star under
  // kStarBelowBeforeRefinement: the refinement then sees only the thin triangles that moving a
  // node cannot mend, and makes fewer graded transitions (dfn128: p01 0.869 -> 0.884, 90 -> 81
  // triangles under 20 degrees; docs/CONFORMING.md).
  if (conf.starSweeps > 0)
    ImproveStars(pts, StarMoves(ctx, out.interiorOnBoundary), out.triangles, conf.starSweeps,
                 std::max(conf.starBelow, kStarBelowBeforeRefinement));
  if (conf.refineRounds > 0) RefineLocally(ctx, pts, out);
  out.moved1D.clear();
  if (conf.starSweeps > 0) {
    // Last, with the max-min search, of the stars under kStarBelowAfterRefinement (at least),
    // then the bad triangles that node moves cannot mend get a node inside (issue 12).
    std::vector<char> move = StarMoves(ctx, out.interiorOnBoundary);
    ImproveStars(pts, move, out.triangles, conf.starSweeps,
                 std::max(conf.starBelow, kStarBelowAfterRefinement), true);
    const std::size_t added =
        InsertInBadTriangles(pts, move, out.triangles, jn.innerEdges, conf.starSweeps, kInsertBelow);
    out.interiorOnBoundary.resize(out.interiorOnBoundary.size() + added, 0);
    for (std::size_t i = 0; i < n1; ++i)
      if (pts[i] != jn.nodes2d[i]) out.moved1D.push_back({static_cast<int>(i), pts[i]});
  }
  out.interior.assign(pts.begin() + static_cast<std::ptrdiff_t>(n1), pts.end());
  std::sort(out.requests.begin(), out.requests.end());
  out.requests.erase(std::unique(out.requests.begin(), out.requests.end()), out.requests.end());
}

}  // namespace jointmesh
