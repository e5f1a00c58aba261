// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/Fire.h"

#include <algorithm>
#include <cmath>

namespace jointmesh::detail {

bool UpdateFire(const FireSettings& settings, const PowerSums& total, FireState& S) {
  S.zero = false;
  S.keep = 1.0;
  S.toForce = 0.0;
  if (!(total.vv > 0.0)) return false;  // at rest: nothing to mix
  if (total.fv > 0.0) {
    if (++S.positiveSteps > settings.delay) {
      S.dt = std::min(S.dt * settings.increase, settings.maxTimeStep);
      S.alpha *= settings.alphaDecay;
    }
    S.keep = 1.0 - S.alpha;
    S.toForce = total.ff > 0.0 ? S.alpha * std::sqrt(total.vv / total.ff) : 0.0;
    return false;
  }
  S.positiveSteps = 0;
  S.dt = std::max(S.dt * settings.decrease, settings.minTimeStep);
  S.alpha = settings.alphaStart;
  S.zero = true;
  return true;
}

FireController::FireController(const FireSettings& settings, double dt, int faceCount)
    : settings_(settings), states_(settings.perFace ? static_cast<std::size_t>(std::max(1, faceCount)) : 1) {
  for (FireState& S : states_) {
    S.dt = dt;
    S.alpha = settings.alphaStart;
  }
}

int FireController::Update(const std::vector<PowerSums>& power, const FaceLayout& layout) {
  // The faces are nearly independent systems: with perFace one face's P <= 0 need not stop the
  // others.
  const int controllers = settings_.perFace ? static_cast<int>(layout.faces.size()) : 1;
  int restarts = 0;
  for (int g = 0; g < controllers; ++g) {
    const FaceState* face = settings_.perFace ? &layout.faces[static_cast<std::size_t>(g)] : nullptr;
    const int c0 = face != nullptr ? face->firstChunk : 0;
    const int c1 = face != nullptr ? face->endChunk : layout.ChunkCount();
    PowerSums t;
    for (int c = c0; c < c1; ++c) {
      const PowerSums& pw = power[static_cast<std::size_t>(c)];
      t.fv += pw.fv;
      t.ff += pw.ff;
      t.vv += pw.vv;
    }
    restarts += UpdateFire(settings_, t, states_[static_cast<std::size_t>(g)]);
  }
  return restarts;
}

}  // namespace jointmesh::detail
