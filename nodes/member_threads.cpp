#include "nodes/member_threads.hpp"

#include <algorithm>
#include <thread>
#include <vector>

namespace holdwatch::nodes {

predictor::MemberExecutor member_threads(int threads) {
  return [threads](int count, const std::function<void(int)>& run_member) {
    const int workers = std::max(1, std::min(threads, count));
    if (workers == 1) {
      predictor::run_members_in_turn(count, run_member);
      return;
    }
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(workers));
    for (int w = 0; w < workers; ++w) {
      pool.emplace_back([&run_member, w, workers, count] {
        for (int m = w; m < count; m += workers) run_member(m);
      });
    }
    for (std::thread& t : pool) t.join();
  };
}

}  // namespace holdwatch::nodes
