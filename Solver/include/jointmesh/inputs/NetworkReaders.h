// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file NetworkReaders.h
/// @brief Readers for the joint network formats other tools exchange, with format detection from
/// the file's content. The VTK reader in Filters/ is a thin wrapper around ReadNetworkFile.
///
/// Every reader throws JointMeshError with "file:line: message" on bad input (malformed or
/// non-finite numbers, integers too large for an int, wrong vertex counts, header counts that
/// disagree with the body); a file is either read completely or not at all, nothing is dropped
/// silently (a FracMan section that holds no fractures is skipped with a diagnostic naming it).
/// No reader sizes anything from a count in the file: vertices and joints are appended as their
/// lines are read, and each count is compared with what was read. Quoted input in a message is
/// cut to 40 characters. ReadNetworkFile and DetectNetworkFormat(path) read regular files only
/// (a directory, FIFO or device is refused before it is opened) of at most 1 GiB.

#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/core/Types.h"

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace jointmesh {

/// The values 0..5 are stable (a ParaView enumeration property can use them).
enum class NetworkFormat {
  Auto,        ///< detect from the content (DetectNetworkFormat)
  ProjectCsv,  ///< `joint_id,set_id,x0,y0,z0,...` (NetworkCsv.h)
  PorePyCsv,   ///< optional domain line `xmin,ymin,zmin,xmax,ymax,zmax`, then `x0,y0,z0,...` a polygon
  /// `id,cx,cy,cz,radius,dip_direction,dip[,set][,more...]`, one disk a line, degrees; each disk
  /// becomes a regular polygon of ReadOptions::diskVertexCount vertices on its circle, vertex 0
  /// down-dip of the centre, counter-clockwise seen from above (Orientation.h, EllipsePolygon).
  DiskCsv,
  FracManFab,   ///< FracMan ASCII `.fab`
  DfnWorksDat,  ///< dfnWorks `polygons.dat` (`nPolygons: N`, then `n {x, y, z} ...` a line)
};

/// Name of a format as used in messages and by the ParaView property ("FracManFab", ...).
const char* FormatName(NetworkFormat format);

struct ReadOptions {
  /// The format to read; Auto detects it from the content.
  NetworkFormat format = NetworkFormat::Auto;
  /// Number of vertices of the regular polygon that stands for each disk of a disk CSV (>= 3).
  /// The default 6 is the paper's hexagon.
  int diskVertexCount = 6;
};

/// What a network file holds.
struct NetworkFile {
  NetworkFormat format = NetworkFormat::Auto;  ///< the format that was read (never Auto)
  /// Joints in file order (id, set id, vertices) and the domain box when the file has one.
  JointNetwork network;
  /// Per-joint properties of the file: name -> #joints values, in the order of network.joints.
  /// FracMan: the PROPERTIES of the file by their quoted names (e.g. "Transmissivity");
  /// disk CSV: "radius", "dip_direction", "dip" (degrees) and any further numeric columns.
  std::map<std::string, std::vector<double>> properties;
  /// FracMan SETS section: set id -> set name.
  std::map<int, std::string> setNames;
  /// FracMan FORMAT section, every `Key = value` as written (e.g. "XAxis" -> "East", "Scale" ->
  /// "100.0"); these keys describe the file and do not change the coordinates, which are read as
  /// they stand.
  std::map<std::string, std::string> metadata;
  /// Remarks that do not stop the read (e.g. an ambiguous FracMan header column, a FracMan
  /// normal that disagrees with the polygon: Warning; a skipped ROCKBLOCK section, tessellated
  /// fractures split into triangles: Info); each names the joint or the section.
  std::vector<Diagnostic> diagnostics;
};

/// Detects the format from the first content line of the file (not from its extension); reads
/// no further. Throws JointMeshError when the file cannot be opened or no format fits.
NetworkFormat DetectNetworkFormat(const std::string& path);
NetworkFormat DetectNetworkFormat(std::istream& in, const std::string& name);

/// Reads a network file in the format of `options.format` (detected when Auto).
NetworkFile ReadNetworkFile(const std::string& path, const ReadOptions& options = {});
/// Same from a stream; `name` stands for the file in messages.
NetworkFile ReadNetworkStream(std::istream& in, const std::string& name, const ReadOptions& options = {});

/// The per-format readers (each in its own source file); `name` is used in messages.
NetworkFile ReadFracManFab(std::istream& in, const std::string& name);
NetworkFile ReadDfnWorksDat(std::istream& in, const std::string& name);
NetworkFile ReadPorePyCsv(std::istream& in, const std::string& name);
NetworkFile ReadDiskCsv(std::istream& in, const std::string& name, int diskVertexCount);

}  // namespace jointmesh
