// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/MeshJointInterior.h"

#include "conforming/ConstraintGrid.h"
#include "conforming/CornerNodes.h"
#include "conforming/ImproveStars.h"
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
  if (conf.refineRounds > 0) RefineLocally(ctx, pts, out);
  if (conf.starSweeps > 0)
    ImproveStars(pts, n1, out.interiorOnBoundary, out.triangles, conf.starSweeps, conf.starBelow);
  out.interior.assign(pts.begin() + static_cast<std::ptrdiff_t>(n1), pts.end());
  std::sort(out.requests.begin(), out.requests.end());
  out.requests.erase(std::unique(out.requests.begin(), out.requests.end()), out.requests.end());
}

}  // namespace jointmesh
