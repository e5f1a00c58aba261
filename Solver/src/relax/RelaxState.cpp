// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/RelaxState.h"

#include "jointmesh/core/Diagnostics.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <string>

namespace jointmesh::detail {

namespace {

// Working index -> input index: by face, then by a coarse 3D cell of 8 r, then by input index.
std::vector<std::size_t> WorkingOrder(const Particles& particles, double r) {
  const std::size_t n = particles.Size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  Vec3 lo = particles.Position(0), hi = lo;
  for (std::size_t i = 0; i < n; ++i) {
    lo = lo.cwiseMin(particles.Position(i));
    hi = hi.cwiseMax(particles.Position(i));
  }
  const double h = 8.0 * r;
  const Vec3 ext = (hi - lo) / h;
  const long long nx = static_cast<long long>(ext.x()) + 1, ny = static_cast<long long>(ext.y()) + 1;
  std::vector<long long> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = (particles.Position(i) - lo) / h;
    key[i] = (static_cast<long long>(c.z()) * ny + static_cast<long long>(c.y())) * nx +
             static_cast<long long>(c.x());
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (particles.face[a] != particles.face[b]) return particles.face[a] < particles.face[b];
    if (key[a] != key[b]) return key[a] < key[b];
    return a < b;
  });
  return order;
}

// One group a face, or the faces of each planeGroup value, in increasing face order.
std::vector<std::vector<int>> PlaneGroups(int nFaces, const std::vector<int>& planeGroup) {
  std::vector<std::vector<int>> groups;
  if (planeGroup.empty()) {
    for (int f = 0; f < nFaces; ++f) groups.push_back({f});
    return groups;
  }
  if (planeGroup.size() != static_cast<std::size_t>(nFaces))
    throw JointMeshError("RelaxParticles: planeGroup has " + std::to_string(planeGroup.size()) +
                         " entries for " + std::to_string(nFaces) + " faces");
  std::map<int, std::size_t> index;
  for (int f = 0; f < nFaces; ++f) {
    const auto it = index.emplace(planeGroup[static_cast<std::size_t>(f)], groups.size()).first;
    if (it->second == groups.size()) groups.emplace_back();
    groups[it->second].push_back(f);
  }
  return groups;
}

}  // namespace

RelaxState MakeRelaxState(const Particles& particles, bool inPlace, double r) {
  const std::size_t n = particles.Size();
  RelaxState st;
  st.n = n;
  st.inPlace = inPlace;
  st.original = WorkingOrder(particles, r);
  const std::vector<std::size_t>& order = st.original;
  auto gather = [&](const std::vector<double>& src, std::vector<double>& dst) {
    dst.resize(n);
    for (std::size_t k = 0; k < n; ++k) dst[k] = src[order[k]];
  };
  gather(particles.x, st.x);
  gather(particles.y, st.y);
  gather(particles.z, st.z);
  st.face.resize(n);
  st.fixed.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    st.face[k] = particles.face[order[k]];
    st.fixed[k] = particles.fixed.size() == n ? particles.fixed[order[k]] : 0;
  }
  st.vx.assign(n, 0.0);
  st.vy.assign(n, 0.0);
  st.vz.assign(n, 0.0);
  if (!inPlace) {
    st.xn = st.x;
    st.yn = st.y;
    st.zn = st.z;
    st.vxn = st.vx;
    st.vyn = st.vy;
    st.vzn = st.vz;
  }
  st.x0 = st.x;
  st.y0 = st.y;
  st.z0 = st.z;
  st.xb = st.x;
  st.yb = st.y;
  st.zb = st.z;
  return st;
}

FaceLayout MakeFaceLayout(const std::vector<PlanarPolygon>& faces, const RelaxState& state,
                          const std::vector<int>& planeGroup) {
  const int nFaces = static_cast<int>(faces.size());
  FaceLayout L;
  L.faces.resize(static_cast<std::size_t>(nFaces));
  std::size_t k = 0;
  for (int f = 0; f < nFaces; ++f) {
    FaceState& F = L.faces[static_cast<std::size_t>(f)];
    const PlanarPolygon& poly = faces[static_cast<std::size_t>(f)];
    const Vec3 c = poly.Centroid();
    for (int a = 0; a < 3; ++a) {
      F.centre[a] = c[a];
      F.n0[a] = poly.plane.normal[a];
      F.u[a] = poly.plane.u[a];
      F.point[a] = c[a];
      F.normal[a] = poly.plane.normal[a];
    }
    F.firstChunk = static_cast<int>(L.chunks.size());
    const std::size_t b = k;
    while (k < state.n && state.face[k] == f) ++k;
    for (std::size_t s = b; s < k; s += kRelaxChunk)
      L.chunks.push_back({static_cast<int>(s), static_cast<int>(std::min(k, s + kRelaxChunk)), f});
    F.endChunk = static_cast<int>(L.chunks.size());
  }
  L.groups = PlaneGroups(nFaces, planeGroup);
  // Every face of a group starts on its first face's plane, so the sums of all of them share one
  // reference point.
  if (!planeGroup.empty())
    for (const std::vector<int>& g : L.groups) {
      const FaceState& lead = L.faces[static_cast<std::size_t>(g.front())];
      for (int f : g) {
        FaceState& F = L.faces[static_cast<std::size_t>(f)];
        for (int a = 0; a < 3; ++a) {
          F.point[a] = lead.point[a];
          F.normal[a] = lead.normal[a];
        }
      }
    }
  L.groupOf.assign(static_cast<std::size_t>(nFaces), 0);
  for (int g = 0; g < L.GroupCount(); ++g)
    for (int f : L.groups[static_cast<std::size_t>(g)]) L.groupOf[static_cast<std::size_t>(f)] = g;
  return L;
}

void AssignFaceRadii(const std::vector<double>& faceRadius, double rRef, RelaxState& state,
                     FaceLayout& layout) {
  state.rad.resize(state.n);
  for (std::size_t k = 0; k < state.n; ++k)
    state.rad[k] = faceRadius[static_cast<std::size_t>(state.face[k])];
  for (std::size_t f = 0; f < layout.faces.size(); ++f) layout.faces[f].scale = faceRadius[f] / rRef;
}

void WriteBack(const RelaxState& state, Particles& particles) {
  for (std::size_t k = 0; k < state.n; ++k) {
    const std::size_t i = state.original[k];
    particles.x[i] = state.x[k];
    particles.y[i] = state.y[k];
    particles.z[i] = state.z[k];
  }
}

}  // namespace jointmesh::detail
