// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: one reader entry point on arbitrary bytes. JOINTMESH_FUZZ_FORMAT picks it:
// a NetworkFormat value reads the bytes from memory (ReadNetworkStream, Auto detects the format,
// the others force it), -1 writes them to a temporary file and reads that (DetectNetworkFormat
// and ReadNetworkFile on a path). A JointMeshError is the expected answer to bad input; any
// other exception, a crash, a sanitizer report, a hang or a leak is a finding.
#include "jointmesh/inputs/NetworkReaders.h"

#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifndef JOINTMESH_FUZZ_FORMAT
#error "define JOINTMESH_FUZZ_FORMAT (a jointmesh::NetworkFormat value, or -1 for a file)"
#endif

namespace {

/// The invariants of a successful read.
void Check(const jointmesh::NetworkFile& file) {
  if (file.format == jointmesh::NetworkFormat::Auto) __builtin_trap();
  for (const auto& [name, values] : file.properties) {
    if (values.size() != file.network.joints.size()) __builtin_trap();  // one value per joint
  }
  for (const jointmesh::Joint& j : file.network.joints) {
    if (j.vertices.size() < 3) __builtin_trap();  // every reader refuses a polygon below 3
    for (const jointmesh::Vec3& p : j.vertices) {
      if (!p.allFinite()) __builtin_trap();  // and every non-finite number
    }
  }
}

std::string TempPath() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("jointmesh-fuzz-" + std::to_string(getpid()) + ".txt"))
          .string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (JOINTMESH_FUZZ_FORMAT < 0) {
      std::ofstream(TempPath(), std::ios::binary) << text;
      try {
        jointmesh::DetectNetworkFormat(TempPath());
      } catch (const jointmesh::JointMeshError&) {
      }
      Check(jointmesh::ReadNetworkFile(TempPath()));
    } else {
      jointmesh::ReadOptions options;
      options.format = static_cast<jointmesh::NetworkFormat>(JOINTMESH_FUZZ_FORMAT);
      options.diskVertexCount = 3 + static_cast<int>(size % 10);
      std::istringstream in(text);
      Check(jointmesh::ReadNetworkStream(in, "fuzz", options));
    }
  } catch (const jointmesh::JointMeshError&) {
    // bad input, refused with a message: fine
  }
  return 0;
}
