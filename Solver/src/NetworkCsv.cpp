// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/NetworkCsv.h"

#include "jointmesh/Diagnostics.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

namespace jointmesh {
namespace {

[[noreturn]] void Fail(const std::string& name, std::size_t line, const std::string& why) {
  throw JointMeshError(name + ":" + std::to_string(line) + ": " + why);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double ParseNumber(const std::string& text, const std::string& name, std::size_t line, std::size_t column) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
  if (end == begin || (end && *end != '\0') || errno == ERANGE) {
    Fail(name, line, "field " + std::to_string(column + 1) + " is not a number: '" + text + "'");
  }
  return value;
}

int ParseInt(const std::string& text, const std::string& name, std::size_t line, std::size_t column) {
  const double v = ParseNumber(text, name, line, column);
  if (v != static_cast<double>(static_cast<int>(v))) {
    Fail(name, line, "field " + std::to_string(column + 1) + " is not an integer: '" + text + "'");
  }
  return static_cast<int>(v);
}

}  // namespace

JointNetwork ReadNetworkCsv(std::istream& in, const std::string& name) {
  JointNetwork network;
  std::string text;
  std::size_t lineNo = 0;
  bool header = false;
  while (std::getline(in, text)) {
    ++lineNo;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos || text[0] == '#') continue;
    if (!header) {
      header = true;
      if (text.rfind("joint_id", 0) == 0) continue;
    }
    const std::vector<std::string> f = SplitFields(text);
    if (f.size() < 2 + 9) Fail(name, lineNo, "a joint needs an id, a set id and at least 3 vertices");
    if ((f.size() - 2) % 3 != 0) {
      Fail(name, lineNo, std::to_string(f.size() - 2) + " coordinates is not a whole number of vertices");
    }
    Joint joint;
    joint.id = ParseInt(f[0], name, lineNo, 0);
    joint.setId = ParseInt(f[1], name, lineNo, 1);
    for (std::size_t c = 2; c + 2 < f.size(); c += 3) {
      joint.vertices.emplace_back(ParseNumber(f[c], name, lineNo, c), ParseNumber(f[c + 1], name, lineNo, c + 1),
                                  ParseNumber(f[c + 2], name, lineNo, c + 2));
    }
    network.joints.push_back(std::move(joint));
  }
  if (in.bad()) Fail(name, lineNo, "read error");
  return network;
}

JointNetwork ReadNetworkCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw JointMeshError(path + ": cannot open file");
  return ReadNetworkCsv(in, path);
}

void WriteNetworkCsv(const JointNetwork& network, std::ostream& out) {
  out << "joint_id,set_id,vertices...\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const Joint& j : network.joints) {
    out << j.id << ',' << j.setId;
    for (const Vec3& p : j.vertices) out << ',' << p.x() << ',' << p.y() << ',' << p.z();
    out << '\n';
  }
}

}  // namespace jointmesh
