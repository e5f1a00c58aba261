// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/RelaxParticles.h"

#include "relax/ContactLaw.h"
#include "relax/Fire.h"
#include "relax/Integrator.h"
#include "relax/NeighbourList.h"
#include "relax/PlaneFit.h"
#include "relax/RangeLimits.h"
#include "relax/RelaxState.h"
#include "relax/SleepingFaces.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace jointmesh {

using namespace detail;

RelaxReport RelaxParticles(const std::vector<PlanarPolygon>& faces, Particles& particles,
                           const RelaxOptions& o,
                           const std::function<bool(double fraction, double maxOverlap)>& progress) {
  RelaxReport report;
  const double r = particles.radius;
  if (!(r > 0.0) || !std::isfinite(r)) throw std::invalid_argument("RelaxParticles: radius must be positive");
  const std::size_t n = particles.Size();
  const int nFaces = static_cast<int>(faces.size());
  for (std::size_t i = 0; i < n; ++i)
    if (particles.face[i] < 0 || particles.face[i] >= nFaces)
      throw std::invalid_argument("RelaxParticles: particle face index out of range");
  if (n == 0) return report;
  // 0 = all cores, but at most one thread per 8192 particles: below that the per-step barriers
  // cost more than the work (results are the same for any count).
  const int threads = o.run.threads > 0
                          ? o.run.threads
                          : std::max(1, std::min(omp_get_max_threads(), static_cast<int>(n / 8192)));
  const int checkInterval = std::max(1, o.run.checkInterval);

  const bool fire = o.integrator.kind == Integrator::Fire;
  RelaxState st = MakeRelaxState(particles, fire);
  std::vector<double>& xNext = fire ? st.x : st.xn;
  std::vector<double>& yNext = fire ? st.y : st.yn;
  std::vector<double>& zNext = fire ? st.z : st.zn;
  std::vector<double>& vxNext = fire ? st.vx : st.vxn;
  std::vector<double>& vyNext = fire ? st.vy : st.vyn;
  std::vector<double>& vzNext = fire ? st.vz : st.vzn;

  // --- Constants in absolute units; faces, chunks and plane groups.
  double dMax = o.traction.maxDiameter;
  if (!(dMax > 0.0))
    for (const PlanarPolygon& f : faces) dMax = std::max(dMax, f.Diameter());
  if (!(dMax > 0.0)) dMax = 1.0;
  const double kn = o.contact.normalStiffness;
  const double mass = o.contact.mass;
  const double tUnit = std::sqrt(mass / kn);
  const double dt = o.integrator.timeStep * tUnit;
  const double cn = o.contact.normalDamping * std::sqrt(mass * kn);
  const double cg = o.contact.globalDamping * std::sqrt(kn / mass) * mass;
  const double kg = o.traction.factor * kn * r / dMax;
  report.tractionStiffness = kg;

  FaceLayout layout = MakeFaceLayout(faces, st, o.plane.group);
  std::vector<FaceState>& fs = layout.faces;
  const std::vector<Chunk>& chunks = layout.chunks;
  const std::vector<std::vector<int>>& groups = layout.groups;
  const int nChunks = layout.ChunkCount();
  std::vector<PlaneSums> sums(static_cast<std::size_t>(nChunks));
  const int nGroups = layout.GroupCount();

  const double diam = 2.0 * r, diam2 = diam * diam;
  const double vcap =
      o.integrator.maxStepDisplacement > 0.0 ? o.integrator.maxStepDisplacement * r / dt : 1e300;
  const double vcap2 = vcap * vcap;
  const RangeLimits limits =
      MakeRangeLimits(o.limits.normalOffset, o.limits.inPlaneOffset, r, o.limits.slideAtInPlaneLimit);
  const double normalLim = limits.normal;
  const double skin = std::max(0.05, o.speed.skin) * r;
  const double cutoff = diam + skin;
  const double rebuild2 = 0.25 * skin * skin;  // (skin / 2)^2
  detail::NeighbourList list;
  // Per-thread scratch of the gather: one particle's contacts (at most its list's length).
  std::vector<ContactScratch> contacts(static_cast<std::size_t>(threads));
  const ContactLaw law{kn, cn, diam, diam2, 1e-9 * r};
  // Sleeping faces (sleepingFaces); per group its largest displacement since the last list
  // build (kept while it sleeps).
  SleepingFaces sleeping(nFaces);
  const std::vector<char>& awake = sleeping.Awake();
  std::vector<double> groupDisp2(static_cast<std::size_t>(nGroups), 0.0);
  auto build = [&]() {
    const double t0 = omp_get_wtime();
    const char* listed = sleeping.Listed(st);
    std::fill(groupDisp2.begin(), groupDisp2.end(), 0.0);
    list.Build(st.x.data(), st.y.data(), st.z.data(), n, cutoff, threads, listed);
    st.xb = st.x;
    st.yb = st.y;
    st.zb = st.z;
    ++report.neighbourBuilds;
    for (ContactScratch& c : contacts) c.Resize(list.Longest());
    report.neighbourBuildSeconds += omp_get_wtime() - t0;
  };
  build();
  double maxDisp2 = 0.0;

  const EulerSettings euler{mass, dt, vcap2, o.integrator.maxStepDisplacement > 0.0};
  // Integration of one free particle from its total force and the velocity to start from: Euler
  // step, E14/E15 clamps; writes the next state.
  auto advance = [&](std::size_t ui, const FaceState& F, const Xyz& f, const Xyz& q, const StepSize& hs,
                     ClampCounts& counts) {
    Motion m = EulerStep(Xyz{st.x[ui], st.y[ui], st.z[ui]}, f, q, hs);
    ApplyRangeLimits(limits, F.n0, Xyz{st.x0[ui], st.y0[ui], st.z0[ui]}, m, counts);
    xNext[ui] = m.px;
    yNext[ui] = m.py;
    zNext[ui] = m.pz;
    vxNext[ui] = m.qx;
    vyNext[ui] = m.qy;
    vzNext[ui] = m.qz;
  };
  // FIRE state: forces of the current step, per-chunk power sums (added in chunk order).
  std::vector<PowerSums> power;
  std::vector<double> fxs, fys, fzs;
  if (fire) {
    power.resize(static_cast<std::size_t>(nChunks));
    fxs.assign(n, 0.0);
    fys.assign(n, 0.0);
    fzs.assign(n, 0.0);
  }
  double dtNow = dt;
  const RelaxOptions::Fire& fo = o.integrator.fire;
  const FireSettings fireSettings{std::max(fo.maxTimeStep, o.integrator.timeStep) * tUnit,
                                  std::min(fo.minTimeStep, o.integrator.timeStep) * tUnit,
                                  fo.alphaStart,
                                  fo.alphaDecay,
                                  fo.increase,
                                  fo.decrease,
                                  fo.delay,
                                  fo.perFace};
  FireController fireControl(fireSettings, dt, nFaces);
  const TurnBound turn = TurnBound::Degrees(o.plane.maxNormalTurn);

  // Per chunk the largest overlap of its particles' contacts (kept while the chunk sleeps).
  std::vector<double> chunkMax(static_cast<std::size_t>(nChunks), 0.0);
  auto chunkAwake = [&](int c) {
    return awake[static_cast<std::size_t>(chunks[static_cast<std::size_t>(c)].face)] != 0;
  };

  bool first = true;
  int step = 0;
  for (;; ++step) {
    const bool woken = sleeping.Started() && sleeping.WakeUp(layout);
    if (maxDisp2 > rebuild2 || woken) {
      build();
      maxDisp2 = 0.0;
    }
    const bool check = step % checkInterval == 0 || step == o.run.maxSteps;
    const bool last = step >= o.run.maxSteps;

    // --- Pass 1 (gather): forces on each particle from its own list and the largest overlap of
    // the state. Damped: integration, E14/E15 and the partial plane-fit sums of each chunk in
    // the same pass. FIRE: the forces and the chunk's power sums are kept for pass 1b.
    const double* X = st.x.data();
    const double* Y = st.y.data();
    const double* Z = st.z.data();
    const double* VX = st.vx.data();
    const double* VY = st.vy.data();
    const double* VZ = st.vz.data();
    const StateView view = st.View();
    double maxDelta = 0.0;
    const StepSize dampedStep = euler.At(dt, o.integrator.quenchVelocity);
    std::size_t clampN = 0, clampP = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : clampN, clampP) num_threads(threads)
    for (int c = 0; c < nChunks; ++c) {
      const Chunk ch = chunks[static_cast<std::size_t>(c)];
      const FaceState& F = fs[static_cast<std::size_t>(ch.face)];
      ContactScratch& scratch = contacts[static_cast<std::size_t>(omp_get_thread_num())];
      PlaneSums ps;
      PowerSums pw;
      if (!chunkAwake(c)) {
        if (fire) power[static_cast<std::size_t>(c)] = pw;
        continue;
      }
      double chunkDelta = 0.0;
      for (int i = ch.begin; i < ch.end; ++i) {
        const std::size_t ui = static_cast<std::size_t>(i);
        const double xi = X[ui], yi = Y[ui], zi = Z[ui];
        const double vxi = VX[ui], vyi = VY[ui], vzi = VZ[ui];
        const bool fixedI = st.fixed[ui] != 0;
        const ContactSum contact = ContactForce(law, view, fs.data(), list, i, scratch);
        double fx = contact.fx, fy = contact.fy, fz = contact.fz;
        chunkDelta = std::max(chunkDelta, contact.maxDelta);  // max: exact in any order
        if (fixedI) {
          if (!fire) {
            xNext[ui] = xi;
            yNext[ui] = yi;
            zNext[ui] = zi;
            vxNext[ui] = 0.0;
            vyNext[ui] = 0.0;
            vzNext[ui] = 0.0;
            AddToPlane(ps, F, xNext[ui], yNext[ui], zNext[ui]);
          }
          continue;
        }
        fx += kg * (F.centre[0] - xi) - cg * vxi;
        fy += kg * (F.centre[1] - yi) - cg * vyi;
        fz += kg * (F.centre[2] - zi) - cg * vzi;
        if (fire) {
          fxs[ui] = fx;
          fys[ui] = fy;
          fzs[ui] = fz;
          pw.Add(Xyz{fx, fy, fz}, Xyz{vxi, vyi, vzi});
          continue;
        }
        ClampCounts counts;
        advance(ui, F, Xyz{fx, fy, fz}, Xyz{vxi, vyi, vzi}, dampedStep, counts);
        clampN += counts.normal;
        clampP += counts.inPlane;
        AddToPlane(ps, F, xNext[ui], yNext[ui], zNext[ui]);
      }
      if (fire)
        power[static_cast<std::size_t>(c)] = pw;
      else
        sums[static_cast<std::size_t>(c)] = ps;
      chunkMax[static_cast<std::size_t>(c)] = chunkDelta;
    }
    // Sleeping chunks keep the overlap measured when they fell asleep (their contacts with awake
    // particles are measured from the awake side).
    for (int c = 0; c < nChunks; ++c) maxDelta = std::max(maxDelta, chunkMax[static_cast<std::size_t>(c)]);
    if (first) {
      report.initialMaxOverlap = maxDelta / r;
      first = false;
    }

    // --- Convergence, progress, step limit (on the state before this step's update).
    if (check) {
      report.maxOverlap = maxDelta / r;
      if (maxDelta < o.run.convergenceOverlap * r) {
        report.converged = true;
        break;
      }
      if (last) {
        report.stepLimitReached = true;
        break;
      }
      if (step > 0 && progress &&
          !progress(static_cast<double>(step) / static_cast<double>(std::max(1, o.run.maxSteps)),
                    maxDelta / r)) {
        report.aborted = true;
        break;
      }
      if (o.speed.sleepingFaces && (sleeping.Started() || maxDelta < 2.0 * o.run.convergenceOverlap * r))
        sleeping.Update(layout, chunkMax, list, o.run.convergenceOverlap * r, diam2, st);
    }

    // --- FIRE controller: global power, time step and mixing (the Euler step, pass 1b, runs
    // group by group below).
    if (fire) {
      report.fireRestarts += fireControl.Update(power, layout);
      dtNow = fireControl.TimeStep();
    }

    // --- Pass 1b (FIRE) of one chunk: mixing, then the Euler step; the chunk's plane-fit sums.
    auto fireUpdate = [&](int c, std::size_t& normalClamps, std::size_t& inPlaneClamps) {
      const Chunk ch = chunks[static_cast<std::size_t>(c)];
      const FaceState& F = fs[static_cast<std::size_t>(ch.face)];
      const FireState S = fireControl.Of(ch.face);  // a copy: the stores below cannot alias it
      const StepSize hs = euler.At(S.dt, false);
      PlaneSums ps;
      for (int i = ch.begin; i < ch.end; ++i) {
        const std::size_t ui = static_cast<std::size_t>(i);
        if (st.fixed[ui]) {
          xNext[ui] = st.x[ui];
          yNext[ui] = st.y[ui];
          zNext[ui] = st.z[ui];
          vxNext[ui] = 0.0;
          vyNext[ui] = 0.0;
          vzNext[ui] = 0.0;
        } else {
          const Xyz f{fxs[ui], fys[ui], fzs[ui]};
          ClampCounts counts;
          advance(ui, F, f, MixedVelocity(S, Xyz{st.vx[ui], st.vy[ui], st.vz[ui]}, f), hs, counts);
          normalClamps += counts.normal;
          inPlaneClamps += counts.inPlane;
        }
        AddToPlane(ps, F, xNext[ui], yNext[ui], zNext[ui]);
      }
      sums[static_cast<std::size_t>(c)] = ps;
    };

    // --- Passes 1b (FIRE), 2 and 3 group by group in one parallel loop: each needs only the
    // group's own particles and plane (the FIRE mixing only the controller above), so a face's
    // particles stay in cache from the update through the E14 range to the projection. Pass 2
    // (chunks summed in order) fits the group's plane (E16) and, with keepWithinNormalLimit,
    // keeps it inside E14; pass 3 projects.
    std::size_t corrections = 0;
    double awakeParticles = 0.0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : corrections, clampN, clampP, awakeParticles) \
    num_threads(threads)
    for (int g = 0; g < nGroups; ++g) {
      const std::vector<int>& group = groups[static_cast<std::size_t>(g)];
      if (!awake[static_cast<std::size_t>(group.front())]) continue;  // asleep: nothing moves
      if (fire)
        for (int f : group)
          for (int c = fs[static_cast<std::size_t>(f)].firstChunk;
               c < fs[static_cast<std::size_t>(f)].endChunk; ++c)
            fireUpdate(c, clampN, clampP);
      FitPlane(GroupSums(group, layout, sums), turn, fs[static_cast<std::size_t>(group.front())]);
      if (o.plane.keepWithinNormalLimit && KeepPlaneWithinNormalLimit(group, normalLim, view, layout))
        ++corrections;
      const FaceState& lead = fs[static_cast<std::size_t>(group.front())];
      for (std::size_t k = 1; k < group.size(); ++k) {
        FaceState& F = fs[static_cast<std::size_t>(group[k])];
        for (int a = 0; a < 3; ++a) {
          F.point[a] = lead.point[a];
          F.normal[a] = lead.normal[a];
        }
      }
      double groupDisp = 0.0;
      for (int f : group) {
        const FaceState& F = fs[static_cast<std::size_t>(f)];
        groupDisp = std::max(groupDisp, ProjectFace(F, layout, view));
        if (F.firstChunk < F.endChunk)
          awakeParticles += chunks[static_cast<std::size_t>(F.endChunk - 1)].end -
                            chunks[static_cast<std::size_t>(F.firstChunk)].begin;
      }
      groupDisp2[static_cast<std::size_t>(g)] = groupDisp;
    }
    report.awakeParticleSteps += awakeParticles;
    report.planeCorrections += corrections;
    report.normalClamps += clampN;
    report.inPlaneClamps += clampP;

    maxDisp2 = 0.0;
    for (double d2 : groupDisp2) maxDisp2 = std::max(maxDisp2, d2);
    st.Swap();
  }
  report.steps = step;
  report.finalTimeStep = dtNow / tUnit;
  // Every exit is at a check, which measured the returned state with a valid list: maxOverlap
  // is exact.
  report.maxNormalTurn = MaxNormalTurnDegrees(fs);
  WriteBack(st, particles);
  return report;
}

}  // namespace jointmesh
