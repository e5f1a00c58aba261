// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/RelaxParticles.h"

#include "core/StallWatch.h"
#include "core/Stopwatch.h"
#include "relax/Fire.h"
#include "relax/NeighbourList.h"
#include "relax/PlaneFit.h"
#include "relax/RelaxHalo.h"
#include "relax/RelaxState.h"
#include "relax/RelaxStep.h"
#include "relax/SleepingFaces.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace jointmesh {

namespace {

using namespace detail;

// The options in absolute units (lengths from r, times from sqrt(m / k_n)).
struct Setup {
  StepParams step;
  FireSettings fire;
  double tUnit = 1.0, dt = 0.0;
  double cutoff = 0.0, rebuild2 = 0.0;  // neighbour list: cutoff, squared move that rebuilds it
  double skin = 0.0;
};

// 0 = all cores, but at most one thread per 8192 particles: below that the per-step barriers
// cost more than the work (results are the same for any count).
int ThreadCount(const RelaxOptions& o, std::size_t n) {
  return o.run.threads > 0 ? o.run.threads
                           : std::max(1, std::min(omp_get_max_threads(), static_cast<int>(n / 8192)));
}

// D_max of E13: the option, or the largest face diameter (1 for degenerate faces).
double MaxDiameter(const RelaxOptions& o, const std::vector<PlanarPolygon>& faces) {
  double dMax = o.traction.maxDiameter;
  if (!(dMax > 0.0))
    for (const PlanarPolygon& f : faces) dMax = std::max(dMax, f.Diameter());
  if (!(dMax > 0.0)) dMax = 1.0;
  return dMax;
}

Setup MakeSetup(const RelaxOptions& o, double r, double dMax, int threads) {
  Setup s;
  const double kn = o.contact.normalStiffness, mass = o.contact.mass;
  s.tUnit = std::sqrt(mass / kn);
  s.dt = o.integrator.timeStep * s.tUnit;
  const double diam = 2.0 * r;
  StepParams& P = s.step;
  P.contact = ContactLaw{kn, o.contact.normalDamping * std::sqrt(mass * kn), diam, diam * diam, 1e-9 * r, r};
  P.kg = o.traction.factor * kn * r / dMax;
  P.cg = o.contact.globalDamping * std::sqrt(kn / mass) * mass;
  const bool capped = o.integrator.maxStepDisplacement > 0.0;
  const double vcap = capped ? o.integrator.maxStepDisplacement * r / s.dt : 1e300;
  P.euler = EulerSettings{mass, s.dt, vcap * vcap, capped};
  P.quench = o.integrator.quenchVelocity;
  P.limits = MakeRangeLimits(o.limits.normalOffset, o.limits.inPlaneOffset, r, o.limits.slideAtInPlaneLimit);
  P.turn = TurnBound::Degrees(o.plane.maxNormalTurn);
  P.fire = o.integrator.kind == Integrator::Fire;
  P.keepPlaneWithinNormalLimit = o.plane.keepWithinNormalLimit;
  P.threads = threads;
  const RelaxOptions::Fire& f = o.integrator.fire;
  s.fire = FireSettings{std::max(f.maxTimeStep, o.integrator.timeStep) * s.tUnit,
                        std::min(f.minTimeStep, o.integrator.timeStep) * s.tUnit,
                        f.alphaStart,
                        f.alphaDecay,
                        f.increase,
                        f.decrease,
                        f.delay,
                        f.perFace};
  const double skin = std::max(0.05, o.speed.skin) * r;
  s.cutoff = diam + skin;
  s.skin = skin;
  s.rebuild2 = 0.25 * skin * skin;  // (skin / 2)^2
  return s;
}

// The neighbour list from the current positions (only awake particles listed once sleeping has
// started); the build positions and the groups' displacements since the build start again. On
// several ranks: every particle's position first, the halo after.
void BuildList(const Setup& setup, RelaxState& st, SleepingFaces& sleeping, NeighbourList& list,
               StepBuffers& buf, RelaxReport& report, RelaxHalo* halo) {
  const detail::Stopwatch watch;
  if (halo) halo->ExchangeAll(st);
  const char* listed = sleeping.Listed(st);
  std::fill(buf.groupDisp2.begin(), buf.groupDisp2.end(), 0.0);
  // With a radius per face, pairs within r_i + r_j + skin (cells from the largest radius).
  list.SetRadii(st.rad.empty() ? nullptr : st.rad.data(), setup.skin);
  list.Build(st.x.data(), st.y.data(), st.z.data(), st.n, setup.cutoff, setup.step.threads, listed);
  if (halo) halo->Select(list, listed, st);
  st.xb = st.x;
  st.yb = st.y;
  st.zb = st.z;
  ++report.neighbourBuilds;
  for (ContactScratch& c : buf.contacts) c.Resize(list.Longest());
  report.neighbourBuildSeconds += watch.Seconds();
}

// Traction::reliefSteps: k_g lowered when the max overlap stalls, down to its floor.
class TractionRelief {
 public:
  TractionRelief(const RelaxOptions& o, double r, double dMax, int checkInterval)
      : checks_(o.traction.reliefSteps > 0 ? std::max(1, o.traction.reliefSteps / checkInterval) : 0),
        multiplier_(o.traction.reliefMultiplier),
        floor_(o.traction.minimumFactor * o.contact.normalStiffness * r / dMax),
        watch_(checks_, 0.01) {}

  // At a check: true when it lowered kg.
  bool Lower(double maxOverlap, double& kg) {
    // (The floor with a relative margin: factor x multiplier can land an ulp above it.)
    if (checks_ == 0 || !(kg > floor_ * (1.0 + 1e-12)) || !watch_.Stalled(maxOverlap)) return false;
    kg = std::max(floor_, kg * multiplier_);
    watch_ = StallWatch(checks_, 0.01);
    return true;
  }

 private:
  int checks_;
  double multiplier_, floor_;
  StallWatch watch_;
};

using Progress = std::function<bool(double fraction, double maxOverlap)>;

// At a check (on the state before this step's update): convergence, step limit, progress, in
// that order; true = stop.
bool StopAtCheck(const RelaxOptions& o, double r, int step, double maxDelta, const Progress& progress,
                 RelaxReport& report) {
  report.maxOverlap = maxDelta / r;
  if (maxDelta < o.run.convergenceOverlap * r) {
    report.converged = true;
    return true;
  }
  if (step >= o.run.maxSteps) {
    report.stepLimitReached = true;
    return true;
  }
  if (step > 0 && progress &&
      !progress(static_cast<double>(step) / static_cast<double>(std::max(1, o.run.maxSteps)), maxDelta / r)) {
    report.aborted = true;
    return true;
  }
  return false;
}

// The faces a pass works on: the awake ones, of this rank when there are several.
const std::vector<char>& Working(RelaxHalo* halo, const SleepingFaces& sleeping) {
  return halo ? halo->Active(sleeping.Awake()) : sleeping.Awake();
}

// Several ranks: the progress answer is every rank's (any false stops them all).
Progress AgreedProgress(RelaxHalo* halo, const Progress& progress) {
  if (!halo) return progress;
  return [halo, progress](double fraction, double overlap) {
    const bool goOn = !progress || progress(fraction, overlap);
    return !halo->Any(!goOn);
  };
}

// Several ranks: the counters summed and the largest normal turn over ranks, so the report is
// the whole run's; this rank's halo figures.
void ReduceReport(RelaxHalo* halo, RelaxReport& report) {
  if (!halo) return;
  const std::vector<double> sums =
      halo->Sum({report.awakeParticleSteps, static_cast<double>(report.normalClamps),
                 static_cast<double>(report.inPlaneClamps), static_cast<double>(report.planeCorrections)});
  report.awakeParticleSteps = sums[0];
  report.normalClamps = static_cast<std::size_t>(sums[1]);
  report.inPlaneClamps = static_cast<std::size_t>(sums[2]);
  report.planeCorrections = static_cast<std::size_t>(sums[3]);
  report.maxNormalTurn = halo->Max(report.maxNormalTurn);
  report.haloParticleSteps = halo->Figures().haloParticles;
  report.bytesSent = halo->Figures().bytesSent;
}

// r of the run: Particles::radius, or with a radius per face the largest one (the neighbour
// list's cells and skin, and the unit of the overlaps, which count relative to each pair's mean).
double ReferenceRadius(const RelaxOptions& o, const Particles& particles, std::size_t nFaces) {
  const std::vector<double>& fr = o.contact.faceRadius;
  if (fr.empty()) return particles.radius;
  if (fr.size() != nFaces)
    throw std::invalid_argument("RelaxParticles: faceRadius needs one radius per face");
  double r = 0.0;
  for (double x : fr) {
    if (!(x > 0.0) || !std::isfinite(x))
      throw std::invalid_argument("RelaxParticles: radius must be positive");
    r = std::max(r, x);
  }
  return r;
}

}  // namespace

RelaxReport RelaxParticles(const std::vector<PlanarPolygon>& faces, Particles& particles,
                           const RelaxOptions& o, const Progress& userProgress,
                           const RelaxExchange* exchange) {
  RelaxReport report;
  const double r = ReferenceRadius(o, particles, faces.size());
  if (!(r > 0.0) || !std::isfinite(r)) throw std::invalid_argument("RelaxParticles: radius must be positive");
  const std::size_t n = particles.Size();
  const int nFaces = static_cast<int>(faces.size());
  for (std::size_t i = 0; i < n; ++i)
    if (particles.face[i] < 0 || particles.face[i] >= nFaces)
      throw std::invalid_argument("RelaxParticles: particle face index out of range");
  if (n == 0) return report;
  const int checkInterval = std::max(1, o.run.checkInterval);
  const bool fire = o.integrator.kind == Integrator::Fire;

  RelaxState st = MakeRelaxState(particles, fire, r);
  const double dMax = MaxDiameter(o, faces);
  Setup setup = MakeSetup(o, r, dMax, ThreadCount(o, n));
  const StepParams& P = setup.step;  // k_g changes with a traction relief
  report.tractionStiffness = P.kg;
  TractionRelief relief(o, r, dMax, checkInterval);
  FaceLayout layout = MakeFaceLayout(faces, st, o.plane.group);
  if (!o.contact.faceRadius.empty()) AssignFaceRadii(o.contact.faceRadius, r, st, layout);
  StepBuffers buf(P, layout, n);
  FireController fireControl(setup.fire, setup.dt, nFaces);
  SleepingFaces sleeping(nFaces);
  // Several ranks (zero cost with one: no halo, the one-rank calls).
  std::unique_ptr<RelaxHalo> haloOwner;
  if (exchange && exchange->ranks > 1) {
    if (exchange->faceOwner.size() != faces.size())
      throw std::invalid_argument("RelaxParticles: faceOwner needs one rank per face");
    haloOwner = std::make_unique<RelaxHalo>(*exchange, st, P.contact.damping());
    sleeping.SetOwned(haloOwner->OwnedFaces());
  }
  RelaxHalo* halo = haloOwner.get();
  const Progress progress = AgreedProgress(halo, userProgress);
  NeighbourList list;
  BuildList(setup, st, sleeping, list, buf, report, halo);
  double maxDisp2 = 0.0, dtNow = setup.dt;
  bool rebuildAgreed = false;  // several ranks: any rank's rebuild flag, from the last halo exchange

  int step = 0;
  for (;; ++step) {
    const bool woken = sleeping.Started() && sleeping.WakeUp(layout);
    if (halo ? rebuildAgreed : maxDisp2 > setup.rebuild2 || woken) {
      BuildList(setup, st, sleeping, list, buf, report, halo);
      maxDisp2 = 0.0;
    }
    const GatherResult gathered = GatherPass(P, layout, list, Working(halo, sleeping), st, buf);
    const double maxDelta = halo ? halo->ReduceChunks(layout, buf, fire) : gathered.maxDelta;
    if (step == 0) report.initialMaxOverlap = maxDelta / r;
    if (step % checkInterval == 0 || step == o.run.maxSteps) {
      if (StopAtCheck(o, r, step, maxDelta, progress, report)) break;
      if (relief.Lower(maxDelta / r, setup.step.kg)) {
        ++report.tractionReliefs;
        if (report.firstReliefStep < 0) report.firstReliefStep = step;
      }
      if (o.speed.sleepingFaces && (sleeping.Started() || maxDelta < 2.0 * o.run.convergenceOverlap * r)) {
        std::vector<char> hot =
            sleeping.HotFaces(layout, buf.chunkMax, list, o.run.convergenceOverlap * r, P.contact.diam2, st);
        if (halo) hot = halo->AnyPerFace(hot);
        sleeping.Apply(layout, hot, st);
      }
    }
    if (fire) {
      report.fireRestarts += fireControl.Update(buf.power, layout);
      dtNow = fireControl.TimeStep();
    }
    const GroupResult moved = GroupPass(P, Working(halo, sleeping), fireControl, st, layout, buf);
    report.awakeParticleSteps += moved.awakeParticles;
    report.planeCorrections += moved.planeCorrections;
    report.normalClamps += gathered.clamps.normal + moved.clamps.normal;
    report.inPlaneClamps += gathered.clamps.inPlane + moved.clamps.inPlane;
    maxDisp2 = moved.maxDisp2;
    st.Swap();
    // The awake faces' halo (all of it when the law reads velocities: sleeping zeroes them).
    if (halo) {
      const bool rebuild =
          maxDisp2 > setup.rebuild2 || (sleeping.Started() && sleeping.WakeUpNeedsRebuild(layout));
      rebuildAgreed = halo->ExchangeHalo(
          P.contact.damping() ? std::vector<char>(nFaces, 1) : sleeping.Awake(), rebuild, st);
    }
  }
  report.steps = step;
  report.finalTractionStiffness = P.kg;
  report.finalTimeStep = dtNow / setup.tUnit;
  // Every exit is at a check, which measured the returned state with a valid list: maxOverlap
  // is exact.
  report.maxNormalTurn = MaxNormalTurnDegrees(layout.faces);
  ReduceReport(halo, report);
  WriteBack(st, particles);
  return report;
}

}  // namespace jointmesh
