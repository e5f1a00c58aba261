// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: the range limits E14 (offset from x_0 along the initial normal n_0)
// and E15 (offset from x_0 across it), as clamps of a particle's new position.

#include "relax/RelaxState.h"

#include <cmath>
#include <cstddef>

namespace jointmesh::detail {

struct RangeLimits {
  double normal = 0.0;   // E14, absolute
  double inPlane = 0.0;  // E15, absolute
  bool slide = false;    // at the E15 limit, drop the outward velocity
};

// The limits in r (the options' normalOffset, inPlaneOffset) as absolute ones, clamped a hair
// inside, so the plane projection that follows cannot push a particle over them.
inline RangeLimits MakeRangeLimits(double normalOffset, double inPlaneOffset, double r, bool slide) {
  return {(1.0 - 1e-3) * normalOffset * r, (1.0 - 1e-3) * inPlaneOffset * r, slide};
}

// A particle's new position p and velocity q.
struct Motion {
  double px, py, pz, qx, qy, qz;
};

struct ClampCounts {
  std::size_t normal = 0, inPlane = 0;
};

// E14 / E15 on `m`, from x_0 = `origin` along / across n0.
inline void ApplyRangeLimits(const RangeLimits& lim, const double n0[3], const Xyz& origin, Motion& m,
                             ClampCounts& counts) {
  double ex = m.px - origin.x, ey = m.py - origin.y, ez = m.pz - origin.z;
  double en = ex * n0[0] + ey * n0[1] + ez * n0[2];
  if (std::abs(en) > lim.normal) {
    const double cut = en - std::copysign(lim.normal, en);
    m.px -= cut * n0[0];
    m.py -= cut * n0[1];
    m.pz -= cut * n0[2];
    en -= cut;
    ++counts.normal;
  }
  const double tx = ex - (ex * n0[0] + ey * n0[1] + ez * n0[2]) * n0[0];
  const double ty = ey - (ex * n0[0] + ey * n0[1] + ez * n0[2]) * n0[1];
  const double tz = ez - (ex * n0[0] + ey * n0[1] + ez * n0[2]) * n0[2];
  const double tl = std::sqrt(tx * tx + ty * ty + tz * tz);
  if (tl > lim.inPlane) {
    const double s = lim.inPlane / tl;
    m.px = origin.x + en * n0[0] + s * tx;
    m.py = origin.y + en * n0[1] + s * ty;
    m.pz = origin.z + en * n0[2] + s * tz;
    ++counts.inPlane;
    if (lim.slide) {
      // Slide along the limit: drop the outward radial velocity, so a clamped particle does not
      // keep pushing (and keep being pushed back) at the 10 r circle.
      const double vr = (m.qx * tx + m.qy * ty + m.qz * tz) / tl;
      if (vr > 0.0) {
        m.qx -= vr * tx / tl;
        m.qy -= vr * ty / tl;
        m.qz -= vr * tz / tl;
      }
    }
  }
}

}  // namespace jointmesh::detail
