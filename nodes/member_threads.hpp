#pragma once
// The forecast members' executor of the nodes and the CLI: `threads` std::threads (at most one
// per member), each running every threads-th member, joined before it returns.

#include "sim_core/predictor/member_executor.hpp"

namespace holdwatch::nodes {

/// threads >= 1; 1 runs the members in turn on the calling thread.
predictor::MemberExecutor member_threads(int threads);

}  // namespace holdwatch::nodes
