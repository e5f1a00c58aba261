// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/outputs/WriteGmsh.h"

#include "jointmesh/core/Diagnostics.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <utility>

namespace jointmesh {
namespace {

/// One entity of the file: its dimension (1 curve, 2 surface), tag, physical tag and elements.
struct Entity {
  int dim = 2;
  int tag = 0;
  int physical = 0;
  std::vector<int> elements;  ///< triangle indices (surface) or intersection index (curve)
  std::vector<int> nodes;     ///< the nodes written in this entity's block, increasing
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
};

struct PhysicalGroup {
  int dim = 2;
  int tag = 0;
  std::string name;
};

/// Everything WriteGmsh writes, numbered: groups, entities (curves then surfaces), node owners.
struct Layout {
  std::vector<PhysicalGroup> groups;
  std::vector<Entity> entities;  ///< the curves (tags 1..C), then the surfaces (tags 1..J)
  std::vector<int> jointIds;     ///< increasing; surface tag s is jointIds[s - 1]
  std::vector<int> jointSetIds;  ///< the set of each joint of jointIds
  std::vector<int> jointGroup;   ///< the 2D physical tag of each joint of jointIds
};

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void Check(const MeshResult& mesh) {
  const std::size_t n = mesh.nodes.size(), t = mesh.triangles.size();
  if (mesh.triangleJointId.size() != t || mesh.triangleSetId.size() != t)
    throw JointMeshError("WriteGmsh: triangleJointId and triangleSetId must have one value per triangle (" +
                         std::to_string(t) + ")");
  if (!mesh.nodeJointId.empty() && mesh.nodeJointId.size() != n)
    throw JointMeshError("WriteGmsh: nodeJointId must be empty or have one value per node (" +
                         std::to_string(n) + ")");
  if (n > 0 && t == 0) throw JointMeshError("WriteGmsh: the mesh has nodes but no triangles");
  const auto inRange = [n](int i) { return i >= 0 && static_cast<std::size_t>(i) < n; };
  for (std::size_t i = 0; i < t; ++i)
    for (int v : mesh.triangles[i])
      if (!inRange(v))
        throw JointMeshError("WriteGmsh: triangle " + std::to_string(i) + " has node " + std::to_string(v) +
                             " out of range");
  for (std::size_t i = 0; i < mesh.intersections.size(); ++i)
    for (int v : mesh.intersections[i].nodes)
      if (!inRange(v))
        throw JointMeshError("WriteGmsh: intersection " + std::to_string(i) + " has node " +
                             std::to_string(v) + " out of range");
}

/// The joints, their sets and the 2D physical groups.
void NumberJoints(const MeshResult& mesh, const GmshOptions& options, Layout& layout) {
  std::map<int, int> setOfJoint;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    setOfJoint.emplace(mesh.triangleJointId[i], mesh.triangleSetId[i]);
  std::map<int, int> groupOfSet;
  for (const auto& [joint, set] : setOfJoint) {
    layout.jointIds.push_back(joint);
    layout.jointSetIds.push_back(set);
    groupOfSet.emplace(set, 0);
  }
  if (options.grouping == GmshOptions::Grouping::Joint) {
    for (std::size_t j = 0; j < layout.jointIds.size(); ++j) {
      layout.groups.push_back({2, static_cast<int>(j) + 1, "joint_" + std::to_string(layout.jointIds[j])});
      layout.jointGroup.push_back(static_cast<int>(j) + 1);
    }
  } else {
    int tag = 0;
    for (auto& [set, group] : groupOfSet) {
      group = ++tag;
      layout.groups.push_back({2, tag, "set_" + std::to_string(set)});
    }
    for (int set : layout.jointSetIds) layout.jointGroup.push_back(groupOfSet[set]);
  }
}

/// The curves (one per intersection line of two nodes or more) and the 1D physical groups.
void NumberCurves(const MeshResult& mesh, Layout& layout) {
  std::map<std::pair<int, int>, int> groupOfPair;
  for (const IntersectionLine& line : mesh.intersections)
    if (line.nodes.size() >= 2) groupOfPair.emplace(std::minmax(line.jointIdA, line.jointIdB), 0);
  int tag = static_cast<int>(layout.groups.size());
  for (auto& [pair, group] : groupOfPair) {
    group = ++tag;
    layout.groups.push_back(
        {1, tag, "intersection_" + std::to_string(pair.first) + "_" + std::to_string(pair.second)});
  }
  int curve = 0;
  for (std::size_t i = 0; i < mesh.intersections.size(); ++i) {
    const IntersectionLine& line = mesh.intersections[i];
    if (line.nodes.size() < 2) continue;
    Entity entity;
    entity.dim = 1;
    entity.tag = ++curve;
    entity.physical = groupOfPair[std::minmax(line.jointIdA, line.jointIdB)];
    entity.elements.push_back(static_cast<int>(i));
    layout.entities.push_back(std::move(entity));
  }
}

void NumberSurfaces(const MeshResult& mesh, Layout& layout) {
  std::map<int, std::size_t> surfaceOfJoint;
  const std::size_t first = layout.entities.size();
  for (std::size_t j = 0; j < layout.jointIds.size(); ++j) {
    Entity entity;
    entity.dim = 2;
    entity.tag = static_cast<int>(j) + 1;
    entity.physical = layout.jointGroup[j];
    layout.entities.push_back(std::move(entity));
    surfaceOfJoint[layout.jointIds[j]] = first + j;
  }
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    layout.entities[surfaceOfJoint[mesh.triangleJointId[i]]].elements.push_back(static_cast<int>(i));
}

/// Calls f(node) for every node the elements of @p entity use, in element order.
template <class F>
void ForEachNode(const MeshResult& mesh, const Entity& entity, F f) {
  for (int e : entity.elements) {
    if (entity.dim == 1) {
      for (int v : mesh.intersections[e].nodes) f(v);
    } else {
      for (int v : mesh.triangles[e]) f(v);
    }
  }
}

/// Each node in the block of the first entity that uses it; the bounding boxes.
void AssignNodes(const MeshResult& mesh, Layout& layout) {
  const std::size_t n = mesh.nodes.size();
  std::vector<int> owner(n, -1);
  for (std::size_t k = 0; k < layout.entities.size(); ++k) {
    Entity& entity = layout.entities[k];
    ForEachNode(mesh, entity, [&](int v) {
      if (owner[v] < 0) owner[v] = static_cast<int>(k);
      entity.lo = entity.lo.cwiseMin(mesh.nodes[v]);
      entity.hi = entity.hi.cwiseMax(mesh.nodes[v]);
    });
  }
  const std::size_t curves = layout.entities.size() - layout.jointIds.size();
  for (std::size_t v = 0; v < n; ++v) {
    if (owner[v] < 0) {
      const int joint = mesh.nodeJointId.empty() ? layout.jointIds.front() : mesh.nodeJointId[v];
      const auto it = std::lower_bound(layout.jointIds.begin(), layout.jointIds.end(), joint);
      const bool known = it != layout.jointIds.end() && *it == joint;
      owner[v] = static_cast<int>(curves + (known ? it - layout.jointIds.begin() : 0));
      Entity& entity = layout.entities[owner[v]];
      entity.lo = entity.lo.cwiseMin(mesh.nodes[v]);
      entity.hi = entity.hi.cwiseMax(mesh.nodes[v]);
    }
    layout.entities[owner[v]].nodes.push_back(static_cast<int>(v));
  }
}

Layout MakeLayout(const MeshResult& mesh, const GmshOptions& options) {
  Check(mesh);
  Layout layout;
  NumberJoints(mesh, options, layout);
  NumberCurves(mesh, layout);
  NumberSurfaces(mesh, layout);
  AssignNodes(mesh, layout);
  return layout;
}

/// The numbers of a section: ASCII tokens separated by spaces and lines, or (binary) the raw
/// bytes of size_t, int and double as the MSH 4.1 description types them, no separators.
class Sink {
 public:
  Sink(std::ostream& out, bool binary) : out_(out), binary_(binary) {}
  void Size(std::size_t v) { binary_ ? Raw(v) : Token(std::to_string(v)); }
  void Int(int v) { binary_ ? Raw(v) : Token(std::to_string(v)); }
  void Real(double v) { binary_ ? Raw(v) : Token(Num(v)); }
  void Eol() {
    if (!binary_) out_ << "\n";
    first_ = true;
  }
  /// "$Name" on its own line.
  void Begin(const char* name) { out_ << "$" << name << "\n"; }
  /// "$EndName"; binary data end with a line break of their own, as gmsh writes them.
  void End(const char* name) { out_ << (binary_ ? "\n$End" : "$End") << name << "\n"; }

 private:
  template <class T>
  void Raw(T v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void Token(const std::string& text) {
    if (!first_) out_ << " ";
    out_ << text;
    first_ = false;
  }
  std::ostream& out_;
  bool binary_;
  bool first_ = true;
};

void WriteHeader(const Layout& layout, bool binary, std::ostream& out) {
  static_assert(sizeof(std::size_t) == 8, "MSH 4.1 data-size 8");
  out << "$MeshFormat\n4.1 " << (binary ? 1 : 0) << " 8\n";
  if (binary) {  // the integer 1, from which a reader learns the byte order
    const int one = 1;
    out.write(reinterpret_cast<const char*>(&one), sizeof one);
    out << "\n";
  }
  out << "$EndMeshFormat\n";
  out << "$PhysicalNames\n" << layout.groups.size() << "\n";  // always ASCII
  for (int dim = 1; dim <= 2; ++dim)                          // by dimension, as gmsh writes them
    for (const PhysicalGroup& group : layout.groups)
      if (group.dim == dim) out << group.dim << " " << group.tag << " \"" << group.name << "\"\n";
  out << "$EndPhysicalNames\n";
}

void WriteEntities(const Layout& layout, Sink& out) {
  const std::size_t surfaces = layout.jointIds.size();
  out.Begin("Entities");
  out.Size(0);
  out.Size(layout.entities.size() - surfaces);
  out.Size(surfaces);
  out.Size(0);
  out.Eol();
  for (const Entity& entity : layout.entities) {
    out.Int(entity.tag);
    for (int d = 0; d < 3; ++d) out.Real(entity.lo[d]);
    for (int d = 0; d < 3; ++d) out.Real(entity.hi[d]);
    out.Size(1);
    out.Int(entity.physical);
    out.Size(0);
    out.Eol();
  }
  out.End("Entities");
}

/// The first line of $Nodes or $Elements: blocks, count, min and max tag (tags are 1..count).
void WriteCounts(std::size_t blocks, std::size_t count, Sink& out) {
  out.Size(blocks);
  out.Size(count);
  out.Size(count ? 1 : 0);
  out.Size(count);
  out.Eol();
}

void WriteBlockHeader(int dim, int tag, int third, std::size_t count, Sink& out) {
  out.Int(dim);
  out.Int(tag);
  out.Int(third);
  out.Size(count);
  out.Eol();
}

void WriteNodes(const MeshResult& mesh, const Layout& layout, Sink& out) {
  const std::size_t blocks = std::count_if(layout.entities.begin(), layout.entities.end(),
                                           [](const Entity& e) { return !e.nodes.empty(); });
  out.Begin("Nodes");
  WriteCounts(blocks, mesh.nodes.size(), out);
  for (const Entity& entity : layout.entities) {
    if (entity.nodes.empty()) continue;
    WriteBlockHeader(entity.dim, entity.tag, 0, entity.nodes.size(), out);  // 0: not parametric
    for (int v : entity.nodes) {
      out.Size(static_cast<std::size_t>(v) + 1);
      out.Eol();
    }
    for (int v : entity.nodes) {
      for (int d = 0; d < 3; ++d) out.Real(mesh.nodes[v][d]);
      out.Eol();
    }
  }
  out.End("Nodes");
}

void WriteElements(const MeshResult& mesh, const Layout& layout, Sink& out) {
  std::size_t lines = 0, blocks = 0;
  for (const Entity& entity : layout.entities) {
    if (entity.elements.empty()) continue;
    ++blocks;
    if (entity.dim == 1) lines += mesh.intersections[entity.elements.front()].nodes.size() - 1;
  }
  out.Begin("Elements");
  WriteCounts(blocks, mesh.triangles.size() + lines, out);
  const auto tag = [](int node) { return static_cast<std::size_t>(node) + 1; };
  std::size_t lineTag = mesh.triangles.size();
  for (const Entity& entity : layout.entities) {
    if (entity.elements.empty()) continue;
    if (entity.dim == 1) {
      const std::vector<int>& chain = mesh.intersections[entity.elements.front()].nodes;
      WriteBlockHeader(1, entity.tag, 1, chain.size() - 1, out);  // type 1: 2-node line
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        out.Size(++lineTag);
        out.Size(tag(chain[k]));
        out.Size(tag(chain[k + 1]));
        out.Eol();
      }
    } else {
      WriteBlockHeader(2, entity.tag, 2, entity.elements.size(), out);  // type 2: 3-node triangle
      for (int e : entity.elements) {
        out.Size(tag(e));
        for (int v : mesh.triangles[e]) out.Size(tag(v));
        out.Eol();
      }
    }
  }
  out.End("Elements");
}

template <class Write>
void ToFile(const std::string& path, Write write) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw JointMeshError("cannot open " + path + " for writing");
  write(out);
  out.close();
  if (!out) throw JointMeshError("cannot write " + path);
}

}  // namespace

void WriteGmsh(const MeshResult& mesh, const GmshOptions& options, std::ostream& out) {
  const Layout layout = MakeLayout(mesh, options);
  WriteHeader(layout, options.binary, out);
  Sink sink(out, options.binary);
  WriteEntities(layout, sink);
  WriteNodes(mesh, layout, sink);
  WriteElements(mesh, layout, sink);
}

void WriteGmsh(const MeshResult& mesh, const GmshOptions& options, const std::string& path) {
  ToFile(path, [&](std::ostream& out) { WriteGmsh(mesh, options, out); });
}

void WriteGmshGroupsCsv(const MeshResult& mesh, const GmshOptions& options, std::ostream& out) {
  const Layout layout = MakeLayout(mesh, options);
  out << "tag,name,joint_id,set_id\n";
  for (std::size_t j = 0; j < layout.jointIds.size(); ++j) {
    const int tag = layout.jointGroup[j];
    out << tag << "," << layout.groups[tag - 1].name << "," << layout.jointIds[j] << ","
        << layout.jointSetIds[j] << "\n";
  }
}

void WriteGmshGroupsCsv(const MeshResult& mesh, const GmshOptions& options, const std::string& path) {
  ToFile(path, [&](std::ostream& out) { WriteGmshGroupsCsv(mesh, options, out); });
}

}  // namespace jointmesh
