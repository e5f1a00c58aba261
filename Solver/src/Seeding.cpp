// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/Seeding.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace jointmesh {

namespace {

// ceil that treats values within a relative 1e-9 above an integer as that integer, so exact
// multiples (L = 16, 2r = 0.2) are not pushed up by rounding in the division.
std::size_t TolerantCeil(double x) {
  const double c = std::ceil(x - 1e-9 * std::max(1.0, std::abs(x)));
  return c <= 0.0 ? 0 : static_cast<std::size_t>(c);
}

// splitmix64 finaliser: decorrelates the per-face seeds derived from (seed, face index).
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) from the top 53 bits: fixed by the standard's mt19937_64 sequence, unlike
// std::uniform_real_distribution whose mapping is implementation-defined.
double Uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

struct FaceSeed {
  std::vector<Vec3> points;
  std::size_t boundary = 0;
  std::size_t requested = 0;
  std::size_t tries = 0;
  std::size_t fallbacks = 0;
  double minDistanceUsed = 0.0;
  std::vector<Diagnostic> warnings;
};

// A 2D cell grid of singly linked lists over the face's bounding box, for the r_min check.
class SeedGrid {
 public:
  SeedGrid(const Vec2& lo, const Vec2& hi, double cell, std::size_t capacity) : lo_(lo), h_(cell) {
    nx_ = std::max<long>(1, static_cast<long>(std::ceil((hi.x() - lo.x()) / h_)) + 1);
    ny_ = std::max<long>(1, static_cast<long>(std::ceil((hi.y() - lo.y()) / h_)) + 1);
    head_.assign(static_cast<std::size_t>(nx_ * ny_), -1);
    next_.reserve(capacity);
    pts_.reserve(capacity);
  }
  void Insert(const Vec2& q) {
    const std::size_t c = Cell(q);
    next_.push_back(head_[c]);
    head_[c] = static_cast<int>(pts_.size());
    pts_.push_back(q);
  }
  // True when no stored point is closer than d (d <= cell size, so the 3 x 3 cells suffice).
  bool Clear(const Vec2& q, double d) const {
    const long cx = CellX(q), cy = CellY(q);
    const double d2 = d * d;
    for (long y = std::max(0L, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
      for (long x = std::max(0L, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x)
        for (int k = head_[static_cast<std::size_t>(y * nx_ + x)]; k >= 0;
             k = next_[static_cast<std::size_t>(k)])
          if ((pts_[static_cast<std::size_t>(k)] - q).squaredNorm() < d2) return false;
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
};

FaceSeed SeedFace(const PlanarPolygon& face, int faceIndex, const SeedOptions& o) {
  FaceSeed out;
  const double r = o.radius;
  const std::size_t nEdge = BoundaryParticleCount(face, r);
  const std::size_t n = ParticleCount(face, r);
  out.requested = n;
  out.points.reserve(n);
  const std::size_t nv = face.Size();

  Vec2 lo = face.vertices2d.front(), hi = lo;
  for (const Vec2& q : face.vertices2d) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  double rmin = o.minDistanceFactor * r;
  SeedGrid grid(lo, hi, std::max(rmin, 0.1 * r), n);

  // Boundary: n_edge points at arc length k L / n_edge from vertex 0, counter-clockwise.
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
    const Vec2 q = a + t * (b - a);
    grid.Insert(q);
    out.points.push_back(face.plane.Lift(q));
  }
  out.boundary = nEdge;

  // Interior: the paper's rejection sampling, with bounded tries and the r_min fallback.
  std::mt19937_64 gen(Mix(Mix(o.seed) ^ static_cast<std::uint64_t>(faceIndex)));
  const Vec3 centre = face.Centroid();
  const double side = face.Diameter();
  int failures = 0;
  while (out.points.size() < n) {
    const Vec3 p = centre + side * Vec3(Uniform01(gen) - 0.5, Uniform01(gen) - 0.5, Uniform01(gen) - 0.5);
    const Vec2 q = face.plane.Project(p);
    ++out.tries;
    if (face.Contains2d(q) && grid.Clear(q, rmin)) {
      grid.Insert(q);
      out.points.push_back(face.plane.Lift(q));
      failures = 0;
      continue;
    }
    if (++failures < o.maxTriesPerParticle) continue;
    failures = 0;
    rmin *= o.fallbackFactor;
    ++out.fallbacks;
    if (rmin < o.minDistanceFloor * r) {
      out.warnings.push_back({Severity::Warning, -1, -1,
                              "face " + std::to_string(faceIndex) + ": placed " +
                                  std::to_string(out.points.size()) + " of " + std::to_string(n) +
                                  " particles (r_min fell below the floor " +
                                  std::to_string(o.minDistanceFloor) + " r)"});
      rmin /= o.fallbackFactor;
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
  constexpr double kPi = 3.14159265358979323846;
  const double nEdge = static_cast<double>(BoundaryParticleCount(face, r));
  return std::max(TolerantCeil(face.Area() / (kPi * r * r) + 0.5 * nEdge), BoundaryParticleCount(face, r));
}

Particles SeedParticles(const std::vector<PlanarPolygon>& faces, const SeedOptions& options,
                        SeedReport& report) {
  if (!(options.radius > 0.0) || !std::isfinite(options.radius))
    throw std::invalid_argument("SeedParticles: radius must be positive");
  if (!(options.fallbackFactor > 0.0 && options.fallbackFactor < 1.0))
    throw std::invalid_argument("SeedParticles: fallbackFactor must be in (0, 1)");
  std::vector<FaceSeed> seeds(faces.size());
  const int nFaces = static_cast<int>(faces.size());
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int f = 0; f < nFaces; ++f)
    seeds[static_cast<std::size_t>(f)] = SeedFace(faces[static_cast<std::size_t>(f)], f, options);

  report = SeedReport{};
  report.minDistanceUsed = options.minDistanceFactor;
  Particles p;
  p.radius = options.radius;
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
