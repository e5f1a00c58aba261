// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: sleeping faces (RelaxOptions::Speed::sleepingFaces, the "sleeping
// bodies" of physics engines). At a check, hot faces (a contact above the criterion), the faces
// touching them and their whole plane groups stay awake; every other group falls asleep at once
// (its next state equal to its current one, velocities zero). Groups that wake do so at the start
// of the next step, so their first step is integrated from forces computed for them.

#include "relax/NeighbourList.h"
#include "relax/RelaxState.h"

#include <cstddef>
#include <vector>

namespace jointmesh::detail {

class SleepingFaces {
 public:
  explicit SleepingFaces(int faceCount)
      : awake_(static_cast<std::size_t>(faceCount), 1), waking_(static_cast<std::size_t>(faceCount), 0) {}

  // Whether sleeping has started (the first Update).
  bool Started() const { return started_; }
  // Per face: 1 while it moves (every face before sleeping starts).
  const std::vector<char>& Awake() const { return awake_; }
  // The flags of the particles that need a neighbour list (sleeping ones compute no force), or
  // null before sleeping starts (every particle listed); refreshed from the faces' state.
  const char* Listed(const RelaxState& st);

  // At a check: which groups sleep from now. `chunkMax` is each chunk's largest overlap (kept
  // while it sleeps), `limit` the criterion (absolute), `diam2` the squared contact distance;
  // the faces that fall asleep get next = current and zero velocities in `st`.
  void Update(const FaceLayout& layout, const std::vector<double>& chunkMax, const NeighbourList& list,
              double limit, double diam2, RelaxState& st);
  // Start of a step: the waking groups join; returns whether one of their particles has no list
  // (built while it slept), so the list must be rebuilt.
  bool WakeUp(const FaceLayout& layout);

 private:
  std::vector<char> awake_, waking_;
  std::vector<char> listed_;  // empty: every particle listed
  bool started_ = false;
};

}  // namespace jointmesh::detail
