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

  // On several ranks (RelaxHalo): the faces this rank relaxes. Only their particles are listed,
  // only their hot chunks are looked at, and only they ask for a rebuild when they wake.
  void SetOwned(const std::vector<char>& owned) { owned_ = owned; }

  // At a check: which groups sleep from now. `chunkMax` is each chunk's largest overlap (kept
  // while it sleeps), `limit` the criterion (absolute), `diam2` the squared contact distance;
  // the faces that fall asleep get next = current and zero velocities in `st`.
  void Update(const FaceLayout& layout, const std::vector<double>& chunkMax, const NeighbourList& list,
              double limit, double diam2, RelaxState& st) {
    Apply(layout, HotFaces(layout, chunkMax, list, limit, diam2, st), st);
  }
  // Update in two parts (on several ranks, the hot faces of every rank are or-ed in between):
  // per face, whether it is hot or touches a hot chunk (of an owned face) ...
  std::vector<char> HotFaces(const FaceLayout& layout, const std::vector<double>& chunkMax,
                             const NeighbourList& list, double limit, double diam2,
                             const RelaxState& st) const;
  // ... and the groups of those faces stay awake, the others sleep.
  void Apply(const FaceLayout& layout, const std::vector<char>& keep, RelaxState& st);
  // Start of a step: the waking groups join; returns whether one of their particles has no list
  // (built while it slept), so the list must be rebuilt.
  bool WakeUp(const FaceLayout& layout);
  // What the next WakeUp will return (several ranks: known at the end of a step, so the ranks'
  // rebuild flags travel with the halo).
  bool WakeUpNeedsRebuild(const FaceLayout& layout) const;

 private:
  bool Owned(std::size_t face) const { return owned_.empty() || owned_[face]; }

  std::vector<char> awake_, waking_;
  std::vector<char> owned_;   // empty: every face
  std::vector<char> listed_;  // empty: every particle listed
  bool started_ = false;
};

}  // namespace jointmesh::detail
