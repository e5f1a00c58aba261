// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/relax/RelaxOptions.h"

namespace jointmesh {

void UseMeasuredFire(RelaxOptions& o) {
  o.integrator.kind = Integrator::Fire;
  o.contact.normalDamping = 0.0;
  o.contact.globalDamping = 0.0;
  o.integrator.fire.maxTimeStep = 0.6;
  o.integrator.fire.alphaStart = 0.2;
}

}  // namespace jointmesh
