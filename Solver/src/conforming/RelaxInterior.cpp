// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/RelaxInterior.h"

#include "core/StallWatch.h"
#include "relax/RelaxParticles.h"

#include <algorithm>

namespace jointmesh {

RelaxOptions ConformingRelaxOptions(const MeshOptions& options, const ConformingOptions& conf, int relaxSteps,
                                    double dMax) {
  RelaxOptions ro;
  if (conf.relaxIntegrator == Integrator::Fire) UseMeasuredFire(ro);
  ro.run.maxSteps = relaxSteps;
  ro.run.convergenceOverlap = options.convergenceOverlap;
  ro.run.threads = 1;  // joints run in parallel
  ro.traction.maxDiameter = dMax;
  return ro;
}

void RelaxInterior(const JointContext& ctx, const std::vector<char>& onJointBoundary,
                   const std::function<bool()>& keepGoing, Seeds& seeds, JointMesh& out) {
  const int relaxSteps = std::min(ctx.options.maximumNumberOfSteps, ctx.conf.maxRelaxSteps);
  if (out.seeded == 0 || relaxSteps <= 0) return;
  const PlanarPolygon& poly = ctx.joint.polygon;
  const std::size_t n1 = ctx.jn.nodes.size();
  const double h0 = 2 * ctx.r;
  Particles p;
  p.radius = ctx.r;
  for (std::size_t i = 0; i < n1; ++i)
    p.Add(ctx.d.nodes[static_cast<std::size_t>(ctx.jn.nodes[i])], 0, onJointBoundary[i] != 0, true);
  for (std::size_t i = n1; i < seeds.pts.size(); ++i)
    p.Add(poly.plane.Lift(seeds.pts[i]), 0, false, seeds.pinned[i] || seeds.sizes[i] < 0.95 * h0);
  const RelaxOptions ro = ConformingRelaxOptions(ctx.options, ctx.conf, relaxSteps, ctx.dMax);
  // Stall: the max overlap (one value per check) has not fallen below (1 - stallImprovement)
  // times the best of the checks before the last stallChecks ones.
  detail::StallWatch stall(ctx.conf.stallChecks, ctx.conf.stallImprovement);
  out.relax = RelaxParticles({poly}, p, ro, [&](double, double overlap) {
    if (!keepGoing()) return false;
    if (!stall.Stalled(overlap)) return true;
    out.stalled = true;
    return false;
  });
  if (out.stalled) out.relax.aborted = false;
  for (std::size_t i = n1; i < seeds.pts.size(); ++i) seeds.pts[i] = poly.plane.Project(p.Position(i));
}

JointNodes2D KeepInside(const JointContext& ctx, const ConstraintGrid& edges, const SizeField& size,
                        const Seeds& seeds, JointMesh& out) {
  const std::size_t n1 = ctx.jn.nodes.size();
  const std::vector<Vec2>& pts = seeds.pts;
  JointNodes2D kept{{pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(n1)}, std::vector<char>(n1, 1)};
  for (std::size_t i = n1; i < pts.size(); ++i) {
    const double c = ctx.conf.edgeClearance * 0.5 * size.At(pts[i]);
    if (seeds.pinned[i] || (ctx.locator.Contains2d(pts[i]) && edges.Clear(pts[i], c))) {
      kept.pts.push_back(pts[i]);
      kept.pinned.push_back(seeds.pinned[i]);
    } else {
      ++out.removed;
    }
  }
  out.interior.assign(kept.pts.begin() + static_cast<std::ptrdiff_t>(n1), kept.pts.end());
  return kept;
}

}  // namespace jointmesh
