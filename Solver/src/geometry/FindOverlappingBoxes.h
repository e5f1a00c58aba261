// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file FindOverlappingBoxes.h
/// @brief Candidate pairs of overlapping bounding boxes.

#include "jointmesh/core/Types.h"

#include <array>
#include <vector>

namespace jointmesh {

/// Candidate pairs (i < j) whose boxes overlap (closed boxes: touching counts), sorted, each
/// once. A uniform grid with cells about the mean box size; boxes spanning very many cells are
/// tested against every box instead. Expected time O(N + pairs) for boxes of similar size.
std::vector<std::array<int, 2>> FindOverlappingBoxes(const std::vector<Box>& boxes);

}  // namespace jointmesh
