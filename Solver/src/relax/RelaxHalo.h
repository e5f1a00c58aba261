// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the solver: the relaxer on several ranks (issue 15, the Paper method). The solver
// knows no MPI: RelaxExchange carries the owner rank of every face and the collectives the caller
// implements. Every rank holds every particle in the same working order and integrates only the
// faces it owns; the others' particles are read-only. At each neighbour-list build every rank's
// particles are sent to all (so the list of an owned particle is the one-rank list, bit for bit),
// and the halo is selected: the other ranks' particles in the lists of this rank's particles
// (within 2r + skin). After each step only the halo particles are exchanged. The list rebuild,
// the convergence check, FIRE's power, the sleeping faces and the progress answer are reduced,
// so every rank takes the one-rank decisions; a run on N ranks is the one-rank run bit for bit.

#include "relax/NeighbourList.h"
#include "relax/RelaxState.h"
#include "relax/RelaxStep.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace jointmesh::detail {

struct RelaxExchange {
  int rank = 0, ranks = 1;
  std::vector<int> faceOwner;  // #faces: the rank relaxing the face
  // Collectives: the element-wise sum over ranks; every rank's values concatenated in rank order.
  std::function<std::vector<double>(const std::vector<double>&)> sumAll, allGather;
  std::function<std::vector<int>(const std::vector<int>&)> allGatherInts;
};

// What the exchange cost this rank.
struct HaloFigures {
  double haloParticles = 0.0;  // particles this rank sent after the steps (sum over steps)
  double bytesSent = 0.0;      // halo and list-build exchanges, as given to the collectives
  int fullExchanges = 0;       // list builds (every owned particle sent)
};

class RelaxHalo {
 public:
  // `velocities`: the contact law reads the neighbours' velocities (contact damping on).
  RelaxHalo(const RelaxExchange& ex, const RelaxState& st, bool velocities);

  // Per face: 1 when this rank owns it.
  const std::vector<char>& OwnedFaces() const { return owned_; }
  // `awake` of the owned faces, 0 for the others.
  const std::vector<char>& Active(const std::vector<char>& awake);
  // Collective: every rank's particles to every rank (before a list build).
  void ExchangeAll(RelaxState& st);
  // Collective: the halo from the new list (`listed`: the particles with a list, null = all).
  void Select(const NeighbourList& list, const char* listed, const RelaxState& st);
  // Collective, after a step: the halo particles of the awake faces from their owners, and
  // whether any rank needs the neighbour list rebuilt before the next step (one all-reduce).
  bool ExchangeHalo(const std::vector<char>& awake, bool rebuild, RelaxState& st);
  // Collective: the chunks' largest overlap and FIRE power from their owners; returns the
  // largest overlap.
  double ReduceChunks(const FaceLayout& layout, StepBuffers& buf, bool fire);
  // Collective: whether any rank's flag is set.
  bool Any(bool flag);
  // Collective: the largest of the ranks' values.
  double Max(double value);
  // Collective: per face, whether any rank set it.
  std::vector<char> AnyPerFace(const std::vector<char>& flags);
  // Collective: the element-wise sum.
  std::vector<double> Sum(const std::vector<double>& values) { return ex_.sumAll(values); }

  const HaloFigures& Figures() const { return figures_; }

 private:
  // The values of `who`'s particles of awake faces (or all, `awake` null) for the collectives.
  void Pack(const std::vector<int>& who, const std::vector<char>* awake, const RelaxState& st,
            std::vector<double>& out) const;

  RelaxExchange ex_;
  bool velocities_;
  std::vector<char> owned_, active_;
  std::vector<std::vector<int>> ownedBy_;  // per rank: its particles (working order, ascending)
  std::vector<std::vector<int>> sendBy_;   // per rank: its halo particles (ascending)
  HaloFigures figures_;
};

}  // namespace jointmesh::detail
