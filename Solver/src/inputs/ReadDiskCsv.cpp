// SPDX-License-Identifier: GPL-3.0-or-later
// Disk CSV: a header `id,cx,cy,cz,radius,dip_direction,dip[,set][,more...]`, then one disk a
// line. Each disk becomes the regular polygon EllipsePolygon(c, PoleFromDip(ddir, dip), r, r, n)
// (Orientation.h): vertices on the circle of radius r, vertex 0 down-dip of the centre, counter-
// clockwise seen from above. Angles in degrees; dip in [0, 90]. Columns after `set` are kept as
// per-joint properties under their header names.
#include "geometry/Orientation.h"
#include "inputs/TextParsing.h"
#include "jointmesh/inputs/NetworkReaders.h"

#include <algorithm>
#include <cctype>

namespace jointmesh {
namespace {
std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

NetworkFile ReadDiskCsv(std::istream& in, const std::string& name, int diskVertexCount) {
  if (diskVertexCount < 3)
    throw JointMeshError(name + ": the disk vertex count must be at least 3, not " +
                         std::to_string(diskVertexCount));
  NetworkFile file;
  file.format = NetworkFormat::DiskCsv;
  detail::LineReader r(in, name);
  std::string line;
  if (!r.NextContent(line))
    detail::Fail(name, r.LineNumber(),
                 "empty file (expected the header id,cx,cy,cz,radius,dip_direction,dip[,set])");
  std::vector<std::string> header = detail::SplitFields(line);
  for (std::string& h : header) h = Lower(detail::Trim(h));
  static const char* required[] = {"id", "cx", "cy", "cz", "radius", "dip_direction", "dip"};
  for (std::size_t c = 0; c < 7; ++c) {
    if (c >= header.size() || header[c] != required[c]) {
      r.Fail("the header must start id,cx,cy,cz,radius,dip_direction,dip; " + detail::Field(c) + " is " +
             detail::Quote(c < header.size() ? header[c] : std::string()) + ", expected '" + required[c] +
             "'");
    }
  }
  const bool hasSet = header.size() > 7 && header[7] == "set";
  const std::size_t firstExtra = hasSet ? 8 : 7;
  // A repeated name would file two columns under one property (and give it two values a joint).
  for (std::size_t c = firstExtra; c < header.size(); ++c) {
    if (header[c].empty() || std::find(header.begin(), header.begin() + c, header[c]) != header.begin() + c)
      r.Fail("column name " + detail::Field(c) + " " + detail::Quote(header[c]) + " is empty or repeated");
  }
  for (std::size_t c = 4; c < header.size(); ++c) {
    if (c == 7 && hasSet) continue;
    file.properties[header[c]];
  }
  while (r.NextContent(line)) {
    const std::vector<std::string> f = detail::SplitFields(line);
    if (f.size() != header.size()) {
      r.Fail(std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    }
    const std::size_t n = r.LineNumber();
    Joint joint;
    joint.id = detail::ParseInt(f[0], name, n, detail::Field(0));
    if (hasSet) joint.setId = detail::ParseInt(f[7], name, n, detail::Field(7));
    std::vector<double> v(f.size(), 0.0);
    for (std::size_t c = 1; c < f.size(); ++c) {
      if (c != 7 || !hasSet)
        v[c] = detail::ParseNumber(f[c], name, n, detail::Field(c) + " (" + header[c] + ")");
    }
    if (!(v[4] > 0)) r.Fail("the radius must be positive, not " + detail::Trim(f[4]));
    if (v[6] < 0 || v[6] > 90) r.Fail("the dip must be in [0, 90] degrees, not " + detail::Trim(f[6]));
    joint.vertices =
        EllipsePolygon(Vec3(v[1], v[2], v[3]), PoleFromDip(v[5], v[6]), v[4], v[4], diskVertexCount);
    for (std::size_t c = 4; c < f.size(); ++c) {
      if (c != 7 || !hasSet) file.properties[header[c]].push_back(v[c]);
    }
    file.network.joints.push_back(std::move(joint));
  }
  return file;
}

}  // namespace jointmesh
