// The forecast members' executor (nodes/member_threads.hpp): every member runs exactly once on
// any number of threads, and a forecast is the same whichever executor runs it.
#include "nodes/member_threads.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace holdwatch::nodes {
namespace {

TEST(MemberThreads, EveryMemberRunsExactlyOnceOnAnyNumberOfThreads) {
  for (const int threads : {1, 2, 3, 8}) {
    for (const int count : {0, 1, 5, 16}) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
      member_threads(threads)(count, [&](int m) { ++runs[static_cast<std::size_t>(m)]; });
      for (int m = 0; m < count; ++m) {
        EXPECT_EQ(runs[static_cast<std::size_t>(m)].load(), 1)
            << "member " << m << " of " << count << " on " << threads << " threads";
      }
    }
  }
}

}  // namespace
}  // namespace holdwatch::nodes
