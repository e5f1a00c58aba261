// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointOptionChecks.h
 * @brief Private helper of JointMesh::Filters: the check of a filter's properties before it runs.
 *
 * A setter clamps a number to its XML range, but a NaN passes any clamp, and an enumeration's
 * setter keeps a value outside its list: RequestData checks every property with this and fails
 * with one error naming each bad property (vtkErrorMacro + return 0), before any work.
 */
#ifndef vtkJointOptionChecks_h
#define vtkJointOptionChecks_h

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>

namespace jointmesh_vtk {

class OptionChecks {
 public:
  /// A finite number in [lo, hi].
  OptionChecks& Number(const char* name, double value, double lo, double hi) {
    if (!std::isfinite(value) || value < lo || value > hi) {
      std::ostringstream s;
      s << name << " is " << value << ": it must be a finite number from " << lo << " to " << hi;
      this->Add(s.str());
    }
    return *this;
  }
  /// A finite number (any value).
  OptionChecks& Finite(const char* name, double value) {
    if (!std::isfinite(value)) {
      std::ostringstream s;
      s << name << " is " << value << ": it must be a finite number";
      this->Add(s.str());
    }
    return *this;
  }
  /// Every component finite (e.g. DomainBounds).
  OptionChecks& Finite(const char* name, const double* values, int n) {
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(values[i])) {
        std::ostringstream s;
        s << name << "[" << i << "] is " << values[i] << ": every component must be a finite number";
        this->Add(s.str());
        break;
      }
    }
    return *this;
  }
  /// An integer in [lo, hi].
  OptionChecks& Integer(const char* name, long long value, long long lo, long long hi) {
    if (value < lo || value > hi) {
      std::ostringstream s;
      s << name << " is " << value << ": it must be from " << lo << " to " << hi;
      this->Add(s.str());
    }
    return *this;
  }
  /// One of the values of an enumeration, `names` the text of each value 0, 1, ...
  OptionChecks& Enumeration(const char* name, int value, std::initializer_list<const char*> names) {
    if (value < 0 || value >= static_cast<int>(names.size())) {
      std::ostringstream s;
      s << name << " is " << value << ", not one of its values:";
      int i = 0;
      for (const char* n : names) {
        s << (i ? ", " : " ") << i << " (" << n << ")";
        ++i;
      }
      this->Add(s.str());
    }
    return *this;
  }
  bool Ok() const { return this->Errors.empty(); }
  /// "Bad property: ..." one per line.
  std::string Message() const { return this->Errors; }

 private:
  void Add(const std::string& line) { this->Errors += (this->Errors.empty() ? "" : "\n") + line; }
  std::string Errors;
};

}  // namespace jointmesh_vtk

#endif
