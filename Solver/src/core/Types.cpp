// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/core/Types.h"

#include <limits>

namespace jointmesh {

Box Box::Empty() {
  const double inf = std::numeric_limits<double>::infinity();
  return Box{Vec3::Constant(inf), Vec3::Constant(-inf)};
}

void Box::Extend(const Vec3& p) {
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

}  // namespace jointmesh
