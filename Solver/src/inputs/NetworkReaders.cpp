// SPDX-License-Identifier: GPL-3.0-or-later
// Format detection from the first content line, and dispatch to the per-format readers.
#include "jointmesh/inputs/NetworkReaders.h"

#include "inputs/TextParsing.h"
#include "jointmesh/inputs/NetworkCsv.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace jointmesh {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string Slurp(const std::string& path) {
  detail::CheckRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JointMeshError(path + ": cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw JointMeshError(path + ": read error");
  return s.str();
}

}  // namespace

const char* FormatName(NetworkFormat format) {
  switch (format) {
    case NetworkFormat::Auto:
      return "Auto";
    case NetworkFormat::ProjectCsv:
      return "ProjectCsv";
    case NetworkFormat::PorePyCsv:
      return "PorePyCsv";
    case NetworkFormat::DiskCsv:
      return "DiskCsv";
    case NetworkFormat::FracManFab:
      return "FracManFab";
    case NetworkFormat::DfnWorksDat:
      return "DfnWorksDat";
  }
  return "?";
}

NetworkFormat DetectNetworkFormat(std::istream& in, const std::string& name) {
  detail::LineReader r(in, name);
  std::string line;
  if (!r.NextContent(line)) throw JointMeshError(name + ": empty file, no joint network format to detect");
  const std::string text = detail::Trim(line);
  std::string compact;
  for (char c : Lower(text)) {
    if (c != ' ' && c != '\t') compact += c;
  }
  if (compact.rfind("begin", 0) == 0) return NetworkFormat::FracManFab;
  if (compact.rfind("npolygons", 0) == 0) return NetworkFormat::DfnWorksDat;
  if (compact.rfind("joint_id,", 0) == 0) return NetworkFormat::ProjectCsv;
  if (compact.rfind("id,cx,", 0) == 0) return NetworkFormat::DiskCsv;
  // Headerless numeric CSV: PorePy lines hold whole vertices (3k numbers, or the 6 of the domain),
  // project lines two ids more (3k + 2).
  const std::vector<std::string> f = detail::SplitFields(text);
  bool numeric = true;
  for (const std::string& field : f) {
    // "nan" and "inf" count as numbers here, so that the reader names them (not finite).
    const std::string t = detail::Trim(field);
    char* end = nullptr;
    if (!t.empty()) std::strtod(t.c_str(), &end);
    numeric = numeric && !t.empty() && end && *end == '\0';
  }
  if (numeric && (f.size() == 6 || (f.size() >= 9 && f.size() % 3 == 0))) return NetworkFormat::PorePyCsv;
  if (numeric && f.size() >= 11 && f.size() % 3 == 2) return NetworkFormat::ProjectCsv;
  r.Fail("cannot tell the joint network format from this line: " + detail::Quote(text) +
         " (expected a FracMan .fab, a dfnWorks polygons.dat, a project, PorePy or disk CSV)");
}

NetworkFormat DetectNetworkFormat(const std::string& path) {
  // Streamed, not slurped: ParaView's File > Open calls this (the reader's CanReadFile) for
  // every .csv and .dat, most of them no network and some of them large; only the first
  // content line is read. A FIFO, device or directory is refused before it is opened.
  detail::CheckRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JointMeshError(path + ": cannot open file");
  return DetectNetworkFormat(in, path);
}

NetworkFile ReadNetworkStream(std::istream& in, const std::string& name, const ReadOptions& options) {
  NetworkFormat format = options.format;
  std::istringstream buffer;
  std::istream* source = &in;
  if (format == NetworkFormat::Auto) {
    // Detection reads ahead: keep the whole text so the reader starts from line 1 again.
    std::ostringstream s;
    s << in.rdbuf();
    buffer.str(s.str());
    {
      std::istringstream probe(buffer.str());
      format = DetectNetworkFormat(probe, name);
    }
    source = &buffer;
  }
  switch (format) {
    case NetworkFormat::ProjectCsv: {
      NetworkFile file;
      file.format = NetworkFormat::ProjectCsv;
      file.network = ReadNetworkCsv(*source, name);
      return file;
    }
    case NetworkFormat::PorePyCsv:
      return ReadPorePyCsv(*source, name);
    case NetworkFormat::DiskCsv:
      return ReadDiskCsv(*source, name, options.diskVertexCount);
    case NetworkFormat::FracManFab:
      return ReadFracManFab(*source, name);
    case NetworkFormat::DfnWorksDat:
      return ReadDfnWorksDat(*source, name);
    case NetworkFormat::Auto:
      break;
  }
  throw JointMeshError(name + ": no format");
}

NetworkFile ReadNetworkFile(const std::string& path, const ReadOptions& options) {
  std::istringstream in(Slurp(path));
  ReadOptions o = options;
  if (o.format == NetworkFormat::Auto) o.format = DetectNetworkFormat(in, path);
  in.clear();
  in.seekg(0);
  return ReadNetworkStream(in, path, o);
}

}  // namespace jointmesh
