// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file NetworkCsv.h
/// @brief The project's CSV format: header `joint_id,set_id,vertices...`, then one joint a line,
/// `joint_id,set_id,x0,y0,z0,x1,y1,z1,...`.

#include "jointmesh/core/Types.h"

#include <iosfwd>
#include <string>

namespace jointmesh {

/// Reads a network; throws JointMeshError naming the file and line on malformed input.
JointNetwork ReadNetworkCsv(const std::string& path);
JointNetwork ReadNetworkCsv(std::istream& in, const std::string& name);

/// Writes a network with full double precision.
void WriteNetworkCsv(const JointNetwork& network, std::ostream& out);

}  // namespace jointmesh
