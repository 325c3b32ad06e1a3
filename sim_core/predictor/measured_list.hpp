// The ship's measured list: the IMU roll averaged over whole roll periods.
//
// Design note. The mean roll over a window is the most direct observation there is of the
// heeling moment every hold's cargo puts on the ship together (plus wind and ballast): a cargo
// shift that has happened shows in it at once, whatever the cargo models think. The window is
// a whole number of identified roll periods, so a regular roll averages out exactly; in an
// irregular sea the mean of a narrow-band roll of standard deviation sigma over T seconds
// scatters by about sigma sqrt(4 zeta / (w_n T)) (the low-frequency end of the response
// spectrum), about 0.25 sigma over two periods at zeta 0.1. Until a roll period is identified
// the window is a fixed length. Samples are box-averaged into bins of fixed length first so the
// window's content is a fixed-size ring (no allocation per sample) and an IMU gap shows as
// empty bins: an estimate needs most of its window covered.
#pragma once

#include <cstddef>
#include <vector>

namespace holdwatch::predictor {

struct MeasuredListDef {
  bool enabled = true;
  double window_periods = 2;    ///< averaging window in identified roll periods [-]
  double fallback_window = 30;  ///< window while no roll period is identified [s]
  double max_window = 120;      ///< longest window kept [s]
  double bin = 0.5;             ///< box-average bin [s]
  double min_coverage = 0.8;    ///< share of the window's bins that must hold samples [-]
};

struct ListEstimate {
  bool valid = false;
  double list = 0;    ///< mean roll over the window, signed (positive: starboard down) [rad]
  double window = 0;  ///< the window it was averaged over [s]
  int samples = 0;    ///< IMU samples in the window
};

class MeasuredList {
 public:
  /// Throws std::invalid_argument when the definition is inconsistent.
  explicit MeasuredList(const MeasuredListDef& def = {});
  /// One roll sample at time t [s]; samples arrive in time order (a reset starts afresh).
  void add(double t, double roll);
  void reset();
  /// The mean roll over the last `window` seconds (clamped to max_window) up to the newest
  /// complete bin.
  ListEstimate estimate(double window) const;
  /// The window for a roll of natural frequency w_n [rad/s] (<= 0: none identified) [s].
  double window_for(double natural_frequency) const;

 private:
  struct Bin {
    double sum = 0;
    int count = 0;
  };
  void close_bins_until(double t);

  MeasuredListDef def_;
  std::vector<Bin> ring_;  ///< complete bins, newest at next_ - 1
  std::size_t next_ = 0, filled_ = 0;
  Bin open_;
  double open_end_ = 0;  ///< end time of the open bin [s]
  bool started_ = false;
};

}  // namespace holdwatch::predictor
