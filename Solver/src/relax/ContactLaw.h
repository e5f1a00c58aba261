// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: the contact law (E6-E8), a linear spring and a viscous damper along
// the line of centres, summed over one particle's neighbour list (gather: each particle sums its
// own contacts, so no atomics are needed and the sum order is the list's). With a radius per
// particle (StateView::rad, the Paper method's size field) the law is the same with the contact
// at ContactDistance(r_i, r_j); the uniform law is the template's other instance, unchanged.

#include "relax/GradedContact.h"
#include "relax/NeighbourList.h"
#include "relax/RelaxState.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace jointmesh::detail {

struct ContactLaw {
  double kn = 1.0;    // k_n (E6)
  double cn = 0.0;    // c_n (E7), absolute
  double diam = 0.0;  // 2 r: the contact distance
  double diam2 = 0.0;
  double tiny = 0.0;  // centres closer than this get the fallback direction (1e-9 r)
  double rRef = 0.0;  // a radius per particle: overlaps are returned as delta / r_mean * rRef
  // Without contact damping (the Paper method) the damping term is an exact zero: skipped.
  bool damping() const { return cn != 0.0; }
};

// One thread's scratch: one particle's candidate contacts (at most its list's length), and the
// force terms of the undamped law's vector loop.
struct ContactScratch {
  std::vector<int> j;
  std::vector<double> dx, dy, dz, d2, tx, ty, tz, sr;  // sr: the contact distance (a radius per particle)
  void Resize(std::size_t longest) {
    for (auto* v : {&dx, &dy, &dz, &d2, &tx, &ty, &tz, &sr}) v->resize(longest);
    j.resize(longest);
  }
};

struct ContactSum {
  double fx = 0.0, fy = 0.0, fz = 0.0, maxDelta = 0.0;
};

// Unit contact direction from i to j, (dx, dy, dz) / d. Two centres closer than `tiny` (the split
// edges of two halves of one joint start exactly on top of each other) get a deterministic
// antisymmetric one: face centroid to face centroid, or the lower face's u axis signed by index.
inline Xyz ContactDirection(const ContactLaw& law, const StateView& s, const FaceState* faces, int i, int j,
                            const Xyz& delta, double d) {
  if (d > law.tiny) {
    const double inv = 1.0 / d;
    return {delta.x * inv, delta.y * inv, delta.z * inv};
  }
  const FaceState& Fi = faces[s.face[i]];
  const FaceState& Fj = faces[s.face[j]];
  const double e[3] = {Fj.centre[0] - Fi.centre[0], Fj.centre[1] - Fi.centre[1], Fj.centre[2] - Fi.centre[2]};
  const double len = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  if (len > law.tiny) return {e[0] / len, e[1] / len, e[2] / len};
  const double* u = faces[std::min(s.face[i], s.face[j])].u;
  const double sgn = i < j ? 1.0 : -1.0;
  return {sgn * u[0], sgn * u[1], sgn * u[2]};
}

// The damped law (c_n != 0, the conforming method's default) on the m filtered contacts, one
// contact at a time; also the undamped law's path when a pair is closer than `tiny`.
template <bool Graded>
inline ContactSum DampedContacts(const ContactLaw& law, const StateView& s, const FaceState* faces, int i,
                                 int m, const ContactScratch& c) {
  const std::size_t ui = static_cast<std::size_t>(i);
  const double vxi = s.vx[ui], vyi = s.vy[ui], vzi = s.vz[ui];
  const bool contactDamping = law.damping();
  double fx = 0.0, fy = 0.0, fz = 0.0;
  for (std::size_t q = 0; q < static_cast<std::size_t>(m); ++q) {
    const int j = c.j[q];
    const std::size_t uj = static_cast<std::size_t>(j);
    const double d = std::sqrt(c.d2[q]);
    const double delta = (Graded ? c.sr[q] : law.diam) - d;
    const Xyz nrm = ContactDirection(law, s, faces, i, j, Xyz{c.dx[q], c.dy[q], c.dz[q]}, d);
    double f = -law.kn * delta;  // along n, on i
    if (contactDamping) {
      const double vrel = (s.vx[uj] - vxi) * nrm.x + (s.vy[uj] - vyi) * nrm.y + (s.vz[uj] - vzi) * nrm.z;
      f += law.cn * vrel;
    }
    fx += f * nrm.x;
    fy += f * nrm.y;
    fz += f * nrm.z;
  }
  return ContactSum{fx, fy, fz, 0.0};
}

// The undamped law (the Paper method) on the m filtered contacts: the terms -k_n delta n in a
// branch-free loop the compiler vectorises (sqrt, division; checked with -fopt-info-vec), then
// summed in the list's order in a scalar loop. A vectorised sum would change the rounding (its
// lanes add in another order); this keeps the forces bit-identical to the one-contact-at-a-time
// loop. None of the m contacts may be closer than `tiny` (the scalar path handles the fallback
// direction).
template <bool Graded>
inline ContactSum UndampedContacts(const ContactLaw& law, int m, ContactScratch& c) {
  const double diam = law.diam, kn = law.kn;
  const double* __restrict sr = c.sr.data();
  const double* __restrict dx = c.dx.data(), * __restrict dy = c.dy.data(), * __restrict dz = c.dz.data();
  const double* __restrict d2 = c.d2.data();
  double* __restrict tx = c.tx.data(), * __restrict ty = c.ty.data(), * __restrict tz = c.tz.data();
#ifdef _OPENMP
#pragma omp simd
#endif
  for (int q = 0; q < m; ++q) {
    const double d = std::sqrt(d2[q]);
    const double inv = 1.0 / d;
    const double f = -kn * ((Graded ? sr[q] : diam) - d);
    tx[q] = f * (dx[q] * inv);
    ty[q] = f * (dy[q] * inv);
    tz[q] = f * (dz[q] * inv);
  }
  double fx = 0.0, fy = 0.0, fz = 0.0;
  for (int q = 0; q < m; ++q) {
    fx += tx[q];
    fy += ty[q];
    fz += tz[q];
  }
  return ContactSum{fx, fy, fz, 0.0};
}

// The undamped law (one radius) on a free particle straight from its list, two candidates at a
// time in SSE2 (part of every x86-64, so the same instructions on any such machine; no FMA). Every
// candidate's term is computed, -k_n (2r - d) (dx / d), and masked to +0.0 when it is no contact;
// the terms are added in the list's order, so the sum is the filtered loop's bit for bit (adding
// +0.0 changes no sum that starts at +0.0). No scratch stores, no filter pass: on dfn128 the list
// holds 10.8 candidates for 4.6 contacts, and the masked pair costs less than filtering. Returns
// false (nothing to use) when a contact is closer than `tiny` (the fallback direction), or
// without SSE2.
inline bool UndampedFromList(const ContactLaw& law, const StateView& s, const NeighbourList& list, int i,
                             ContactSum& out) {
#if defined(__SSE2__)
  const std::size_t ui = static_cast<std::size_t>(i);
  const int* nb = list.Index().data();
  const double *X = s.x, *Y = s.y, *Z = s.z;
  const double xs = X[ui], ys = Y[ui], zs = Z[ui];
  const double limit2 = law.diam2, diam = law.diam, negKn = -law.kn;
  const __m128d xi = _mm_set1_pd(xs), yi = _mm_set1_pd(ys), zi = _mm_set1_pd(zs);
  const __m128d vLimit2 = _mm_set1_pd(limit2), vDiam = _mm_set1_pd(diam), vNegKn = _mm_set1_pd(negKn);
  const __m128d one = _mm_set1_pd(1.0);
  __m128d closest = vLimit2, fxy = _mm_setzero_pd();
  double fz = 0.0;
  int k = list.Start()[ui];
  const int end = list.Start()[ui + 1];
  for (; k + 1 < end; k += 2) {
    const std::size_t j0 = static_cast<std::size_t>(nb[k]), j1 = static_cast<std::size_t>(nb[k + 1]);
    const __m128d dx = _mm_sub_pd(_mm_set_pd(X[j1], X[j0]), xi);
    const __m128d dy = _mm_sub_pd(_mm_set_pd(Y[j1], Y[j0]), yi);
    const __m128d dz = _mm_sub_pd(_mm_set_pd(Z[j1], Z[j0]), zi);
    const __m128d d2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
    const __m128d in = _mm_cmplt_pd(d2, vLimit2);
    closest = _mm_min_pd(closest, d2);  // no contact is closer than limit2: the contacts' min
    const __m128d d = _mm_sqrt_pd(d2);
    const __m128d inv = _mm_div_pd(one, d);
    const __m128d f = _mm_mul_pd(vNegKn, _mm_sub_pd(vDiam, d));
    const __m128d tx = _mm_and_pd(in, _mm_mul_pd(f, _mm_mul_pd(dx, inv)));
    const __m128d ty = _mm_and_pd(in, _mm_mul_pd(f, _mm_mul_pd(dy, inv)));
    const __m128d tz = _mm_and_pd(in, _mm_mul_pd(f, _mm_mul_pd(dz, inv)));
    fxy = _mm_add_pd(fxy, _mm_unpacklo_pd(tx, ty));  // candidate k, then k + 1
    fxy = _mm_add_pd(fxy, _mm_unpackhi_pd(tx, ty));
    fz += _mm_cvtsd_f64(tz);
    fz += _mm_cvtsd_f64(_mm_unpackhi_pd(tz, tz));
  }
  double closest2 = std::min(_mm_cvtsd_f64(closest), _mm_cvtsd_f64(_mm_unpackhi_pd(closest, closest)));
  double fx = _mm_cvtsd_f64(fxy), fy = _mm_cvtsd_f64(_mm_unpackhi_pd(fxy, fxy));
  if (k < end) {  // the odd one, the same operations in scalar form
    const std::size_t j = static_cast<std::size_t>(nb[k]);
    const double dx = X[j] - xs, dy = Y[j] - ys, dz = Z[j] - zs;
    const double d2 = dx * dx + dy * dy + dz * dz;
    closest2 = std::min(closest2, d2);
    if (d2 < limit2) {
      const double d = std::sqrt(d2), inv = 1.0 / d, f = negKn * (diam - d);
      fx += f * (dx * inv);
      fy += f * (dy * inv);
      fz += f * (dz * inv);
    }
  }
  if (std::sqrt(closest2) <= law.tiny) return false;
  out = ContactSum{fx, fy, fz, closest2 < limit2 ? std::max(0.0, diam - std::sqrt(closest2)) : 0.0};
  return true;
#else
  (void)law, (void)s, (void)list, (void)i, (void)out;
  return false;
#endif
}

// Contact force on particle i, -k_n delta n + c_n ((v_j - v_i) . n) n summed in its list's order,
// and its largest overlap delta (pairs of two fixed particles left out). The list is filtered
// first, branch-free, so the loops with the sqrt and the division have no unpredictable branch;
// the sums and the max are locals returned by value, so they stay in registers (through
// references they went to memory). The largest overlap is 2r - sqrt(smallest d^2) over the pairs
// that count: sqrt and the subtraction are monotonic and correctly rounded, so it is bit for bit
// the max over the pairs' overlaps, found from the contacts' d^2 without a sqrt each. Graded (a
// radius per particle): the contacts closer than s = ContactDistance(r_i, r_j), and the largest
// overlap relative to half of it, 2 rRef (1 - d / s) = rRef delta / (s / 2).
template <bool Graded>
inline ContactSum ContactForceOf(const ContactLaw& law, const StateView& s, const FaceState* faces,
                                 const NeighbourList& list, int i, ContactScratch& c) {
  const std::size_t ui = static_cast<std::size_t>(i);
  const int* nb = list.Index().data();
  const double *X = s.x, *Y = s.y, *Z = s.z;
  const double xi = X[ui], yi = Y[ui], zi = Z[ui];
  const double limit2 = law.diam2;
  const bool fixedI = s.fixed[ui] != 0;
  const char* fixed = s.fixed;
  const double* rad = s.rad;
  const double ri = Graded ? rad[ui] : 0.0;
  if constexpr (!Graded) {
    ContactSum direct;
    if (!fixedI && !law.damping() && UndampedFromList(law, s, list, i, direct)) return direct;
  }
  int m = 0;
  for (int k = list.Start()[ui], end = list.Start()[ui + 1]; k < end; ++k) {
    const int j = nb[k];
    const std::size_t uj = static_cast<std::size_t>(j);
    const double dx = X[uj] - xi, dy = Y[uj] - yi, dz = Z[uj] - zi;
    const double d2 = dx * dx + dy * dy + dz * dz;
    const std::size_t um = static_cast<std::size_t>(m);
    c.j[um] = j;
    c.dx[um] = dx;
    c.dy[um] = dy;
    c.dz[um] = dz;
    c.d2[um] = d2;
    if constexpr (Graded) {
      const double sum = ContactDistance(ri, rad[uj]);
      c.sr[um] = sum;
      m += d2 < sum * sum;
    } else {
      m += d2 < limit2;
    }
  }
  // The closest contact, and the closest of those that count for the overlap (all of them unless
  // i is fixed).
  double closest2 = limit2, minD2 = limit2;
  for (int q = 0; q < m; ++q) closest2 = std::min(closest2, c.d2[static_cast<std::size_t>(q)]);
  if (!fixedI) {
    minD2 = closest2;
  } else {
    for (int q = 0; q < m; ++q)
      if (!fixed[c.j[static_cast<std::size_t>(q)]])
        minD2 = std::min(minD2, c.d2[static_cast<std::size_t>(q)]);
  }
  // sqrt is monotonic: no contact is closer than tiny when the closest is not.
  const bool scalar = law.damping() || std::sqrt(closest2) <= law.tiny;
  ContactSum sum =
      scalar ? DampedContacts<Graded>(law, s, faces, i, m, c) : UndampedContacts<Graded>(law, m, c);
  if constexpr (Graded) {
    double worst = 0.0;  // max of 1 - d / s over the pairs that count
    for (int q = 0; q < m; ++q) {
      const std::size_t uq = static_cast<std::size_t>(q);
      if (!fixedI || !fixed[c.j[uq]]) worst = std::max(worst, 1.0 - std::sqrt(c.d2[uq]) / c.sr[uq]);
    }
    sum.maxDelta = 2.0 * law.rRef * worst;
  } else {
    sum.maxDelta = minD2 < limit2 ? std::max(0.0, law.diam - std::sqrt(minD2)) : 0.0;
  }
  return sum;
}

// ContactForceOf for the state's radii: one radius, or one per particle (StateView::rad).
inline ContactSum ContactForce(const ContactLaw& law, const StateView& s, const FaceState* faces,
                               const NeighbourList& list, int i, ContactScratch& c) {
  return s.rad != nullptr ? ContactForceOf<true>(law, s, faces, list, i, c)
                          : ContactForceOf<false>(law, s, faces, list, i, c);
}

}  // namespace jointmesh::detail
