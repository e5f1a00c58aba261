// SPDX-License-Identifier: GPL-3.0-or-later
// FracMan ASCII .fab: sections `BEGIN NAME` ... `END NAME`.
//   FORMAT      `Key = value` lines; the counts No_Fractures, No_TessFractures, No_Nodes and
//               No_Properties are checked against the body.
//   PROPERTIES  `PropN = (Type) "Name"`, one per-fracture property a line.
//   SETS        `SetN = "Name"` (or `N = "Name"`), the names of the fracture sets.
//   FRACTURE    per fracture: a header line `id nNodes third...`, nNodes lines `i x y z`, and the
//               normal line `0 nx ny nz`.
//   TESSFRACTURE triangulated fractures: each triangle becomes a joint (ReadTessFractures).
//   ROCKBLOCK   (and any other section) skipped whole, with a message naming it (SkipSection).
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

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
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
        r_.Fail("expected 'BEGIN <section>', found " + detail::Quote(line));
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
      else
        SkipSection(section, section == "ROCKBLOCK");
    }
    CheckCounts();
    AssignTessIds();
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
      if (t.size() != 2 || Upper(t[1]) != section)
        r_.Fail(detail::Quote(line) + " inside section " + section);
      return false;
    }
    if (!t.empty() && Upper(t[0]) == "BEGIN")
      r_.Fail(detail::Quote(line) + " inside section " + section + " (no 'END " + section + "')");
    return true;
  }

  void ReadFormat() {
    std::string line, key, value;
    while (NextInSection("FORMAT", line)) {
      if (!SplitKeyValue(line, key, value))
        r_.Fail("expected 'Key = value' in section FORMAT, found " + detail::Quote(line));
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
        r_.Fail("expected 'PropN = (Type) \"Name\"', found " + detail::Quote(line));
      std::string n =
          Trim(QuotedName(value.substr(value.find(')') == std::string::npos ? 0 : value.find(')') + 1)));
      if (n.empty()) n = key;
      if (file_.properties.count(n)) r_.Fail("property " + detail::Quote(n) + " declared twice");
      file_.properties[n];
      propertyNames_.push_back(n);
    }
  }

  void ReadSets() {
    std::string line, key, value;
    while (NextInSection("SETS", line)) {
      if (!SplitKeyValue(line, key, value))
        r_.Fail("expected 'SetN = \"Name\"', found " + detail::Quote(line));
      std::string digits = key;
      if (Upper(digits).rfind("SET", 0) == 0) digits = digits.substr(3);
      int id = 0;
      if (!TryParseInt(digits, id)) r_.Fail("set key " + detail::Quote(key) + " has no set number");
      file_.setNames[id] = QuotedName(value);
    }
  }

  std::size_t PropertyCount() const {
    if (havePropertiesSection_) return propertyNames_.size();
    return noProperties_.line ? static_cast<std::size_t>(noProperties_.value) : 0;
  }

  void ReadFractures() {
    LockProperties();
    const std::size_t nProps = propertyNames_.size();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::string line;
    while (NextInSection("FRACTURE", line)) {
      const std::vector<std::string> h = SplitWhitespace(line);
      Joint joint;
      int nNodes = 0;
      double number = 0;
      if (h.size() < 2 || !TryParseNumber(h[0], number) || !TryParseNumber(h[1], number)) {
        r_.Fail("expected a fracture header 'id nNodes ...', found " + detail::Quote(line));
      }
      joint.id = detail::ParseInt(h[0], r_.Name(), r_.LineNumber(), "fracture id");
      nNodes = detail::ParseInt(h[1], r_.Name(), r_.LineNumber(), "nNodes");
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
          r_.Fail("fracture " + h[0] + ": set id is not an integer: " + detail::Quote(h[2]));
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
          r_.Fail("fracture " + h[0] + ": a node line is 'i x y z', found " + detail::Quote(line));
        if (!TryParseInt(v[0], index))
          r_.Fail("fracture " + h[0] + ": node index is not an integer: " + detail::Quote(v[0]));
        joint.vertices.emplace_back(detail::ParseNumber(v[1], r_.Name(), r_.LineNumber(), "x"),
                                    detail::ParseNumber(v[2], r_.Name(), r_.LineNumber(), "y"),
                                    detail::ParseNumber(v[3], r_.Name(), r_.LineNumber(), "z"));
      }
      if (!NextInSection("FRACTURE", line)) r_.Fail("fracture " + h[0] + " has no normal line '0 nx ny nz'");
      const std::vector<std::string> n = SplitWhitespace(line);
      int zero = -1;
      if (n.size() != 4 || !TryParseInt(n[0], zero) || zero != 0) {
        r_.Fail("fracture " + h[0] + " declares " + h[1] +
                " nodes: expected its normal line '0 nx ny nz' here, found " + detail::Quote(line));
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
      nodes_ += nNodes;
      AddJoint(std::move(joint), props, -1);
    }
  }

  /// TESSFRACTURE: per fracture a header `id nNodes nFaces [set [properties...]]`, nNodes lines
  /// `i x y z`, nFaces lines `i n1 n2 n3 [...]` (a triangle through the nodes numbered n1, n2,
  /// n3 by their `i`). Each triangle becomes a joint (a planar polygon) of the fracture's set and
  /// properties; their ids follow the largest FRACTURE id (AssignTessIds), the fracture's own id
  /// is the per-joint property TessFractureId.
  void ReadTessFractures() {
    LockProperties();
    const std::size_t nProps = propertyNames_.size();
    std::string line;
    while (NextInSection("TESSFRACTURE", line)) {
      const std::vector<std::string> h = SplitWhitespace(line);
      if (h.size() < 3) {
        r_.Fail("expected a tessellated fracture header 'id nNodes nFaces [set ...]', found " +
                detail::Quote(line));
      }
      const std::size_t headerLine = r_.LineNumber();
      const int id = detail::ParseInt(h[0], r_.Name(), headerLine, "tessellated fracture id");
      const int nNodes = detail::ParseInt(h[1], r_.Name(), headerLine, "nNodes");
      const int nFaces = detail::ParseInt(h[2], r_.Name(), headerLine, "nFaces");
      const std::string what = "tessellated fracture " + std::to_string(id);
      if (nNodes < 3 || nFaces < 1) r_.Fail(what + " needs at least 3 nodes and 1 face");
      int setId = 0;
      if (h.size() > 3) setId = detail::ParseInt(h[3], r_.Name(), headerLine, what + ": set id");
      std::vector<double> props(nProps, std::numeric_limits<double>::quiet_NaN());
      if (h.size() > 4 && h.size() != 4 + nProps) {
        r_.Fail(what + ": " + std::to_string(h.size() - 3) +
                " columns after nFaces, expected 1 (set id) or " + std::to_string(nProps + 1) +
                " (set id and " + std::to_string(nProps) + " properties)");
      }
      for (std::size_t p = 0; p < nProps && h.size() > 4; ++p) {
        props[p] =
            detail::ParseNumber(h[4 + p], r_.Name(), headerLine, "property '" + propertyNames_[p] + "'");
      }
      // Node numbers to coordinates, read line by line: nothing is sized from the counts.
      std::map<int, Vec3> nodes;
      for (int k = 0; k < nNodes; ++k) {
        if (!NextInSection("TESSFRACTURE", line))
          r_.Fail(what + " declares " + std::to_string(nNodes) + " nodes but has " + std::to_string(k));
        const std::vector<std::string> v = SplitWhitespace(line);
        if (v.size() != 4) r_.Fail(what + ": a node line is 'i x y z', found " + detail::Quote(line));
        const int index = detail::ParseInt(v[0], r_.Name(), r_.LineNumber(), "node index");
        if (!nodes
                 .emplace(index, Vec3(detail::ParseNumber(v[1], r_.Name(), r_.LineNumber(), "x"),
                                      detail::ParseNumber(v[2], r_.Name(), r_.LineNumber(), "y"),
                                      detail::ParseNumber(v[3], r_.Name(), r_.LineNumber(), "z")))
                 .second)
          r_.Fail(what + ": node " + std::to_string(index) + " given twice");
      }
      for (int k = 0; k < nFaces; ++k) {
        if (!NextInSection("TESSFRACTURE", line))
          r_.Fail(what + " declares " + std::to_string(nFaces) + " faces but has " + std::to_string(k));
        const std::vector<std::string> f = SplitWhitespace(line);
        if (f.size() < 4) r_.Fail(what + ": a face line is 'i n1 n2 n3 [...]', found " + detail::Quote(line));
        Joint joint;
        joint.setId = setId;
        for (std::size_t c = 1; c <= 3; ++c) {
          const int n = detail::ParseInt(f[c], r_.Name(), r_.LineNumber(), "face node");
          const auto it = nodes.find(n);
          if (it == nodes.end())
            r_.Fail(what + ": face node " + std::to_string(n) + " is not one of its nodes");
          joint.vertices.push_back(it->second);
        }
        if (f.size() > 4 && faceColumns_++ == 0) faceColumnsLine_ = r_.LineNumber();
        AddJoint(std::move(joint), props, id);
      }
      ++tessFractures_;
      tessNodes_ += nNodes;
    }
  }

  /// Sections the format defines that hold nothing JointMesh meshes (ROCKBLOCK: the rock blocks
  /// FracMan writes, counted by No_RockBlocks), and sections of later FracMan versions: skipped
  /// whole, with an Info (a known section) or a Warning (an unknown one) naming it.
  void SkipSection(const std::string& section, bool known) {
    const std::size_t begin = r_.LineNumber();
    std::string line;
    std::size_t lines = 0;
    while (NextInSection(section, line)) ++lines;
    file_.diagnostics.push_back({known ? Severity::Info : Severity::Warning, -1, -1,
                                 r_.Name() + ":" + std::to_string(begin) + ": section " + section +
                                     " skipped (" + std::to_string(lines) + " lines): " +
                                     (known ? "it holds no fractures"
                                            : "not a section JointMesh knows (FORMAT, PROPERTIES, SETS, "
                                              "FRACTURE, TESSFRACTURE, ROCKBLOCK)")});
  }

  /// The property columns are fixed once fractures are read: counted in FORMAT but never named,
  /// they are kept as Prop1, Prop2, ...
  void LockProperties() {
    fracturesSeen_ = true;
    if (havePropertiesSection_) return;
    for (std::size_t p = propertyNames_.size(); p < PropertyCount(); ++p) {
      propertyNames_.push_back("Prop" + std::to_string(p + 1));
      file_.properties[propertyNames_.back()];
    }
    havePropertiesSection_ = true;
  }

  /// Appends a joint with its property values; `tessId` is its TESSFRACTURE's id (-1: a FRACTURE).
  void AddJoint(Joint joint, const std::vector<double>& props, int tessId) {
    for (std::size_t p = 0; p < propertyNames_.size(); ++p)
      file_.properties[propertyNames_[p]].push_back(props[p]);
    tessIds_.push_back(tessId);
    if (tessId < 0 && joint.id > maxFractureId_) maxFractureId_ = joint.id;
    file_.network.joints.push_back(std::move(joint));
  }

  /// Ids of the triangles of tessellated fractures: after the largest FRACTURE id, in file order.
  void AssignTessIds() {
    if (!tessFractures_) return;
    std::vector<double> tessId(tessIds_.size(), std::numeric_limits<double>::quiet_NaN());
    long long next = static_cast<long long>(maxFractureId_) + 1;
    for (std::size_t j = 0; j < tessIds_.size(); ++j) {
      if (tessIds_[j] < 0) continue;
      if (next > std::numeric_limits<int>::max())
        detail::Fail(r_.Name(), r_.LineNumber(), "too many joints: the triangle ids pass the int range");
      file_.network.joints[j].id = static_cast<int>(next++);
      tessId[j] = tessIds_[j];
    }
    if (file_.properties.count("TessFractureId"))
      detail::Fail(r_.Name(), 0, "a property is named TessFractureId");
    file_.properties["TessFractureId"] = std::move(tessId);
    file_.diagnostics.push_back(
        {Severity::Info, -1, -1,
         r_.Name() + ": " + std::to_string(tessFractures_) +
             " tessellated fracture(s) (TESSFRACTURE): each triangle is a joint, ids from " +
             std::to_string(maxFractureId_ + 1) + ", the fracture's id in cell array TessFractureId"});
    if (faceColumns_) {
      Note(-1, std::to_string(faceColumns_) + " TESSFRACTURE face line(s) from line " +
                   std::to_string(faceColumnsLine_) + " have columns after n1 n2 n3: not read");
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
    const auto n = static_cast<std::size_t>(std::count(tessIds_.begin(), tessIds_.end(), -1));
    if (noFractures_.line && static_cast<std::size_t>(noFractures_.value) != n) {
      detail::Fail(r_.Name(), noFractures_.line,
                   "No_Fractures = " + std::to_string(noFractures_.value) + " but the file holds " +
                       std::to_string(n) + " fractures");
    }
    // No_Nodes may count the FRACTURE nodes alone or with the TESSFRACTURE nodes: both are taken.
    if (noNodes_.line && noNodes_.value != nodes_ && noNodes_.value != nodes_ + tessNodes_) {
      detail::Fail(r_.Name(), noNodes_.line,
                   "No_Nodes = " + std::to_string(noNodes_.value) + " but the fractures have " +
                       std::to_string(nodes_) + " nodes");
    }
    if (noProperties_.line && noProperties_.value != static_cast<int>(propertyNames_.size())) {
      detail::Fail(r_.Name(), noProperties_.line,
                   "No_Properties = " + std::to_string(noProperties_.value) +
                       " but section PROPERTIES declares " + std::to_string(propertyNames_.size()));
    }
    if (noTess_.line && noTess_.value != tessFractures_) {
      detail::Fail(r_.Name(), noTess_.line,
                   "No_TessFractures = " + std::to_string(noTess_.value) + " but the file holds " +
                       std::to_string(tessFractures_) + " tessellated fractures");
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
  int tessFractures_ = 0, tessNodes_ = 0, faceColumns_ = 0, maxFractureId_ = 0;
  std::size_t faceColumnsLine_ = 0;
  std::vector<int> tessIds_;  // per joint: its TESSFRACTURE's id, -1 for a FRACTURE
  int ambiguous_ = 0, missing_ = 0;
  std::size_t ambiguousLine_ = 0, missingLine_ = 0;
};

}  // namespace

NetworkFile ReadFracManFab(std::istream& in, const std::string& name) { return FabParser(in, name).Parse(); }

}  // namespace jointmesh
