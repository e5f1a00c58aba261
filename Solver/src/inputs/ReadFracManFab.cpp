// SPDX-License-Identifier: GPL-3.0-or-later
// FracMan ASCII .fab: sections `BEGIN NAME` ... `END NAME`.
//   FORMAT      `Key = value` lines; the counts No_Fractures, No_TessFractures, No_Nodes and
//               No_Properties are checked against the body.
//   PROPERTIES  `PropN = (Type) "Name"`, one per-fracture property a line.
//   SETS        `SetN = "Name"` (or `N = "Name"`), the names of the fracture sets.
//   FRACTURE    per fracture: a header line `id nNodes third...`, nNodes lines `i x y z`, and the
//               normal line `0 nx ny nz`.
//   TESSFRACTURE triangulated fractures: not planar polygons, refused when not empty.
// Writers disagree about the columns after nNodes in a fracture header: FracMan writes the set id
// then the property values; PorePy's reader takes the third column as the transmissivity. We read:
//   nProps + 1 columns: set id (an integer) then the properties;
//   nProps columns (nProps >= 1): the properties; when the first is an integer it is ALSO taken as
//     the set id, and one diagnostic says the column was ambiguous (so nothing is lost either way);
//   0 columns: set id 0, properties NaN (and one diagnostic when there are properties).
// Other counts are an error.
#include "core/Constants.h"
#include "inputs/TextParsing.h"
#include "jointmesh/inputs/NetworkReaders.h"

#include <Eigen/Geometry>

#include <cctype>
#include <cmath>
#include <limits>
#include <optional>

namespace jointmesh {
namespace {

using detail::LineReader;
using detail::SplitWhitespace;
using detail::Trim;
using detail::TryParseInt;
using detail::TryParseNumber;

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// `key = value`; false when there is no '='.
bool SplitKeyValue(const std::string& line, std::string& key, std::string& value) {
  const std::size_t eq = line.find('=');
  if (eq == std::string::npos) return false;
  key = Trim(line.substr(0, eq));
  value = Trim(line.substr(eq + 1));
  return !key.empty();
}

/// The text between the first pair of double quotes, or the whole value when unquoted.
std::string QuotedName(const std::string& value) {
  const std::size_t a = value.find('"');
  if (a == std::string::npos) return value;
  const std::size_t b = value.find('"', a + 1);
  return b == std::string::npos ? value.substr(a + 1) : value.substr(a + 1, b - a - 1);
}

struct Count {
  int value = 0;
  std::size_t line = 0;  // 0: not given
};

Vec3 NewellNormal(const std::vector<Vec3>& v) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) n += v[i].cross(v[(i + 1) % v.size()]);
  return n;
}

class FabParser {
 public:
  FabParser(std::istream& in, const std::string& name) : r_(in, name) {}

  NetworkFile Parse() {
    file_.format = NetworkFormat::FracManFab;
    std::string line;
    while (r_.NextContent(line)) {
      const std::vector<std::string> t = SplitWhitespace(line);
      if (t.size() != 2 || Upper(t[0]) != "BEGIN") {
        r_.Fail("expected 'BEGIN <section>', found '" + Trim(line) + "'");
      }
      const std::string section = Upper(t[1]);
      if (section == "FORMAT")
        ReadFormat();
      else if (section == "PROPERTIES")
        ReadProperties();
      else if (section == "SETS")
        ReadSets();
      else if (section == "FRACTURE")
        ReadFractures();
      else if (section == "TESSFRACTURE")
        ReadTessFractures();
      else {
        r_.Fail("unknown section '" + t[1] +
                "' (a FracMan .fab has FORMAT, PROPERTIES, SETS, FRACTURE, TESSFRACTURE)");
      }
    }
    CheckCounts();
    return std::move(file_);
  }

 private:
  /// Next content line of section `section`; false at its END line. EOF is an error.
  bool NextInSection(const std::string& section, std::string& line) {
    if (!r_.NextContent(line)) {
      detail::Fail(r_.Name(), r_.LineNumber(),
                   "end of file inside section " + section + " (no 'END " + section + "')");
    }
    const std::vector<std::string> t = SplitWhitespace(line);
    if (!t.empty() && Upper(t[0]) == "END") {
      if (t.size() != 2 || Upper(t[1]) != section) r_.Fail("'" + Trim(line) + "' inside section " + section);
      return false;
    }
    if (!t.empty() && Upper(t[0]) == "BEGIN")
      r_.Fail("'" + Trim(line) + "' inside section " + section + " (no 'END " + section + "')");
    return true;
  }

  void ReadFormat() {
    std::string line, key, value;
    while (NextInSection("FORMAT", line)) {
      if (!SplitKeyValue(line, key, value))
        r_.Fail("expected 'Key = value' in section FORMAT, found '" + Trim(line) + "'");
      const std::string k = Upper(key);
      file_.metadata[key] = value;
      if (k == "FORMAT" && Upper(value) != "ASCII")
        r_.Fail("only ASCII .fab files are supported (Format = " + value + ")");
      Count* c = k == "NO_FRACTURES"       ? &noFractures_
                 : k == "NO_TESSFRACTURES" ? &noTess_
                 : k == "NO_NODES"         ? &noNodes_
                 : k == "NO_PROPERTIES"    ? &noProperties_
                                           : nullptr;
      // Other keys (XAxis, Scale, ...) are kept in metadata; coordinates are read as they stand.
      if (c) {
        c->value = detail::ParseInt(value, r_.Name(), r_.LineNumber(), key);
        c->line = r_.LineNumber();
        if (c->value < 0) r_.Fail(key + " is negative");
      }
    }
  }

  void ReadProperties() {
    if (fracturesSeen_) r_.Fail("section PROPERTIES after section FRACTURE");
    havePropertiesSection_ = true;
    std::string line, key, value;
    while (NextInSection("PROPERTIES", line)) {
      if (!SplitKeyValue(line, key, value))
        r_.Fail("expected 'PropN = (Type) \"Name\"', found '" + Trim(line) + "'");
      std::string n =
          Trim(QuotedName(value.substr(value.find(')') == std::string::npos ? 0 : value.find(')') + 1)));
      if (n.empty()) n = key;
      if (file_.properties.count(n)) r_.Fail("property '" + n + "' declared twice");
      file_.properties[n];
      propertyNames_.push_back(n);
    }
  }

  void ReadSets() {
    std::string line, key, value;
    while (NextInSection("SETS", line)) {
      if (!SplitKeyValue(line, key, value)) r_.Fail("expected 'SetN = \"Name\"', found '" + Trim(line) + "'");
      std::string digits = key;
      if (Upper(digits).rfind("SET", 0) == 0) digits = digits.substr(3);
      int id = 0;
      if (!TryParseInt(digits, id)) r_.Fail("set key '" + key + "' has no set number");
      file_.setNames[id] = QuotedName(value);
    }
  }

  std::size_t PropertyCount() const {
    if (havePropertiesSection_) return propertyNames_.size();
    return noProperties_.line ? static_cast<std::size_t>(noProperties_.value) : 0;
  }

  void ReadFractures() {
    fracturesSeen_ = true;
    if (!havePropertiesSection_) {
      // Properties counted in FORMAT but never named: keep them as Prop1, Prop2, ...
      for (std::size_t p = propertyNames_.size(); p < PropertyCount(); ++p) {
        propertyNames_.push_back("Prop" + std::to_string(p + 1));
        file_.properties[propertyNames_.back()];
      }
      havePropertiesSection_ = true;
    }
    const std::size_t nProps = propertyNames_.size();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::string line;
    while (NextInSection("FRACTURE", line)) {
      const std::vector<std::string> h = SplitWhitespace(line);
      Joint joint;
      int nNodes = 0;
      if (h.size() < 2 || !TryParseInt(h[0], joint.id) || !TryParseInt(h[1], nNodes)) {
        r_.Fail("expected a fracture header 'id nNodes ...', found '" + Trim(line) + "'");
      }
      if (nNodes < 3) r_.Fail("fracture " + h[0] + " has " + h[1] + " nodes, a polygon needs at least 3");
      const std::size_t headerLine = r_.LineNumber();
      const std::size_t rest = h.size() - 2;
      std::vector<double> props(nProps, nan);
      auto readProps = [&](std::size_t first) {
        for (std::size_t p = 0; p < nProps; ++p) {
          props[p] = detail::ParseNumber(h[first + p], r_.Name(), headerLine,
                                         "property '" + propertyNames_[p] + "'");
        }
      };
      if (rest == nProps + 1) {
        if (!TryParseInt(h[2], joint.setId))
          r_.Fail("fracture " + h[0] + ": set id is not an integer: '" + h[2] + "'");
        readProps(3);
      } else if (rest == nProps && nProps > 0) {
        readProps(2);
        if (TryParseInt(h[2], joint.setId) && ambiguous_++ == 0) ambiguousLine_ = headerLine;
      } else if (rest == 0) {
        if (nProps > 0 && missing_++ == 0) missingLine_ = headerLine;
      } else {
        r_.Fail("fracture " + h[0] + ": " + std::to_string(rest) + " columns after nNodes, expected " +
                std::to_string(nProps + 1) + " (set id and " + std::to_string(nProps) + " properties)" +
                (nProps > 0 ? " or " + std::to_string(nProps) : std::string()));
      }
      for (int k = 0; k < nNodes; ++k) {
        if (!NextInSection("FRACTURE", line)) {
          r_.Fail("fracture " + h[0] + " declares " + h[1] + " nodes but has " + std::to_string(k));
        }
        const std::vector<std::string> v = SplitWhitespace(line);
        int index = 0;
        if (k > 0 && v.size() == 4 && TryParseInt(v[0], index) && index == 0) {
          r_.Fail("fracture " + h[0] + " declares " + h[1] + " nodes but has " + std::to_string(k) +
                  " before its normal line");
        }
        if (v.size() != 4)
          r_.Fail("fracture " + h[0] + ": a node line is 'i x y z', found '" + Trim(line) + "'");
        if (!TryParseInt(v[0], index))
          r_.Fail("fracture " + h[0] + ": node index is not an integer: '" + v[0] + "'");
        joint.vertices.emplace_back(detail::ParseNumber(v[1], r_.Name(), r_.LineNumber(), "x"),
                                    detail::ParseNumber(v[2], r_.Name(), r_.LineNumber(), "y"),
                                    detail::ParseNumber(v[3], r_.Name(), r_.LineNumber(), "z"));
      }
      if (!NextInSection("FRACTURE", line)) r_.Fail("fracture " + h[0] + " has no normal line '0 nx ny nz'");
      const std::vector<std::string> n = SplitWhitespace(line);
      int zero = -1;
      if (n.size() != 4 || !TryParseInt(n[0], zero) || zero != 0) {
        r_.Fail("fracture " + h[0] + " declares " + h[1] +
                " nodes: expected its normal line '0 nx ny nz' here, found '" + Trim(line) + "'");
      }
      const Vec3 normal(detail::ParseNumber(n[1], r_.Name(), r_.LineNumber(), "nx"),
                        detail::ParseNumber(n[2], r_.Name(), r_.LineNumber(), "ny"),
                        detail::ParseNumber(n[3], r_.Name(), r_.LineNumber(), "nz"));
      const Vec3 polygonNormal = NewellNormal(joint.vertices);
      const double c = polygonNormal.norm() > 0 && normal.norm() > 0
                           ? std::abs(polygonNormal.normalized().dot(normal.normalized()))
                           : 0.0;
      if (c < std::cos(1.0 * detail::kPi / 180.0)) {
        Note(joint.id, "line " + std::to_string(r_.LineNumber()) +
                           ": the file's normal differs by more than 1 degree from the polygon's; the "
                           "vertices are used");
      }
      for (std::size_t p = 0; p < nProps; ++p) file_.properties[propertyNames_[p]].push_back(props[p]);
      nodes_ += nNodes;
      file_.network.joints.push_back(std::move(joint));
    }
  }

  void ReadTessFractures() {
    std::string line;
    std::size_t count = 0;
    std::size_t first = 0;
    while (NextInSection("TESSFRACTURE", line)) {
      if (!first) first = r_.LineNumber();
      ++count;
    }
    if (count) {
      detail::Fail(r_.Name(), first,
                   "TESSFRACTURE (triangulated fractures) is not supported: JointMesh reads planar polygons; "
                   "export the fractures as polygons (FRACTURE section)");
    }
  }

  void Note(int jointId, const std::string& message) {
    file_.diagnostics.push_back({Severity::Warning, jointId, -1, r_.Name() + ": " + message});
  }

  void CheckCounts() {
    if (ambiguous_) {
      Note(-1, std::to_string(ambiguous_) + " fracture header(s) from line " +
                   std::to_string(ambiguousLine_) +
                   ": the column after nNodes is read both as the set id and as property '" +
                   propertyNames_[0] + "' (writers disagree about it)");
    }
    if (missing_) {
      Note(-1, std::to_string(missing_) + " fracture header(s) from line " + std::to_string(missingLine_) +
                   " give no property values: set to NaN");
    }
    const std::size_t n = file_.network.joints.size();
    if (noFractures_.line && static_cast<std::size_t>(noFractures_.value) != n) {
      detail::Fail(r_.Name(), noFractures_.line,
                   "No_Fractures = " + std::to_string(noFractures_.value) + " but the file holds " +
                       std::to_string(n) + " fractures");
    }
    if (noNodes_.line && noNodes_.value != nodes_) {
      detail::Fail(r_.Name(), noNodes_.line,
                   "No_Nodes = " + std::to_string(noNodes_.value) + " but the fractures have " +
                       std::to_string(nodes_) + " nodes");
    }
    if (noProperties_.line && noProperties_.value != static_cast<int>(propertyNames_.size())) {
      detail::Fail(r_.Name(), noProperties_.line,
                   "No_Properties = " + std::to_string(noProperties_.value) +
                       " but section PROPERTIES declares " + std::to_string(propertyNames_.size()));
    }
    if (noTess_.line && noTess_.value != 0) {
      detail::Fail(r_.Name(), noTess_.line,
                   "No_TessFractures = " + std::to_string(noTess_.value) +
                       ": TESSFRACTURE (triangulated fractures) is not supported");
    }
    if (!fracturesSeen_ && !noFractures_.line)
      detail::Fail(r_.Name(), r_.LineNumber(), "no FRACTURE section");
  }

  LineReader r_;
  NetworkFile file_;
  std::vector<std::string> propertyNames_;
  bool havePropertiesSection_ = false;
  bool fracturesSeen_ = false;
  Count noFractures_, noTess_, noNodes_, noProperties_;
  int nodes_ = 0;
  int ambiguous_ = 0, missing_ = 0;
  std::size_t ambiguousLine_ = 0, missingLine_ = 0;
};

}  // namespace

NetworkFile ReadFracManFab(std::istream& in, const std::string& name) { return FabParser(in, name).Parse(); }

}  // namespace jointmesh
