// SPDX-License-Identifier: GPL-3.0-or-later
// PorePy's 3D fracture CSV (pp.fracture_importer.network_3d_from_csv):
//   xmin,ymin,zmin,xmax,ymax,zmax     optional domain line: a first data line of exactly 6 numbers
//   x0,y0,z0,x1,y1,z1,...            one polygon a line
// Joint ids are the polygon's position, 1..N; set ids 0. Lines starting with '#' are comments.
#include "inputs/TextParsing.h"
#include "jointmesh/inputs/NetworkReaders.h"

namespace jointmesh {

NetworkFile ReadPorePyCsv(std::istream& in, const std::string& name) {
  NetworkFile file;
  file.format = NetworkFormat::PorePyCsv;
  detail::LineReader r(in, name);
  std::string line;
  bool first = true;
  while (r.NextContent(line)) {
    const std::vector<std::string> f = detail::SplitFields(line);
    std::vector<double> v(f.size());
    for (std::size_t c = 0; c < f.size(); ++c)
      v[c] = detail::ParseNumber(f[c], name, r.LineNumber(), detail::Field(c));
    if (first && f.size() == 6) {
      Box box{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
      if (!box.IsValid() || (box.hi.array() <= box.lo.array()).any()) {
        r.Fail("the domain line needs xmin < xmax, ymin < ymax, zmin < zmax");
      }
      file.network.domain = box;
      first = false;
      continue;
    }
    first = false;
    if (f.size() % 3 != 0)
      r.Fail(std::to_string(f.size()) + " coordinates is not a whole number of vertices");
    if (f.size() < 9)
      r.Fail("a polygon needs at least 3 vertices, the line has " + std::to_string(f.size() / 3));
    Joint joint;
    joint.id = static_cast<int>(file.network.joints.size()) + 1;
    for (std::size_t c = 0; c + 2 < v.size(); c += 3) joint.vertices.emplace_back(v[c], v[c + 1], v[c + 2]);
    file.network.joints.push_back(std::move(joint));
  }
  return file;
}

}  // namespace jointmesh
