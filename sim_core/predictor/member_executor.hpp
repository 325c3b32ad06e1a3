#pragma once
// How a forecast's members are spread over threads. sim_core starts no thread of its own
// (docs/architecture.md): the caller hands the forecast an executor that runs
// run_member(0 .. count-1), each exactly once, in any order and on any threads, and returns when
// all have run. Members write only their own results, so any executor gives the same forecast.
// nodes/member_threads.hpp has the node's, on a few std::threads.

#include <functional>

namespace holdwatch::predictor {

using MemberExecutor =
    std::function<void(int count, const std::function<void(int member)>& run_member)>;

/// Runs the members one after the other on the calling thread.
inline void run_members_in_turn(int count, const std::function<void(int member)>& run_member) {
  for (int m = 0; m < count; ++m) run_member(m);
}

}  // namespace holdwatch::predictor
