// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/inputs/NetworkCsv.h"

#include "inputs/TextParsing.h"
#include "jointmesh/core/Diagnostics.h"

#include <fstream>
#include <iomanip>
#include <limits>
#include <vector>

namespace jointmesh {
using detail::Fail;
using detail::Field;
using detail::ParseInt;
using detail::ParseNumber;
using detail::SplitFields;

JointNetwork ReadNetworkCsv(std::istream& in, const std::string& name) {
  JointNetwork network;
  std::string text;
  detail::LineReader reader(in, name);
  bool header = false;
  while (reader.NextContent(text)) {
    const std::size_t lineNo = reader.LineNumber();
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
    joint.id = ParseInt(f[0], name, lineNo, Field(0));
    joint.setId = ParseInt(f[1], name, lineNo, Field(1));
    for (std::size_t c = 2; c + 2 < f.size(); c += 3) {
      joint.vertices.emplace_back(ParseNumber(f[c], name, lineNo, Field(c)),
                                  ParseNumber(f[c + 1], name, lineNo, Field(c + 1)),
                                  ParseNumber(f[c + 2], name, lineNo, Field(c + 2)));
    }
    network.joints.push_back(std::move(joint));
  }
  return network;
}

JointNetwork ReadNetworkCsv(const std::string& path) {
  detail::CheckRegularFile(path);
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
