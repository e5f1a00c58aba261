// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Particles.h
/// @brief The particle state shared by seeding, relaxation and triangulation: structure of
/// arrays, one entry per particle, all particles of radius `radius`.

#include "jointmesh/core/Types.h"

#include <cstddef>
#include <vector>

namespace jointmesh {

struct Particles {
  double radius = 0.0;
  std::vector<double> x, y, z;  ///< centre positions
  std::vector<int> face;        ///< index of the face the particle lives on
  std::vector<char> boundary;   ///< 1: placed on the face boundary (E2)
  std::vector<char> fixed;      ///< 1: never moved by the relaxer (conforming mode's 1D nodes)

  std::size_t Size() const { return x.size(); }
  Vec3 Position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  void Add(const Vec3& p, int faceIndex, bool onBoundary, bool isFixed = false) {
    x.push_back(p.x());
    y.push_back(p.y());
    z.push_back(p.z());
    face.push_back(faceIndex);
    boundary.push_back(onBoundary ? 1 : 0);
    fixed.push_back(isFixed ? 1 : 0);
  }
};

}  // namespace jointmesh
