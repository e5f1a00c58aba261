// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/RelaxStep.h"

#include "core/ParallelErrors.h"

#include <omp.h>

#include <algorithm>

namespace jointmesh::detail {

namespace {

// What a pass reads: the constants, this step's views of the state, the faces.
struct PassContext {
  const StepParams& P;
  StateView s;
  const FaceLayout& layout;
  StepSize damped;  // the damped integrator's step (fixed)
};

// A particle's face as the range limits see it: its initial normal, its E14/E15 limits.
struct LimitFrame {
  const double* n0;
  RangeLimits lim;
};

// A free particle's Euler step from force f and velocity q, E14/E15, and its next state.
inline void Advance(const PassContext& ctx, std::size_t ui, const LimitFrame& frame, const Xyz& f,
                    const Xyz& q, const StepSize& hs, ClampCounts& counts) {
  const StateView& s = ctx.s;
  Motion m = EulerStep(Xyz{s.x[ui], s.y[ui], s.z[ui]}, f, q, hs);
  ApplyRangeLimits(frame.lim, frame.n0, Xyz{s.x0[ui], s.y0[ui], s.z0[ui]}, m, counts);
  s.nx[ui] = m.px;
  s.ny[ui] = m.py;
  s.nz[ui] = m.pz;
  s.nvx[ui] = m.qx;
  s.nvy[ui] = m.qy;
  s.nvz[ui] = m.qz;
}

// A fixed particle's next state: where it is, at rest.
inline void Hold(const StateView& s, std::size_t ui) {
  s.nx[ui] = s.x[ui];
  s.ny[ui] = s.y[ui];
  s.nz[ui] = s.z[ui];
  s.nvx[ui] = 0.0;
  s.nvy[ui] = 0.0;
  s.nvz[ui] = 0.0;
}

// Pass 1 of one awake chunk.
void GatherChunk(const PassContext& ctx, const NeighbourList& list, int c, StepBuffers& buf,
                 ClampCounts& counts) {
  const StepParams& P = ctx.P;
  const StateView& s = ctx.s;
  const Chunk ch = ctx.layout.chunks[static_cast<std::size_t>(c)];
  const FaceState* faces = ctx.layout.faces.data();
  const FaceState& F = faces[ch.face];
  ContactScratch& scratch = buf.contacts[static_cast<std::size_t>(omp_get_thread_num())];
  const bool graded = s.rad != nullptr;
  const double kg = graded ? P.kg * F.scale : P.kg, cg = P.cg;  // E13 with the face's r
  const LimitFrame frame{F.n0, FaceLimits(P, s, F)};
  const bool fire = P.fire;
  // The undamped law of one radius straight from the list, here rather than inside ContactForceOf
  // so that it is inlined into this loop.
  const bool direct = !graded && !P.contact.damping();
  PlaneSums ps;
  PowerSums pw;
  double chunkDelta = 0.0;
  for (int i = ch.begin; i < ch.end; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    const double xi = s.x[ui], yi = s.y[ui], zi = s.z[ui];
    const double vxi = s.vx[ui], vyi = s.vy[ui], vzi = s.vz[ui];
    const bool fixedI = s.fixed[ui] != 0;
    ContactSum contact;
    if (!direct || fixedI || !UndampedFromList(P.contact, s, list, i, contact))
      contact = graded ? ContactForceOf<true>(P.contact, s, faces, list, i, scratch)
                       : ContactForceOf<false>(P.contact, s, faces, list, i, scratch);
    double fx = contact.fx, fy = contact.fy, fz = contact.fz;
    chunkDelta = std::max(chunkDelta, contact.maxDelta);  // max: exact in any order
    if (fixedI) {
      if (!fire) {
        Hold(s, ui);
        AddToPlane(ps, F, s.nx[ui], s.ny[ui], s.nz[ui]);
      }
      continue;
    }
    // E9-E13 traction toward the face centroid, global damping.
    fx += kg * (F.centre[0] - xi) - cg * vxi;
    fy += kg * (F.centre[1] - yi) - cg * vyi;
    fz += kg * (F.centre[2] - zi) - cg * vzi;
    if (fire) {
      buf.fx[ui] = fx;
      buf.fy[ui] = fy;
      buf.fz[ui] = fz;
      pw.Add(Xyz{fx, fy, fz}, Xyz{vxi, vyi, vzi});
      continue;
    }
    Advance(ctx, ui, frame, Xyz{fx, fy, fz}, Xyz{vxi, vyi, vzi}, ctx.damped, counts);
    AddToPlane(ps, F, s.nx[ui], s.ny[ui], s.nz[ui]);
  }
  if (fire)
    buf.power[static_cast<std::size_t>(c)] = pw;
  else
    buf.sums[static_cast<std::size_t>(c)] = ps;
  buf.chunkMax[static_cast<std::size_t>(c)] = chunkDelta;
}

// FIRE's part of pass 2 for one chunk: mixing, then the Euler step; the chunk's plane-fit sums.
void FireChunk(const PassContext& ctx, const FireController& fire, int c, StepBuffers& buf,
               ClampCounts& counts) {
  const StateView& s = ctx.s;
  const Chunk ch = ctx.layout.chunks[static_cast<std::size_t>(c)];
  const FaceState& F = ctx.layout.faces[static_cast<std::size_t>(ch.face)];
  const FireState S = fire.Of(ch.face);  // a copy: the stores below cannot alias it
  const StepSize hs = ctx.P.euler.At(S.dt, false);
  const LimitFrame frame{F.n0, FaceLimits(ctx.P, s, F)};
  PlaneSums ps;
  for (int i = ch.begin; i < ch.end; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    if (s.fixed[ui]) {
      Hold(s, ui);
    } else {
      const Xyz f{buf.fx[ui], buf.fy[ui], buf.fz[ui]};
      Advance(ctx, ui, frame, f, MixedVelocity(S, Xyz{s.vx[ui], s.vy[ui], s.vz[ui]}, f), hs, counts);
    }
    AddToPlane(ps, F, s.nx[ui], s.ny[ui], s.nz[ui]);
  }
  buf.sums[static_cast<std::size_t>(c)] = ps;
}

// The plane of the group's first face to every face of the group.
void ShareLeadPlane(const std::vector<int>& group, FaceLayout& layout) {
  const FaceState& lead = layout.faces[static_cast<std::size_t>(group.front())];
  for (std::size_t k = 1; k < group.size(); ++k) {
    FaceState& F = layout.faces[static_cast<std::size_t>(group[k])];
    for (int a = 0; a < 3; ++a) {
      F.point[a] = lead.point[a];
      F.normal[a] = lead.normal[a];
    }
  }
}

// One thread's busy time in a pass, on its own cache line.
struct alignas(64) BusyClock {
  double seconds = 0.0;
};

// Times one pass when the instrumentation is on: the region's wall time, each unit's time.
class PassClock {
 public:
  PassClock(int pass, int threads)
      : pass_(pass), threads_(threads), on_(RelaxPassTiming().enabled), busy_(on_ ? threads : 0) {
    if (on_) start_ = omp_get_wtime();
  }
  double UnitStart() const { return on_ ? omp_get_wtime() : 0.0; }
  void UnitEnd(double t0) {
    if (on_) busy_[static_cast<std::size_t>(omp_get_thread_num())].seconds += omp_get_wtime() - t0;
  }
  ~PassClock() {
    if (!on_) return;
    PassTiming& t = RelaxPassTiming();
    t.regionThreadSeconds[pass_] += (omp_get_wtime() - start_) * threads_;
    for (const BusyClock& b : busy_) t.busySeconds[pass_] += b.seconds;
    ++t.regions[pass_];
  }

 private:
  int pass_, threads_;
  bool on_;
  double start_ = 0.0;
  std::vector<BusyClock> busy_;
};

}  // namespace

PassTiming& RelaxPassTiming() {
  static PassTiming timing;
  return timing;
}

StepBuffers::StepBuffers(const StepParams& P, const FaceLayout& layout, std::size_t n)
    : sums(static_cast<std::size_t>(layout.ChunkCount())),
      chunkMax(static_cast<std::size_t>(layout.ChunkCount()), 0.0),
      groupDisp2(static_cast<std::size_t>(layout.GroupCount()), 0.0),
      contacts(static_cast<std::size_t>(P.threads)) {
  if (P.fire) {
    power.resize(static_cast<std::size_t>(layout.ChunkCount()));
    fx.assign(n, 0.0);
    fy.assign(n, 0.0);
    fz.assign(n, 0.0);
  }
}

GatherResult GatherPass(const StepParams& P, const FaceLayout& layout, const NeighbourList& list,
                        const std::vector<char>& awake, RelaxState& st, StepBuffers& buf) {
  const PassContext ctx{P, st.View(), layout, P.euler.At(P.euler.dt, P.quench)};
  const int nChunks = layout.ChunkCount();
  std::size_t clampN = 0, clampP = 0;
  ParallelErrors errors;
  {
    PassClock clock(0, P.threads);
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : clampN, clampP) num_threads(P.threads)
    for (int c = 0; c < nChunks; ++c) {
      errors.Run([&] {
        if (!awake[static_cast<std::size_t>(layout.chunks[static_cast<std::size_t>(c)].face)]) {
          if (P.fire) buf.power[static_cast<std::size_t>(c)] = PowerSums{};
          return;
        }
        const double t0 = clock.UnitStart();
        ClampCounts counts;
        GatherChunk(ctx, list, c, buf, counts);
        clampN += counts.normal;
        clampP += counts.inPlane;
        clock.UnitEnd(t0);
      });
    }
  }
  errors.Rethrow();
  GatherResult result;
  // Sleeping chunks keep the overlap measured when they fell asleep (their contacts with awake
  // particles are measured from the awake side).
  for (int c = 0; c < nChunks; ++c)
    result.maxDelta = std::max(result.maxDelta, buf.chunkMax[static_cast<std::size_t>(c)]);
  result.clamps = ClampCounts{clampN, clampP};
  return result;
}

GroupResult GroupPass(const StepParams& P, const std::vector<char>& awake, const FireController& fire,
                      RelaxState& st, FaceLayout& layout, StepBuffers& buf) {
  const PassContext ctx{P, st.View(), layout, StepSize{}};
  const int nGroups = layout.GroupCount();
  std::size_t corrections = 0, clampN = 0, clampP = 0;
  double awakeParticles = 0.0;
  ParallelErrors errors;
  PassClock clock(1, P.threads);
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : corrections, clampN, clampP, awakeParticles) \
    num_threads(P.threads)
  for (int g = 0; g < nGroups; ++g)
    errors.Run([&] {
      const std::vector<int>& group = layout.groups[static_cast<std::size_t>(g)];
      if (!awake[static_cast<std::size_t>(group.front())]) return;  // asleep: nothing moves
      const double t0 = clock.UnitStart();
      if (P.fire) {
        ClampCounts counts;
        for (int f : group)
          for (int c = layout.faces[static_cast<std::size_t>(f)].firstChunk;
               c < layout.faces[static_cast<std::size_t>(f)].endChunk; ++c)
            FireChunk(ctx, fire, c, buf, counts);
        clampN += counts.normal;
        clampP += counts.inPlane;
      }
      FitPlane(GroupSums(group, layout, buf.sums), P.turn,
               layout.faces[static_cast<std::size_t>(group.front())]);
      const FaceState& lead = layout.faces[static_cast<std::size_t>(group.front())];
      if (P.keepPlaneWithinNormalLimit &&
          KeepPlaneWithinNormalLimit(group, FaceLimits(P, ctx.s, lead).normal, ctx.s, layout))
        ++corrections;
      ShareLeadPlane(group, layout);
      double groupDisp = 0.0;
      for (int f : group) {
        const FaceState& F = layout.faces[static_cast<std::size_t>(f)];
        groupDisp = std::max(groupDisp, ProjectFace(F, layout, ctx.s));
        awakeParticles += layout.End(F) - layout.Begin(F);
      }
      buf.groupDisp2[static_cast<std::size_t>(g)] = groupDisp;
      clock.UnitEnd(t0);
    });
  errors.Rethrow();
  GroupResult result;
  for (double d2 : buf.groupDisp2) result.maxDisp2 = std::max(result.maxDisp2, d2);
  result.clamps = ClampCounts{clampN, clampP};
  result.planeCorrections = corrections;
  result.awakeParticles = awakeParticles;
  return result;
}

}  // namespace jointmesh::detail
