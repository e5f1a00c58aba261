// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper/Seeding.h"

#include "core/Constants.h"
#include "core/ParallelErrors.h"
#include "core/Random.h"

#include <omp.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace jointmesh {

namespace {

using detail::kPi;

// ceil that treats values within a relative 1e-9 above an integer as that integer, so exact
// multiples (L = 16, 2r = 0.2) are not pushed up by rounding in the division.
std::size_t TolerantCeil(double x) {
  const double c = std::ceil(x - 1e-9 * std::max(1.0, std::abs(x)));
  return c <= 0.0 ? 0 : static_cast<std::size_t>(c);
}

// The radius of face f: SeedOptions::faceRadius[f], or SeedOptions::radius.
double FaceRadius(const SeedOptions& o, std::size_t f) {
  return o.faceRadius.empty() ? o.radius : o.faceRadius[f];
}

struct FaceSeed {
  std::vector<Vec3> points;
  std::size_t boundary = 0;
  std::size_t requested = 0;
  std::size_t tries = 0;
  std::size_t fallbacks = 0;
  double minDistanceUsed = 0.0;
  std::vector<Diagnostic> warnings;
};

// A 2D cell grid of singly linked lists over the face's bounding box, for the r_min check; it
// also holds the boundary particles of other faces near the face (cross-face distance), in the
// face's plane coordinates with their squared distance from the plane.
class SeedGrid {
 public:
  SeedGrid(const Vec2& lo, const Vec2& hi, double cell, std::size_t capacity) : lo_(lo), h_(cell) {
    nx_ = std::max<long>(1, static_cast<long>(std::ceil((hi.x() - lo.x()) / h_)) + 1);
    ny_ = std::max<long>(1, static_cast<long>(std::ceil((hi.y() - lo.y()) / h_)) + 1);
    head_.assign(static_cast<std::size_t>(nx_ * ny_), -1);
    next_.reserve(capacity);
    pts_.reserve(capacity);
    h2_.reserve(capacity);
  }
  void Insert(const Vec2& q, double h2 = 0.0) {
    const std::size_t c = Cell(q);
    next_.push_back(head_[c]);
    head_[c] = static_cast<int>(pts_.size());
    pts_.push_back(q);
    h2_.push_back(h2);
  }
  bool Empty() const { return pts_.empty(); }
  // True when no stored point is closer than d in 3D (d <= cell size, so the 3 x 3 cells suffice).
  bool Clear(const Vec2& q, double d) const {
    const long cx = CellX(q), cy = CellY(q);
    const double d2 = d * d;
    for (long y = std::max(0L, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
      for (long x = std::max(0L, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x)
        for (int k = head_[static_cast<std::size_t>(y * nx_ + x)]; k >= 0;
             k = next_[static_cast<std::size_t>(k)])
          if ((pts_[static_cast<std::size_t>(k)] - q).squaredNorm() + h2_[static_cast<std::size_t>(k)] < d2)
            return false;
    return true;
  }

 private:
  long CellX(const Vec2& q) const {
    return std::clamp(static_cast<long>(std::floor((q.x() - lo_.x()) / h_)), 0L, nx_ - 1);
  }
  long CellY(const Vec2& q) const {
    return std::clamp(static_cast<long>(std::floor((q.y() - lo_.y()) / h_)), 0L, ny_ - 1);
  }
  std::size_t Cell(const Vec2& q) const { return static_cast<std::size_t>(CellY(q) * nx_ + CellX(q)); }

  Vec2 lo_;
  double h_;
  long nx_ = 1, ny_ = 1;
  std::vector<int> head_, next_;
  std::vector<Vec2> pts_;
  std::vector<double> h2_;
};

// Boundary particles of a face: n_edge points at arc length k L / n_edge from vertex 0,
// counter-clockwise, with the edge each lies on and its parameter along that edge.
struct BoundarySeed {
  std::vector<Vec2> points;
  std::vector<int> edge;
  std::vector<double> t;
};

BoundarySeed SeedBoundary(const PlanarPolygon& face, double r) {
  BoundarySeed out;
  const std::size_t nEdge = BoundaryParticleCount(face, r);
  const std::size_t nv = face.Size();
  const double perimeter = face.Perimeter();
  std::size_t edge = 0;
  double edgeStart = 0.0;
  double edgeLen = (face.vertices2d[1 % nv] - face.vertices2d[0]).norm();
  for (std::size_t k = 0; k < nEdge; ++k) {
    const double s = perimeter * static_cast<double>(k) / static_cast<double>(nEdge);
    while (s > edgeStart + edgeLen && edge + 1 < nv) {
      edgeStart += edgeLen;
      ++edge;
      edgeLen = (face.vertices2d[(edge + 1) % nv] - face.vertices2d[edge]).norm();
    }
    const Vec2& a = face.vertices2d[edge];
    const Vec2& b = face.vertices2d[(edge + 1) % nv];
    const double t = edgeLen > 0.0 ? std::clamp((s - edgeStart) / edgeLen, 0.0, 1.0) : 0.0;
    out.points.push_back(a + t * (b - a));
    out.edge.push_back(static_cast<int>(edge));
    out.t.push_back(t);
  }
  return out;
}

// The box of a face's vertices in its plane frame.
std::pair<Vec2, Vec2> Bounds2d(const PlanarPolygon& face) {
  Vec2 lo = face.vertices2d.front(), hi = lo;
  for (const Vec2& q : face.vertices2d) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return {lo, hi};
}

// Collects into `out` the boundary particles of faces other than f within d of face f's plane
// and of its bounding box (boxes first, so this is cheap for far faces).
void CollectNearbyBoundary(const std::vector<PlanarPolygon>& faces,
                           const std::vector<std::vector<Vec3>>& points,
                           const std::vector<std::pair<Vec3, Vec3>>& boxes, std::size_t f, double d,
                           SeedGrid& out) {
  const PlanarPolygon& face = faces[f];
  const auto [lo2, hi2] = Bounds2d(face);
  const Vec3 lo = boxes[f].first - Vec3::Constant(d), hi = boxes[f].second + Vec3::Constant(d);
  for (std::size_t g = 0; g < faces.size(); ++g) {
    if (g == f || (boxes[g].first.array() > hi.array()).any() || (boxes[g].second.array() < lo.array()).any())
      continue;
    for (const Vec3& p : points[g]) {
      const double h = face.plane.SignedDistance(p);
      if (std::abs(h) >= d) continue;
      const Vec2 q = face.plane.Project(p);
      if (q.x() < lo2.x() - d || q.y() < lo2.y() - d || q.x() > hi2.x() + d || q.y() > hi2.y() + d) continue;
      out.Insert(q, h * h);
    }
  }
}

// Moves the boundary particles that lie on an edge shared with another coplanar face (the chord
// of a split joint) `offset` into their own face, along the edge's inward normal.
void SeparateSharedEdges(const std::vector<PlanarPolygon>& faces, const SeedOptions& o, int threads,
                         std::vector<BoundarySeed>& seeds) {
  const std::size_t nf = faces.size();
  std::vector<Vec3> lo(nf), hi(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    lo[f] = hi[f] = faces[f].vertices.front();
    for (const Vec3& v : faces[f].vertices) {
      lo[f] = lo[f].cwiseMin(v);
      hi[f] = hi[f].cwiseMax(v);
    }
  }
  const int n = static_cast<int>(nf);
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int fi = 0; fi < n; ++fi)
    errors.Run([&] {
      const std::size_t f = static_cast<std::size_t>(fi);
      const double offset = o.sharedEdgeOffset * FaceRadius(o, f);
      const PlanarPolygon& A = faces[f];
      const double tol = 1e-9 * std::max(1.0, A.Diameter());
      const std::size_t na = A.Size();
      // Shared parameter intervals per edge of A.
      std::vector<std::vector<std::pair<double, double>>> shared(na);
      for (std::size_t g = 0; g < nf; ++g) {
        if (g == f) continue;
        if ((lo[g].array() > hi[f].array() + tol).any() || (hi[g].array() < lo[f].array() - tol).any())
          continue;
        const PlanarPolygon& B = faces[g];
        if (std::abs(A.plane.normal.dot(B.plane.normal)) < 1.0 - 1e-9) continue;
        if (std::abs(B.plane.SignedDistance(A.vertices.front())) > tol) continue;
        for (std::size_t e = 0; e < na; ++e) {
          const Vec3 a = A.vertices[e], b = A.vertices[(e + 1) % na];
          const Vec3 d = b - a;
          const double len2 = d.squaredNorm();
          if (!(len2 > 0.0)) continue;
          for (std::size_t k = 0; k < B.Size(); ++k) {
            const Vec3 c = B.vertices[k], c2 = B.vertices[(k + 1) % B.Size()];
            // Collinear: both ends of B's edge on A's edge line.
            if (d.cross(c - a).norm() > tol * std::sqrt(len2) ||
                d.cross(c2 - a).norm() > tol * std::sqrt(len2))
              continue;
            double t0 = (c - a).dot(d) / len2, t1 = (c2 - a).dot(d) / len2;
            if (t0 > t1) std::swap(t0, t1);
            t0 = std::max(t0, 0.0);
            t1 = std::min(t1, 1.0);
            if (t1 - t0 > 1e-9) shared[e].push_back({t0, t1});
          }
        }
      }
      BoundarySeed& s = seeds[f];
      auto inwardOf = [&](std::size_t e) {
        const Vec2 d = A.vertices2d[(e + 1) % na] - A.vertices2d[e];
        return Vec2(-d.y(), d.x()).normalized();  // counter-clockwise: left is inside
      };
      auto sharedAt = [&](std::size_t e, double t) {
        for (const auto& [t0, t1] : shared[e])
          if (t >= t0 - 1e-9 && t <= t1 + 1e-9) return true;
        return false;
      };
      for (std::size_t k = 0; k < s.points.size(); ++k) {
        const std::size_t e = static_cast<std::size_t>(s.edge[k]);
        // A particle on a vertex also belongs to the neighbouring edge (the chord's end points
        // are vertices of both halves: their particles coincide there).
        Vec2 dir = Vec2::Zero();
        if (sharedAt(e, s.t[k])) dir += inwardOf(e);
        if (s.t[k] < 1e-9 && sharedAt((e + na - 1) % na, 1.0)) dir += inwardOf((e + na - 1) % na);
        if (s.t[k] > 1.0 - 1e-9 && sharedAt((e + 1) % na, 0.0)) dir += inwardOf((e + 1) % na);
        if (dir.squaredNorm() > 1e-12) s.points[k] += offset * dir.normalized();
      }
    });
  errors.Rethrow();
}

FaceSeed SeedFace(const PlanarPolygon& face, int faceIndex, const SeedOptions& o,
                  const BoundarySeed& boundary, const SeedGrid* cross) {
  FaceSeed out;
  const double r = FaceRadius(o, static_cast<std::size_t>(faceIndex));
  const std::size_t nEdge = boundary.points.size();
  const std::size_t n = ParticleCount(face, r);
  out.requested = n;
  out.points.reserve(n);

  Vec2 lo = face.vertices2d.front(), hi = lo;
  for (const Vec2& q : face.vertices2d) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  double rmin = o.minDistanceFactor * r;
  SeedGrid grid(lo, hi, std::max(rmin, 0.1 * r), n);
  for (const Vec2& q : boundary.points) {
    grid.Insert(q);
    out.points.push_back(face.plane.Lift(q));
  }
  out.boundary = nEdge;
  // The cross-face distance shrinks with r_min in the fallback: E3's count comes first.
  double crossDistance = o.crossFaceDistance * r;
  auto crossClear = [&](const Vec2& q) { return cross == nullptr || cross->Clear(q, crossDistance); };

  // Per face (seed, face index), so faces seeded in parallel draw the same numbers.
  detail::Random gen(detail::SplitMix64(o.seed) ^ static_cast<std::uint64_t>(faceIndex));
  if (o.interior == SeedOptions::Interior::JitteredHexagonal && n > nEdge) {
    // Lattice spacing from the count, corrected a few times by the count of usable points.
    const std::size_t needed = n - nEdge;
    const double theta = 2.0 * kPi * gen.Uniform();
    const Vec2 e1(std::cos(theta), std::sin(theta)), e2(std::cos(theta + kPi / 3), std::sin(theta + kPi / 3));
    const double fu = gen.Uniform(), fv = gen.Uniform();
    const Vec2 centre = 0.5 * (lo + hi);
    const double half = 0.5 * (hi - lo).norm();
    const double jitter = std::max(0.0, o.latticeJitter) * r;
    auto lattice = [&](double a, std::vector<Vec2>& pts) {
      pts.clear();
      // Jitter from a generator of its own, restarted for every spacing tried, so the draws do
      // not depend on how many spacings were tried.
      detail::Random jg(detail::SplitMix64(o.seed + 0x5bd1e995u) ^ static_cast<std::uint64_t>(faceIndex));
      const long k = static_cast<long>(std::ceil(2.0 * half / a)) + 2;
      const Vec2 origin = centre + a * (fu * e1 + fv * e2);
      for (long j = -k; j <= k; ++j)
        for (long i = -k; i <= k; ++i) {
          const Vec2 base = origin + a * (static_cast<double>(i) * e1 + static_cast<double>(j) * e2);
          // Only points near the face's bounding box draw a jitter (the draws stay a function
          // of the spacing alone, so the result is reproducible).
          if (base.x() < lo.x() - jitter || base.y() < lo.y() - jitter || base.x() > hi.x() + jitter ||
              base.y() > hi.y() + jitter)
            continue;
          const double ja = 2.0 * kPi * jg.Uniform(), jr = jitter * std::sqrt(jg.Uniform());
          const Vec2 q = base + jr * Vec2(std::cos(ja), std::sin(ja));
          if (face.Contains2d(q) && grid.Clear(q, rmin) && crossClear(q)) pts.push_back(q);
        }
    };
    double a = std::sqrt(2.0 * face.Area() / (std::sqrt(3.0) * static_cast<double>(needed)));
    std::vector<Vec2> pts, best;
    for (int iter = 0; iter < 12; ++iter) {
      lattice(a, pts);
      out.tries += pts.size();
      const bool enough = pts.size() >= needed;
      if (enough && (best.size() < needed || pts.size() < best.size())) {
        best = pts;
      } else if (!enough && best.size() < needed && pts.size() > best.size()) {
        best = pts;
      }
      if (enough && pts.size() <= needed + needed / 100 + 1) break;
      // The usable count scales about as 1 / a^2; aim slightly above the count.
      const double ratio = static_cast<double>(std::max<std::size_t>(pts.size(), 1)) /
                           (static_cast<double>(needed) * 1.005 + 0.5);
      a *= std::clamp(std::sqrt(ratio), 0.9, 1.1);
      if (a < rmin + 2.0 * jitter) a = rmin + 2.0 * jitter;  // never closer than r_min
    }
    // Drop the surplus at random (partial Fisher-Yates), keep the rest in lattice order.
    if (best.size() > needed) {
      std::vector<std::size_t> idx(best.size());
      for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
      for (std::size_t i = 0; i < best.size() - needed; ++i) {
        const std::size_t j =
            i + static_cast<std::size_t>(gen.Uniform() * static_cast<double>(idx.size() - i));
        std::swap(idx[i], idx[std::min(j, idx.size() - 1)]);
      }
      std::vector<std::size_t> keep(idx.begin() + static_cast<long>(best.size() - needed), idx.end());
      std::sort(keep.begin(), keep.end());
      std::vector<Vec2> kept;
      kept.reserve(needed);
      for (std::size_t i : keep) kept.push_back(best[i]);
      best.swap(kept);
    }
    for (const Vec2& q : best)
      if (out.points.size() < n && grid.Clear(q, rmin)) {
        grid.Insert(q);
        out.points.push_back(face.plane.Lift(q));
      }
  }

  // Interior (the rest of it, for the lattice): the paper's rejection sampling, with bounded
  // tries and the r_min fallback.
  const Vec3 centre = face.Centroid();
  const double side = face.Diameter();
  int failures = 0;
  while (out.points.size() < n) {
    const Vec3 p = centre + side * Vec3(gen.Uniform() - 0.5, gen.Uniform() - 0.5, gen.Uniform() - 0.5);
    const Vec2 q = face.plane.Project(p);
    ++out.tries;
    if (face.Contains2d(q) && grid.Clear(q, rmin) && crossClear(q)) {
      grid.Insert(q);
      out.points.push_back(face.plane.Lift(q));
      failures = 0;
      continue;
    }
    if (++failures < o.maxTriesPerParticle) continue;
    failures = 0;
    rmin *= o.fallbackFactor;
    crossDistance *= o.fallbackFactor;
    ++out.fallbacks;
    if (rmin < o.minDistanceFloor * r) {
      out.warnings.push_back({Severity::Warning, -1, -1,
                              "face " + std::to_string(faceIndex) + ": placed " +
                                  std::to_string(out.points.size()) + " of " + std::to_string(n) +
                                  " particles (r_min fell below the floor " +
                                  std::to_string(o.minDistanceFloor) + " r)"});
      rmin /= o.fallbackFactor;
      crossDistance /= o.fallbackFactor;
      break;
    }
  }
  out.minDistanceUsed = rmin / r;
  if (out.fallbacks > 0 && out.warnings.empty())
    out.warnings.push_back({Severity::Warning, -1, -1,
                            "face " + std::to_string(faceIndex) + ": r_min lowered to " +
                                std::to_string(rmin / r) + " r to place all particles"});
  return out;
}

}  // namespace

std::size_t BoundaryParticleCount(const PlanarPolygon& face, double r) {
  return TolerantCeil(face.Perimeter() / (2.0 * r));
}

std::size_t ParticleCount(const PlanarPolygon& face, double r) {
  const double nEdge = static_cast<double>(BoundaryParticleCount(face, r));
  return std::max(TolerantCeil(face.Area() / (kPi * r * r) + 0.5 * nEdge), BoundaryParticleCount(face, r));
}

Particles SeedParticles(const std::vector<PlanarPolygon>& faces, const SeedOptions& options,
                        SeedReport& report) {
  if (!(options.radius > 0.0) || !std::isfinite(options.radius))
    throw std::invalid_argument("SeedParticles: radius must be positive");
  if (!options.faceRadius.empty() && options.faceRadius.size() != faces.size())
    throw std::invalid_argument("SeedParticles: faceRadius needs one radius per face");
  double largest = options.radius;
  for (double x : options.faceRadius) {
    if (!(x > 0.0) || !std::isfinite(x))
      throw std::invalid_argument("SeedParticles: radius must be positive");
    largest = std::max(largest, x);
  }
  if (!(options.fallbackFactor > 0.0 && options.fallbackFactor < 1.0))
    throw std::invalid_argument("SeedParticles: fallbackFactor must be in (0, 1)");
  std::vector<FaceSeed> seeds(faces.size());
  const int nFaces = static_cast<int>(faces.size());
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  std::vector<BoundarySeed> boundary(faces.size());
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int f = 0; f < nFaces; ++f)
    errors.Run([&] {
      boundary[static_cast<std::size_t>(f)] =
          SeedBoundary(faces[static_cast<std::size_t>(f)], FaceRadius(options, static_cast<std::size_t>(f)));
    });
  errors.Rethrow();
  if (options.sharedEdgeOffset > 0.0) SeparateSharedEdges(faces, options, threads, boundary);
  // Cross-face distance: each face gets the boundary particles of the other faces near it.
  std::vector<std::vector<Vec3>> points3(faces.size());
  std::vector<std::pair<Vec3, Vec3>> boxes(faces.size());
  const bool crossFaces = options.crossFaceDistance > 0.0;
  if (crossFaces) {
    for (std::size_t f = 0; f < faces.size(); ++f) {
      for (const Vec2& q : boundary[f].points) points3[f].push_back(faces[f].plane.Lift(q));
      Vec3 lo = faces[f].vertices.front(), hi = lo;
      for (const Vec3& v : faces[f].vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      for (const Vec3& v : points3[f]) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      boxes[f] = {lo, hi};
    }
  }
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int f = 0; f < nFaces; ++f)
    errors.Run([&] {
      const std::size_t uf = static_cast<std::size_t>(f);
      const PlanarPolygon& face = faces[uf];
      std::unique_ptr<SeedGrid> cross;
      const double crossDistance = options.crossFaceDistance * FaceRadius(options, uf);
      if (crossFaces) {
        const auto [lo2, hi2] = Bounds2d(face);
        cross = std::make_unique<SeedGrid>(lo2, hi2, crossDistance, 0);
        CollectNearbyBoundary(faces, points3, boxes, uf, crossDistance, *cross);
        if (cross->Empty()) cross.reset();
      }
      seeds[uf] = SeedFace(face, f, options, boundary[uf], cross.get());
    });
  errors.Rethrow();

  report = SeedReport{};
  report.minDistanceUsed = options.minDistanceFactor;
  Particles p;
  p.radius = options.faceRadius.empty() ? options.radius : largest;
  std::size_t total = 0;
  for (const FaceSeed& s : seeds) total += s.points.size();
  p.x.reserve(total);
  p.y.reserve(total);
  p.z.reserve(total);
  p.face.reserve(total);
  p.boundary.reserve(total);
  p.fixed.reserve(total);
  for (int f = 0; f < nFaces; ++f) {
    const FaceSeed& s = seeds[static_cast<std::size_t>(f)];
    for (std::size_t k = 0; k < s.points.size(); ++k) p.Add(s.points[k], f, k < s.boundary);
    report.requested += s.requested;
    report.placed += s.points.size();
    report.boundary += s.boundary;
    report.tries += s.tries;
    report.fallbacks += s.fallbacks;
    report.minDistanceUsed = std::min(report.minDistanceUsed, s.minDistanceUsed);
    report.warnings.insert(report.warnings.end(), s.warnings.begin(), s.warnings.end());
  }
  return p;
}

}  // namespace jointmesh
