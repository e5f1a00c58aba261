// SPDX-License-Identifier: GPL-3.0-or-later
// ParallelErrors: an exception thrown inside an OpenMP region reaches the calling thread (of the
// right type, with its message) instead of std::terminate; the other iterations are skipped
// once one failed; a region that does not throw rethrows nothing.

#include "core/ParallelErrors.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

using jointmesh::detail::ParallelErrors;

namespace {

TEST(ParallelErrors, NoExceptionNothingRethrown) {
  std::vector<int> v(1000, 0);
  ParallelErrors errors;
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 1000; ++i) errors.Run([&] { v[static_cast<std::size_t>(i)] = i; });
  EXPECT_FALSE(errors.Failed());
  EXPECT_NO_THROW(errors.Rethrow());
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(v[static_cast<std::size_t>(i)], i);
}

TEST(ParallelErrors, OneThrowingIterationIsRethrownWithItsMessage) {
  ParallelErrors errors;
#pragma omp parallel for num_threads(2) schedule(dynamic, 1)
  for (int i = 0; i < 200; ++i)
    errors.Run([&] {
      if (i == 137) throw std::runtime_error("iteration 137 failed");
    });
  ASSERT_TRUE(errors.Failed());
  try {
    errors.Rethrow();
    FAIL() << "Rethrow did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "iteration 137 failed");
  }
}

TEST(ParallelErrors, BadAllocKeepsItsType) {
  ParallelErrors errors;
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 64; ++i)
    errors.Run([&] {
      if (i == 5) throw std::bad_alloc();
    });
  EXPECT_THROW(errors.Rethrow(), std::bad_alloc);
}

TEST(ParallelErrors, EveryIterationThrowingGivesOneOfThemAndSkipsTheRest) {
  ParallelErrors errors;
  std::atomic<int> ran{0};
#pragma omp parallel for num_threads(2) schedule(dynamic, 1)
  for (int i = 0; i < 10000; ++i)
    errors.Run([&] {
      ++ran;
      throw std::invalid_argument("i=" + std::to_string(i));
    });
  EXPECT_THROW(errors.Rethrow(), std::invalid_argument);
  // After the first failure a thread runs no new body: at most one per thread beyond the first.
  EXPECT_LE(ran.load(), 2 + 1);
}

}  // namespace
