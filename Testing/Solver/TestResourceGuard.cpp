// SPDX-License-Identifier: GPL-3.0-or-later
// The resource guard (MeshOptions::maximumNumberOfNodes): the estimate by hand on a unit square,
// refused just below it and meshed just above it; dfn128 at r = 0.0005 refused before any
// seeding, with the estimate and the memory in the message, for both methods. And a run whose
// allocations fail (an address-space limit in a child process) ends in std::bad_alloc on the
// calling thread, not in std::terminate from inside an OpenMP region.
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

namespace jointmesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

JointNetwork UnitSquare() {
  JointNetwork net;
  net.joints.push_back(test::MakeJoint(7, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
  return net;
}

TEST(ResourceGuard, EstimateOfAUnitSquareByHand) {
  const NetworkGeometry g = PrepareNetwork(UnitSquare(), {});
  // S / (pi r^2) + P / (2 r) = 1 / (pi 1e-4) + 4 / 0.02.
  EXPECT_NEAR(EstimateNumberOfNodes(g, 0.01), 1.0 / (kPi * 1e-4) + 200.0, 1e-9);
}

TEST(ResourceGuard, RefusedJustBelowTheEstimateMeshedJustAbove) {
  const double estimate = 1.0 / (kPi * 1e-4) + 200.0;  // 3383.1
  for (Method method : {Method::Conforming, Method::Paper}) {
    MeshOptions o;
    o.method = method;
    o.particleRadius = 0.01;
    o.maximumNumberOfSteps = 5;
    o.maximumNumberOfNodes = std::floor(estimate);
    try {
      MeshNetwork(UnitSquare(), o);
      ADD_FAILURE() << "not refused";
    } catch (const JointMeshError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("about 3.38e+03 nodes"), std::string::npos) << what;
      EXPECT_NE(what.find("MaximumNumberOfNodes 3383"), std::string::npos) << what;
      EXPECT_NE(what.find("GB of memory"), std::string::npos) << what;
    }
    o.maximumNumberOfNodes = std::ceil(estimate);
    const MeshResult m = MeshNetwork(UnitSquare(), o);
    EXPECT_GT(m.nodes.size(), 3000u);
    EXPECT_LE(static_cast<double>(m.nodes.size()), estimate);
  }
}

TEST(ResourceGuard, Dfn128AtHalfAMillimetreIsRefusedWithTheEstimate) {
  const JointNetwork net = test::LoadCase("dfn128");
  for (Method method : {Method::Conforming, Method::Paper}) {
    MeshOptions o;
    o.method = method;
    o.particleRadius = 0.0005;
    try {
      MeshNetwork(net, o);
      ADD_FAILURE() << "not refused";
    } catch (const JointMeshError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("ParticleRadius 0.0005 needs about"), std::string::npos) << what;
      EXPECT_NE(what.find("on 128 joints"), std::string::npos) << what;
      EXPECT_NE(what.find("above MaximumNumberOfNodes 5e+07"), std::string::npos) << what;
    }
  }
}

TEST(ResourceGuard, MaximumNumberOfNodesBelowOneIsAnOptionError) {
  MeshOptions o;
  o.maximumNumberOfNodes = 0.5;
  EXPECT_THROW(MeshNetwork(UnitSquare(), o), JointMeshError);
}

#if defined(__SANITIZE_ADDRESS__)
#define JOINTMESH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JOINTMESH_ASAN 1
#endif
#endif

// A Paper run of about 1.3e7 particles under an address-space limit of the current size plus
// 256 MB: the seeding's allocations fail inside its OpenMP regions. Exit code 3 means the
// std::bad_alloc reached the caller; an escape from a region would abort (SIGABRT).
void RunOutOfMemory() {
  MeshOptions o;
  o.method = Method::Paper;
  o.numberOfThreads = 2;
  o.particleRadius = 0.1;
  MeshNetwork(UnitSquare(), o);  // starts the OpenMP thread pool before the limit
  o.particleRadius = 1.5e-4;
  o.maximumNumberOfNodes = 1e9;
  long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  const rlim_t limit = static_cast<rlim_t>(pages) * 4096u + (256u << 20);
  const rlimit rl{limit, limit};
  if (pages == 0 || setrlimit(RLIMIT_AS, &rl) != 0) std::_Exit(5);
  try {
    MeshNetwork(UnitSquare(), o);
  } catch (const std::bad_alloc&) {
    std::_Exit(3);
  } catch (...) {
    std::_Exit(4);
  }
  std::_Exit(6);
}

TEST(ResourceGuardDeathTest, FailedAllocationInsideARegionReachesTheCaller) {
#ifdef JOINTMESH_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no RLIMIT_AS test";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(RunOutOfMemory(), testing::ExitedWithCode(3), "");
#endif
}

}  // namespace
}  // namespace jointmesh
