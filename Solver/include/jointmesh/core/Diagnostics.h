// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Diagnostics.h
/// @brief Messages about the input and the run: every problem names the joint(s) concerned.

#include <stdexcept>
#include <string>
#include <vector>

namespace jointmesh {

enum class Severity { Info, Warning, Error };

/// One message of a run. Joint ids are the user's ids (Joint::id), -1 when not about a joint.
struct Diagnostic {
  Severity severity = Severity::Info;
  int jointId = -1;
  int otherJointId = -1;
  std::string message;
};

/// Formats a diagnostic as one line, e.g. "error: joint 7: fewer than 3 distinct vertices".
std::string Format(const Diagnostic& d);

/// True when any diagnostic is an error.
bool HasErrors(const std::vector<Diagnostic>& diagnostics);

/// A face the Paper method's small-face rule removed: reported, like a diagnostic, so every
/// input joint is accounted for.
struct RemovedFace {
  int jointId = 0;  ///< the user's joint id
  double area = 0.0;
  std::string reason;
};

/// Thrown by the solver's entry points for input it cannot mesh; the text names the joint(s).
class JointMeshError : public std::runtime_error {
 public:
  explicit JointMeshError(const std::string& what, std::vector<Diagnostic> diagnostics = {})
      : std::runtime_error(what), Diagnostics(std::move(diagnostics)) {}
  std::vector<Diagnostic> Diagnostics;
};

}  // namespace jointmesh
