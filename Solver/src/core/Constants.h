// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Constants.h
/// @brief Mathematical constants, spelt once (M_PI is not standard C++).

namespace jointmesh::detail {

constexpr double kPi = 3.14159265358979323846;

}  // namespace jointmesh::detail
