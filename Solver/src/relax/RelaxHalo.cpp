// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/RelaxHalo.h"

#include <algorithm>

namespace jointmesh::detail {

RelaxHalo::RelaxHalo(const RelaxExchange& ex, const RelaxState& st, bool velocities)
    : ex_(ex),
      velocities_(velocities),
      owned_(ex.faceOwner.size(), 0),
      ownedBy_(static_cast<std::size_t>(ex.ranks)),
      sendBy_(static_cast<std::size_t>(ex.ranks)) {
  for (std::size_t f = 0; f < owned_.size(); ++f) owned_[f] = ex.faceOwner[f] == ex.rank;
  for (std::size_t i = 0; i < st.n; ++i)
    ownedBy_[static_cast<std::size_t>(ex.faceOwner[static_cast<std::size_t>(st.face[i])])].push_back(
        static_cast<int>(i));
}

const std::vector<char>& RelaxHalo::Active(const std::vector<char>& awake) {
  active_.resize(owned_.size());
  for (std::size_t f = 0; f < owned_.size(); ++f) active_[f] = awake[f] && owned_[f];
  return active_;
}

void RelaxHalo::Pack(const std::vector<int>& who, const std::vector<char>* awake, const RelaxState& st,
                     std::vector<double>& out) const {
  out.clear();
  for (int i : who) {
    const std::size_t ui = static_cast<std::size_t>(i);
    if (awake != nullptr && !(*awake)[static_cast<std::size_t>(st.face[ui])]) continue;
    out.insert(out.end(), {st.x[ui], st.y[ui], st.z[ui]});
    if (velocities_) out.insert(out.end(), {st.vx[ui], st.vy[ui], st.vz[ui]});
  }
}

namespace {

// The other ranks' blocks of `all` (rank order, each its `lists` entry filtered by `awake`) into
// the current state.
void Unpack(const std::vector<double>& all, const std::vector<std::vector<int>>& lists,
            const std::vector<char>* awake, int self, bool velocities, RelaxState& st) {
  std::size_t k = 0;
  for (std::size_t r = 0; r < lists.size(); ++r)
    for (int i : lists[r]) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (awake != nullptr && !(*awake)[static_cast<std::size_t>(st.face[ui])]) continue;
      const bool mine = static_cast<int>(r) == self;
      if (!mine) {
        st.x[ui] = all[k];
        st.y[ui] = all[k + 1];
        st.z[ui] = all[k + 2];
      }
      k += 3;
      if (!velocities) continue;
      if (!mine) {
        st.vx[ui] = all[k];
        st.vy[ui] = all[k + 1];
        st.vz[ui] = all[k + 2];
      }
      k += 3;
    }
}

}  // namespace

void RelaxHalo::ExchangeAll(RelaxState& st) {
  std::vector<double> mine;
  Pack(ownedBy_[static_cast<std::size_t>(ex_.rank)], nullptr, st, mine);
  figures_.bytesSent += 8.0 * static_cast<double>(mine.size()) * (ex_.ranks - 1);
  ++figures_.fullExchanges;
  Unpack(ex_.allGather(mine), ownedBy_, nullptr, ex_.rank, velocities_, st);
}

void RelaxHalo::Select(const NeighbourList& list, const char* listed, const RelaxState& st) {
  // The other ranks' particles in this rank's lists, then the union of every rank's.
  std::vector<char> needed(st.n, 0);
  for (int i : ownedBy_[static_cast<std::size_t>(ex_.rank)]) {
    const std::size_t ui = static_cast<std::size_t>(i);
    if (listed != nullptr && !listed[ui]) continue;
    for (int k = list.Start()[ui]; k < list.Start()[ui + 1]; ++k) {
      const int j = list.Index()[static_cast<std::size_t>(k)];
      if (ex_.faceOwner[static_cast<std::size_t>(st.face[static_cast<std::size_t>(j)])] != ex_.rank)
        needed[static_cast<std::size_t>(j)] = 1;
    }
  }
  std::vector<int> mine;
  for (std::size_t j = 0; j < st.n; ++j)
    if (needed[j]) mine.push_back(static_cast<int>(j));
  figures_.bytesSent += 4.0 * static_cast<double>(mine.size()) * (ex_.ranks - 1);
  std::fill(needed.begin(), needed.end(), 0);
  for (int j : ex_.allGatherInts(mine)) needed[static_cast<std::size_t>(j)] = 1;
  for (std::size_t r = 0; r < sendBy_.size(); ++r) {
    sendBy_[r].clear();
    for (int i : ownedBy_[r])
      if (needed[static_cast<std::size_t>(i)]) sendBy_[r].push_back(i);
  }
}

bool RelaxHalo::ExchangeHalo(const std::vector<char>& awake, bool rebuild, RelaxState& st) {
  // One sum over ranks: every halo particle's slot holds its owner's values, -0.0 from the
  // others (x + -0.0 is x for every x, signed zeros too, so the sum is exact in any order),
  // then a rebuild flag a rank.
  const std::size_t width = velocities_ ? 6 : 3;
  std::vector<double> v;
  std::size_t mine = 0;
  for (std::size_t r = 0; r < sendBy_.size(); ++r)
    for (int i : sendBy_[r]) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (!awake[static_cast<std::size_t>(st.face[ui])]) continue;
      if (static_cast<int>(r) != ex_.rank) {
        v.insert(v.end(), width, -0.0);
        continue;
      }
      ++mine;
      v.insert(v.end(), {st.x[ui], st.y[ui], st.z[ui]});
      if (velocities_) v.insert(v.end(), {st.vx[ui], st.vy[ui], st.vz[ui]});
    }
  const std::size_t flags = v.size();
  v.resize(flags + static_cast<std::size_t>(ex_.ranks), -0.0);
  v[flags + static_cast<std::size_t>(ex_.rank)] = rebuild ? 1.0 : 0.0;
  figures_.haloParticles += static_cast<double>(mine);
  figures_.bytesSent += 8.0 * static_cast<double>(v.size());
  v = ex_.sumAll(v);
  std::size_t k = 0;
  for (std::size_t r = 0; r < sendBy_.size(); ++r)
    for (int i : sendBy_[r]) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (!awake[static_cast<std::size_t>(st.face[ui])]) continue;
      if (static_cast<int>(r) != ex_.rank) {
        st.x[ui] = v[k];
        st.y[ui] = v[k + 1];
        st.z[ui] = v[k + 2];
        if (velocities_) {
          st.vx[ui] = v[k + 3];
          st.vy[ui] = v[k + 4];
          st.vz[ui] = v[k + 5];
        }
      }
      k += width;
    }
  bool any = false;
  for (std::size_t r = 0; r < static_cast<std::size_t>(ex_.ranks); ++r) any = any || v[flags + r] > 0.0;
  return any;
}

double RelaxHalo::ReduceChunks(const FaceLayout& layout, StepBuffers& buf, bool fire) {
  // Each chunk's figures come from its owner, -0.0 from the others: the sums are exact.
  const std::size_t chunks = static_cast<std::size_t>(layout.ChunkCount());
  std::vector<double> v((fire ? 4 : 1) * chunks, -0.0);  // -0.0: see ExchangeHalo
  for (std::size_t c = 0; c < chunks; ++c) {
    if (!owned_[static_cast<std::size_t>(layout.chunks[c].face)]) continue;
    v[c] = buf.chunkMax[c];
    if (!fire) continue;
    v[chunks + 3 * c] = buf.power[c].fv;
    v[chunks + 3 * c + 1] = buf.power[c].ff;
    v[chunks + 3 * c + 2] = buf.power[c].vv;
  }
  v = ex_.sumAll(v);
  double maxDelta = 0.0;
  for (std::size_t c = 0; c < chunks; ++c) {
    buf.chunkMax[c] = v[c];
    maxDelta = std::max(maxDelta, v[c]);
    if (fire) buf.power[c] = PowerSums{v[chunks + 3 * c], v[chunks + 3 * c + 1], v[chunks + 3 * c + 2]};
  }
  return maxDelta;
}

bool RelaxHalo::Any(bool flag) { return ex_.sumAll({flag ? 1.0 : 0.0})[0] > 0.0; }

double RelaxHalo::Max(double value) {
  std::vector<double> slots(static_cast<std::size_t>(ex_.ranks), 0.0);
  slots[static_cast<std::size_t>(ex_.rank)] = value;
  slots = ex_.sumAll(slots);
  return *std::max_element(slots.begin(), slots.end());
}

std::vector<char> RelaxHalo::AnyPerFace(const std::vector<char>& flags) {
  std::vector<double> v(flags.begin(), flags.end());
  v = ex_.sumAll(v);
  std::vector<char> out(v.size());
  for (std::size_t f = 0; f < v.size(); ++f) out[f] = v[f] > 0.0;
  return out;
}

}  // namespace jointmesh::detail
