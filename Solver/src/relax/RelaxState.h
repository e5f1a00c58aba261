// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: its state as a structure of arrays in the working order (faces
// contiguous, spatially sorted inside a face), and the faces, chunks and plane groups the passes
// walk.

#include "core/Particles.h"
#include "jointmesh/geometry/PlanarPolygon.h"

#include <cstddef>
#include <vector>

namespace jointmesh::detail {

// Work is split into chunks of at most this many particles of one face. The chunking depends
// only on the face sizes, so the plane-fit sums (added chunk by chunk, in order) do not depend on
// the thread count.
constexpr int kRelaxChunk = 1024;

struct Xyz {
  double x, y, z;
};

struct Chunk {
  int begin = 0, end = 0, face = 0;
};

struct FaceState {
  double centre[3];    // x_c of E9: the polygon centroid
  double n0[3];        // initial normal (E14/E15)
  double u[3];         // in-plane axis, for the coincident-pair fallback direction
  double point[3];     // current plane: mean point
  double normal[3];    // current plane: unit normal
  double scale = 1.0;  // r_f / r_ref with a radius per face (k_g, E14, E15), 1 otherwise
  int firstChunk = 0, endChunk = 0;
};

// Raw views of the state for one pass. `next` is where the step writes: the current arrays
// themselves (FIRE) or the second buffer (damped). Taken again every step: the buffers swap.
struct StateView {
  const double *x, *y, *z, *vx, *vy, *vz;
  const double *x0, *y0, *z0;
  const double *xb, *yb, *zb;
  double *nx, *ny, *nz, *nvx, *nvy, *nvz;
  const char* fixed;
  const int* face;
  const double* rad;  // per particle radius (a radius per face), nullptr: all of radius r_ref
};

struct RelaxState {
  std::size_t n = 0;
  std::vector<double> x, y, z, vx, vy, vz;        // current
  std::vector<double> xn, yn, zn, vxn, vyn, vzn;  // next (damped integrator: written by the gather)
  std::vector<double> x0, y0, z0;                 // initial positions
  std::vector<double> xb, yb, zb;                 // positions at the last neighbour-list build
  std::vector<int> face;
  std::vector<char> fixed;
  std::vector<double> rad;            // a radius per face: each particle's; empty: one radius
  std::vector<std::size_t> original;  // working index -> input index
  // FIRE updates in place (after its gather, no pass reads another particle's state), which
  // saves six arrays of memory traffic; the damped integrator integrates inside its gather,
  // while the other particles' current state is still being read, so it writes a second buffer
  // (swapped with the current one after each step).
  bool inPlace = false;

  StateView View() {
    return StateView{x.data(),      y.data(),      z.data(),
                     vx.data(),     vy.data(),     vz.data(),
                     x0.data(),     y0.data(),     z0.data(),
                     xb.data(),     yb.data(),     zb.data(),
                     Next(x, xn),   Next(y, yn),   Next(z, zn),
                     Next(vx, vxn), Next(vy, vyn), Next(vz, vzn),
                     fixed.data(),  face.data(),   rad.empty() ? nullptr : rad.data()};
  }
  // Damped: the next state becomes the current one.
  void Swap() {
    if (inPlace) return;
    x.swap(xn);
    y.swap(yn);
    z.swap(zn);
    vx.swap(vxn);
    vy.swap(vyn);
    vz.swap(vzn);
  }

 private:
  double* Next(std::vector<double>& current, std::vector<double>& second) {
    return (inPlace ? current : second).data();
  }
};

// The faces' planes and chunks, and the E16 plane groups (faces in increasing order: the sums
// are added in that order).
struct FaceLayout {
  std::vector<FaceState> faces;
  std::vector<Chunk> chunks;
  std::vector<std::vector<int>> groups;
  std::vector<int> groupOf;  // face -> its group

  int ChunkCount() const { return static_cast<int>(chunks.size()); }
  int GroupCount() const { return static_cast<int>(groups.size()); }
  // The face's particles [Begin, End) in the working order (empty when it has none).
  int Begin(const FaceState& f) const {
    return f.firstChunk < f.endChunk ? chunks[static_cast<std::size_t>(f.firstChunk)].begin : 0;
  }
  int End(const FaceState& f) const {
    return f.firstChunk < f.endChunk ? chunks[static_cast<std::size_t>(f.endChunk - 1)].end : 0;
  }
};

// `particles` (#P, faces valid) in the working order: by face, then by a coarse 3D cell of 8 r
// (cache locality of the gather); velocities zero, x_0 and the build positions the input ones.
RelaxState MakeRelaxState(const Particles& particles, bool inPlace, double r);

// A radius per face (RelaxOptions::Contact::faceRadius, not empty): every particle's radius in
// `state` and every face's scale r_f / rRef in `layout`.
void AssignFaceRadii(const std::vector<double>& faceRadius, double rRef, RelaxState& state,
                     FaceLayout& layout);

// The faces' initial planes and the chunks of `state`. `planeGroup` (#faces entries, or empty =
// one group a face) groups faces sharing one plane: they start on their first face's plane.
// Throws JointMeshError for a planeGroup of the wrong size.
FaceLayout MakeFaceLayout(const std::vector<PlanarPolygon>& faces, const RelaxState& state,
                          const std::vector<int>& planeGroup);

// The current positions back to the input order.
void WriteBack(const RelaxState& state, Particles& particles);

}  // namespace jointmesh::detail
