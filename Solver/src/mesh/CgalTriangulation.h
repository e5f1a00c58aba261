// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file CgalTriangulation.h
/// @brief The CGAL 2D triangulation types and helpers that TriangulateFaces and
/// TriangulateConstrained share (private to mesh/, one of the few places that include CGAL).

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

namespace jointmesh::detail {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;

// Vertex info: the caller's index of the point (the smallest one among duplicates).
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>>;

// Face info of the constrained triangulation: nesting level, -1 until marked.
using CFb = CGAL::Triangulation_face_base_with_info_2<int, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using CDT =
    CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, CFb>,
                                               CGAL::No_constraint_intersection_requiring_constructions_tag>;

using Triangles = std::vector<std::array<int, 3>>;

// Rotates a triangle to start at its smallest index (orientation kept).
inline std::array<int, 3> Canonical(const std::array<int, 3>& t) {
  if (t[1] < t[0] && t[1] < t[2]) return {t[1], t[2], t[0]};
  if (t[2] < t[0] && t[2] < t[1]) return {t[2], t[0], t[1]};
  return t;
}

// Canonical triangles in lexicographic order: a counting sort on the first (smallest) index,
// then a small sort within each bucket; the same order as std::sort, in linear time (the sort of
// every re-triangulation was a few percent of the conforming method on a million nodes).
inline void SortCanonical(Triangles& tris) {
  if (tris.empty()) return;
  int top = 0;
  for (auto& t : tris) {
    t = Canonical(t);
    top = std::max(top, t[0]);
  }
  std::vector<int> start(static_cast<std::size_t>(top) + 2, 0);
  for (const auto& t : tris) ++start[static_cast<std::size_t>(t[0]) + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  Triangles sorted(tris.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const auto& t : tris) sorted[static_cast<std::size_t>(fill[static_cast<std::size_t>(t[0])]++)] = t;
  }
  for (std::size_t i = 0; i + 1 < start.size(); ++i)
    if (start[i + 1] - start[i] > 1) std::sort(sorted.begin() + start[i], sorted.begin() + start[i + 1]);
  tris.swap(sorted);
}

// Inserts points one by one in spatial-sort order, so duplicates are detected and the vertex
// keeps the smallest input index whatever the sort order. Returns the vertex of every point.
template <class Tr>
std::vector<typename Tr::Vertex_handle> InsertPoints(const std::vector<Point>& pts, Tr& tr,
                                                     std::size_t& duplicates) {
  std::vector<std::size_t> order(pts.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  using Map = CGAL::Pointer_property_map<Point>::const_type;
  // From the pointer, not the vector: CGAL 5.5's make_property_map(const std::vector&) takes
  // &v[0], a reference through a null pointer when there are no points (UBSan's finding).
  CGAL::spatial_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_2<K, Map>(CGAL::make_property_map(pts.data())));
  std::vector<typename Tr::Vertex_handle> handles(pts.size());
  typename Tr::Vertex_handle hint;
  for (std::size_t k : order) {
    const std::size_t before = tr.number_of_vertices();
    typename Tr::Vertex_handle v =
        hint == typename Tr::Vertex_handle() ? tr.insert(pts[k]) : tr.insert(pts[k], hint->face());
    if (tr.number_of_vertices() == before) {
      ++duplicates;
      v->info() = std::min(v->info(), static_cast<int>(k));
    } else {
      v->info() = static_cast<int>(k);
    }
    handles[k] = v;
    hint = v;
  }
  return handles;
}

inline std::uint64_t PairKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace jointmesh::detail
