// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 12's question "CGAL's 2D mesher where it does the job better": one joint with its
// constraints, meshed by our conforming path and by CGAL's Delaunay_mesher_2 with a size
// criterion from the same size field, then CGAL's Lloyd optimiser (CGAL's 2D meshing has no
// ODT; lloyd_optimize_mesh_2 is its only 2D optimiser). The joint is the z = 0 square of
// SizeField's two crossing squares (10 x 10, h = 0.5, the y axis an intersection line at h / k,
// g = 0.5); CGAL gets that joint's 1D nodes from our run (its boundary and the line, as
// constraints), so both mesh the same domain with the same fixed 1D nodes, and h(x) = min(h,
// h / k + g |x|). CGAL's criteria: every edge under h at the triangle's centroid, and the
// aspect bound 0.125 (minimum angle about 20.7 degrees). Prints nodes, seconds, radius ratio
// (mean, 1st percentile, min) overall and in the band (centroid within 0.5 of the line),
// triangles with an angle under 20 degrees, and how many Steiner points CGAL put on the
// constraints (which a network mesh could not accept: the line is shared with the other joint).
//
// usage: BenchCgalMesher [k=4] [g=0.5] [lloyd iterations=20] [scale=1]
// scale multiplies CGAL's edge bound (Delaunay refinement's edges are shorter than the bound:
// 1.3 gives about our node count).
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/lloyd_optimize_mesh_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

using namespace jointmesh;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Delaunay_mesh_vertex_base_2<K>,
                                                 CGAL::Delaunay_mesh_face_base_2<K>>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;

struct Field {
  double h, hLine, g, scale;  // scale: CGAL's edge bound is scale * h(x)
  double At(double x) const { return scale * std::min(h, hLine + g * std::abs(x)); }
};

// The size criterion of CGAL's size criteria, but against the field at the triangle's centroid:
// the base computes the squared longest edge over a bound of 1, divided here by h(centroid)^2.
class FieldCriteria : public CGAL::Delaunay_mesh_size_criteria_2<CDT> {
  using Base = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

 public:
  explicit FieldCriteria(const Field& f) : Base(0.125, 1e3), field_(f) {}
  class Is_bad : public Base::Is_bad {
   public:
    Is_bad(const Field& f, const K& traits) : Base::Is_bad(0.125, 1e3, traits), f_(f) {}
    using Base::Is_bad::operator();
    CGAL::Mesh_2::Face_badness operator()(const CDT::Face_handle& fh, Quality& q) const {
      Base::Is_bad::operator()(fh, q);  // q: (squared minimum sine, squared longest edge / 1e6)
      const double cx =
          (fh->vertex(0)->point().x() + fh->vertex(1)->point().x() + fh->vertex(2)->point().x()) / 3;
      const double h = f_.At(cx);
      q.second = q.second * 1e6 / (h * h);
      return (*this)(static_cast<const Quality&>(q));
    }

   private:
    Field f_;
  };
  Is_bad is_bad_object() const { return Is_bad(field_, this->traits); }

 private:
  Field field_;
};

struct Stats {
  std::size_t nodes = 0, triangles = 0, under20 = 0, band = 0;
  double mean = 0, p01 = 0, min = 0, bandMean = 0, bandP01 = 0;
};

double RadiusRatio(const Vec2& p, const Vec2& q, const Vec2& s) {
  const double a = (q - s).norm(), b = (s - p).norm(), c = (p - q).norm();
  return (b + c - a) * (c + a - b) * (a + b - c) / (a * b * c);
}

bool Under20(const Vec2& p, const Vec2& q, const Vec2& s) {
  const Vec2* v[3] = {&p, &q, &s};
  for (int i = 0; i < 3; ++i) {
    const Vec2 e1 = *v[(i + 1) % 3] - *v[i], e2 = *v[(i + 2) % 3] - *v[i];
    if (std::acos(std::clamp(e1.dot(e2) / (e1.norm() * e2.norm()), -1.0, 1.0)) < 20 * 3.14159265358979 / 180)
      return true;
  }
  return false;
}

Stats StatsOf(const std::vector<std::array<Vec2, 3>>& tris, std::size_t nodes) {
  Stats s;
  std::vector<double> all, band;
  for (const auto& t : tris) {
    const double q = RadiusRatio(t[0], t[1], t[2]);
    all.push_back(q);
    if (std::abs((t[0].x() + t[1].x() + t[2].x()) / 3) < 0.5) band.push_back(q);
    s.under20 += Under20(t[0], t[1], t[2]);
  }
  std::sort(all.begin(), all.end());
  std::sort(band.begin(), band.end());
  for (double q : all) s.mean += q / static_cast<double>(all.size());
  for (double q : band) s.bandMean += q / static_cast<double>(band.size());
  s.nodes = nodes;
  s.triangles = all.size();
  s.band = band.size();
  s.p01 = all[all.size() / 100];
  s.min = all.front();
  s.bandP01 = band[band.size() / 100];
  return s;
}

void Print(const char* label, const Stats& s, double seconds) {
  std::printf(
      "%-34s nodes %6zu triangles %6zu s %7.3f  q mean %.4f p01 %.4f min %.3f  <20deg %4zu  band: %zu "
      "triangles, q mean %.4f p01 %.4f\n",
      label, s.nodes, s.triangles, seconds, s.mean, s.p01, s.min, s.under20, s.band, s.bandMean, s.bandP01);
}

}  // namespace

int main(int argc, char** argv) {
  const double k = argc > 1 ? std::atof(argv[1]) : 4, g = argc > 2 ? std::atof(argv[2]) : 0.5;
  const int lloyd = argc > 3 ? std::atoi(argv[3]) : 20;
  const Field field{0.5, 0.5 / k, g, argc > 4 ? std::atof(argv[4]) : 1.0};
  JointNetwork net;
  net.joints.push_back(test::MakeJoint(1, {-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0}));
  net.joints.push_back(test::MakeJoint(2, {0, -5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5}));
  MeshOptions o;
  o.particleRadius = 0.25;
  o.numberOfThreads = 1;
  o.sizeField.intersectionRefinement = k;
  o.sizeField.gradation = g;
  const MeshResult m = MeshNetwork(net, o);
  // Joint 1's triangles and nodes (z = 0: the plane frame is x, y).
  std::vector<std::array<Vec2, 3>> ours;
  std::set<int> nodes;
  std::vector<Vec2> boundary, line;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (m.triangleJointId[t] != 1) continue;
    std::array<Vec2, 3> tri;
    for (int c = 0; c < 3; ++c) {
      const int id = m.triangles[t][static_cast<std::size_t>(c)];
      const Vec3& p = m.nodes[static_cast<std::size_t>(id)];
      tri[static_cast<std::size_t>(c)] = Vec2(p.x(), p.y());
      if (!nodes.insert(id).second) continue;
      if (std::abs(p.x()) < 1e-9) line.emplace_back(p.x(), p.y());
      if (std::abs(std::abs(p.x()) - 5) < 1e-9 || std::abs(std::abs(p.y()) - 5) < 1e-9)
        boundary.emplace_back(p.x(), p.y());
    }
    ours.push_back(tri);
  }
  std::printf(
      "two crossing squares 10 x 10, h 0.5, k %g, g %g: joint 1 has %zu boundary and %zu line nodes\n", k, g,
      boundary.size(), line.size());
  Print("ours (MeshNetwork, both joints' s)", StatsOf(ours, nodes.size()), m.report.secondsTotal);

  std::sort(boundary.begin(), boundary.end(),
            [](const Vec2& a, const Vec2& b) { return std::atan2(a.y(), a.x()) < std::atan2(b.y(), b.x()); });
  std::sort(line.begin(), line.end(), [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); });
  const auto start = std::chrono::steady_clock::now();
  CDT cdt;
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const Vec2 &a = boundary[i], &b = boundary[(i + 1) % boundary.size()];
    cdt.insert_constraint(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()));
  }
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    cdt.insert_constraint(K::Point_2(line[i].x(), line[i].y()), K::Point_2(line[i + 1].x(), line[i + 1].y()));
  const std::size_t inputVertices = cdt.number_of_vertices();
  CGAL::Delaunay_mesher_2<CDT, FieldCriteria> mesher(cdt, FieldCriteria(field));
  mesher.refine_mesh();
  const double tRefine = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t onConstraints = 0;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    const double x = v->point().x(), y = v->point().y();
    if (std::abs(x) < 1e-12 || std::abs(std::abs(x) - 5) < 1e-12 || std::abs(std::abs(y) - 5) < 1e-12)
      ++onConstraints;
  }
  const auto collect = [&] {
    std::vector<std::array<Vec2, 3>> tris;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (!f->is_in_domain()) continue;
      std::array<Vec2, 3> t;
      for (int c = 0; c < 3; ++c)
        t[static_cast<std::size_t>(c)] = Vec2(f->vertex(c)->point().x(), f->vertex(c)->point().y());
      tris.push_back(t);
    }
    return tris;
  };
  Print("CGAL Delaunay_mesher_2, field", StatsOf(collect(), cdt.number_of_vertices()), tRefine);
  std::printf("  Steiner points on the constraints: %zu\n", onConstraints - inputVertices);
  const auto t1 = std::chrono::steady_clock::now();
  CGAL::lloyd_optimize_mesh_2(cdt, CGAL::parameters::max_iteration_number = lloyd);
  const double tLloyd = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  char label[64];
  std::snprintf(label, sizeof label, "CGAL + lloyd_optimize_mesh_2 (%d it)", lloyd);
  Print(label, StatsOf(collect(), cdt.number_of_vertices()), tRefine + tLloyd);
  return 0;
}
