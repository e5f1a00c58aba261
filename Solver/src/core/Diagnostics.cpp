// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/core/Diagnostics.h"

#include <algorithm>

namespace jointmesh {

std::string Format(const Diagnostic& d) {
  std::string out = d.severity == Severity::Error     ? "error: "
                    : d.severity == Severity::Warning ? "warning: "
                                                      : "";
  if (d.jointId >= 0 && d.otherJointId >= 0) {
    out += "joints " + std::to_string(d.jointId) + " and " + std::to_string(d.otherJointId) + ": ";
  } else if (d.jointId >= 0) {
    out += "joint " + std::to_string(d.jointId) + ": ";
  }
  return out + d.message;
}

bool HasErrors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace jointmesh
