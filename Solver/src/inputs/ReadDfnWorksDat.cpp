// SPDX-License-Identifier: GPL-3.0-or-later
// dfnWorks polygons.dat (the user-polygon input of dfnGen):
//   nPolygons: N
//   n {x, y, z} {x, y, z} ...      one polygon a line, n vertices
// Joint ids are the polygon's position, 1..N; set ids 0 (the file has none).
#include "inputs/TextParsing.h"
#include "jointmesh/inputs/NetworkReaders.h"

namespace jointmesh {

NetworkFile ReadDfnWorksDat(std::istream& in, const std::string& name) {
  NetworkFile file;
  file.format = NetworkFormat::DfnWorksDat;
  detail::LineReader r(in, name);
  std::string line;
  if (!r.NextContent(line)) detail::Fail(name, r.LineNumber(), "empty file (expected 'nPolygons: N')");
  const std::string head = detail::Trim(line);
  const std::size_t colon = head.find(':');
  if (colon == std::string::npos || detail::Trim(head.substr(0, colon)) != "nPolygons") {
    r.Fail("expected 'nPolygons: N', found " + detail::Quote(head));
  }
  const int declared = detail::ParseInt(head.substr(colon + 1), name, r.LineNumber(), "nPolygons");
  if (declared < 0) r.Fail("nPolygons is negative");
  const std::size_t headLine = r.LineNumber();

  while (r.NextContent(line)) {
    if (static_cast<int>(file.network.joints.size()) == declared) {
      r.Fail("nPolygons: " + std::to_string(declared) + " (line " + std::to_string(headLine) +
             ") but the file has more polygon lines");
    }
    std::size_t pos = line.find('{');
    const int n = detail::ParseInt(line.substr(0, pos), name, r.LineNumber(), "the vertex count");
    if (n < 3) r.Fail("a polygon needs at least 3 vertices, the line declares " + std::to_string(n));
    Joint joint;
    joint.id = static_cast<int>(file.network.joints.size()) + 1;
    while (pos != std::string::npos) {
      const std::size_t close = line.find('}', pos);
      if (close == std::string::npos)
        r.Fail("vertex " + std::to_string(joint.vertices.size()) + " has no closing '}'");
      const std::vector<std::string> c = detail::SplitFields(line.substr(pos + 1, close - pos - 1));
      const std::string what = "vertex " + std::to_string(joint.vertices.size());
      if (c.size() != 3) r.Fail(what + " is not '{x, y, z}'");
      joint.vertices.emplace_back(detail::ParseNumber(c[0], name, r.LineNumber(), what + " x"),
                                  detail::ParseNumber(c[1], name, r.LineNumber(), what + " y"),
                                  detail::ParseNumber(c[2], name, r.LineNumber(), what + " z"));
      const std::size_t next = line.find_first_not_of(" \t", close + 1);
      if (next != std::string::npos && line[next] != '{') {
        r.Fail("unexpected text after vertex " + std::to_string(joint.vertices.size() - 1) + ": " +
               detail::Quote(line.substr(next)));
      }
      pos = next;
    }
    if (static_cast<int>(joint.vertices.size()) != n) {
      r.Fail("the line declares " + std::to_string(n) + " vertices but lists " +
             std::to_string(joint.vertices.size()));
    }
    file.network.joints.push_back(std::move(joint));
  }
  if (static_cast<int>(file.network.joints.size()) != declared) {
    detail::Fail(name, headLine,
                 "nPolygons: " + std::to_string(declared) + " but the file has " +
                     std::to_string(file.network.joints.size()) + " polygon lines");
  }
  return file;
}

}  // namespace jointmesh
