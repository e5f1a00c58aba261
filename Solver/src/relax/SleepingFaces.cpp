// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/SleepingFaces.h"

namespace jointmesh::detail {

const char* SleepingFaces::Listed(const RelaxState& st) {
  if (!started_ && owned_.empty()) return nullptr;
  listed_.resize(st.n);
  for (std::size_t i = 0; i < st.n; ++i) {
    const std::size_t f = static_cast<std::size_t>(st.face[i]);
    listed_[i] = awake_[f] && Owned(f);
  }
  return listed_.data();
}

std::vector<char> SleepingFaces::HotFaces(const FaceLayout& layout, const std::vector<double>& chunkMax,
                                          const NeighbourList& list, double limit, double diam2,
                                          const RelaxState& st) const {
  // Hot faces and the faces their hot chunks touch.
  std::vector<char> keep(layout.faces.size(), 0);
  for (int c = 0; c < layout.ChunkCount(); ++c) {
    if (chunkMax[static_cast<std::size_t>(c)] < limit) continue;
    const Chunk ch = layout.chunks[static_cast<std::size_t>(c)];
    if (!Owned(static_cast<std::size_t>(ch.face))) continue;  // its owner looks at it
    keep[static_cast<std::size_t>(ch.face)] = 1;
    for (int i = ch.begin; i < ch.end; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      for (int k = list.Start()[ui]; k < list.Start()[ui + 1]; ++k) {
        const std::size_t uj = static_cast<std::size_t>(list.Index()[static_cast<std::size_t>(k)]);
        const double dx = st.x[uj] - st.x[ui], dy = st.y[uj] - st.y[ui], dz = st.z[uj] - st.z[ui];
        if (dx * dx + dy * dy + dz * dz < diam2) keep[static_cast<std::size_t>(st.face[uj])] = 1;
      }
    }
  }
  return keep;
}

void SleepingFaces::Apply(const FaceLayout& layout, const std::vector<char>& keep, RelaxState& st) {
  started_ = true;
  const std::size_t nFaces = layout.faces.size();
  std::vector<char> groupKeep(layout.groups.size(), 0);
  for (std::size_t f = 0; f < nFaces; ++f)
    if (keep[f]) groupKeep[static_cast<std::size_t>(layout.groupOf[f])] = 1;
  const StateView s = st.View();
  for (std::size_t f = 0; f < nFaces; ++f) {
    const char next = groupKeep[static_cast<std::size_t>(layout.groupOf[f])];
    if (awake_[f] && !next) {
      const FaceState& F = layout.faces[f];
      for (int i = layout.Begin(F), e = layout.End(F); i < e; ++i) {
        const std::size_t ui = static_cast<std::size_t>(i);
        s.nx[ui] = st.x[ui];
        s.ny[ui] = st.y[ui];
        s.nz[ui] = st.z[ui];
        st.vx[ui] = st.vy[ui] = st.vz[ui] = 0.0;
        s.nvx[ui] = s.nvy[ui] = s.nvz[ui] = 0.0;
      }
      awake_[f] = 0;
    }
    waking_[f] = !awake_[f] && next;
  }
}

bool SleepingFaces::WakeUpNeedsRebuild(const FaceLayout& layout) const {
  for (std::size_t f = 0; f < awake_.size(); ++f) {
    const FaceState& F = layout.faces[f];
    if (waking_[f] && Owned(f) && F.firstChunk < F.endChunk && !listed_.empty() &&
        !listed_[static_cast<std::size_t>(layout.Begin(F))])
      return true;
  }
  return false;
}

bool SleepingFaces::WakeUp(const FaceLayout& layout) {
  bool rebuild = false;
  for (std::size_t f = 0; f < awake_.size(); ++f) {
    if (!waking_[f]) continue;
    awake_[f] = 1;
    waking_[f] = 0;
    const FaceState& F = layout.faces[f];
    if (Owned(f) && F.firstChunk < F.endChunk && !listed_.empty() &&
        !listed_[static_cast<std::size_t>(layout.Begin(F))])
      rebuild = true;
  }
  return rebuild;
}

}  // namespace jointmesh::detail
