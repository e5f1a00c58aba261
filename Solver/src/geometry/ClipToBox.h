// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file ClipToBox.h
/// @brief A planar polygon clipped to a box (the paper's boundary truncation).

#include "jointmesh/geometry/PlanarPolygon.h"

namespace jointmesh {

/// The part of `polygon` inside the closed box `box` (the paper's boundary truncation), by
/// clipping against the six box planes. Vertices inside the box are kept bit for bit; new
/// vertices lie on the box faces. Returns false when nothing of positive area is left (the
/// polygon is wholly outside or only touches the box). A non-convex polygon that the box cuts
/// into several pieces comes back as one ring joined along the box face (zero-width bridges).
bool ClipToBox(const PlanarPolygon& polygon, const Box& box, PlanarPolygon& clipped);

}  // namespace jointmesh
