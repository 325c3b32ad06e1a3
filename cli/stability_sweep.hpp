// The numerical-stability sweep (mission request 2): the stiff and extreme cases of every
// component, each run briefly and classified as stable (finite, bounded, nothing escaped),
// refused (a clear error before anything ran) or failed (anything else).
#pragma once

#include <string>
#include <vector>

namespace holdwatch::cli {

struct SweepRow {
  std::string component;
  std::string case_name;
  std::string outcome;  ///< "stable", "refused" or "failed"
  std::string detail;   ///< what was checked, or the refusal / failure message
  double seconds = 0;
};

/// Runs every case; `quick` shortens the runs (the test suite's version).
std::vector<SweepRow> stability_sweep(bool quick);

}  // namespace holdwatch::cli
