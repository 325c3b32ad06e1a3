#include "sim_core/predictor/measured_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_core/common/constants.hpp"

namespace holdwatch::predictor {

MeasuredList::MeasuredList(const MeasuredListDef& def) : def_(def) {
  if (!(def_.bin > 0) || !(def_.max_window >= def_.bin) || !(def_.fallback_window > 0) ||
      !(def_.window_periods > 0) || !(def_.min_coverage > 0 && def_.min_coverage <= 1)) {
    throw std::invalid_argument(
        "measured list: need bin > 0, max_window >= bin, fallback_window > 0, window_periods > 0 "
        "and min_coverage in (0, 1]");
  }
  ring_.resize(static_cast<std::size_t>(std::ceil(def_.max_window / def_.bin)));
}

void MeasuredList::reset() {
  std::fill(ring_.begin(), ring_.end(), Bin{});
  next_ = filled_ = 0;
  open_ = {};
  started_ = false;
}

void MeasuredList::close_bins_until(double t) {
  // A gap longer than the ring leaves it all empty; no need to walk every missed bin.
  const double gap_bins = std::floor((t - open_end_) / def_.bin);
  if (gap_bins >= static_cast<double>(ring_.size())) {
    std::fill(ring_.begin(), ring_.end(), Bin{});
    filled_ = ring_.size();
    open_ = {};
    open_end_ += (gap_bins + 1) * def_.bin;
    return;
  }
  while (t >= open_end_) {
    ring_[next_] = open_;
    next_ = (next_ + 1) % ring_.size();
    filled_ = std::min(filled_ + 1, ring_.size());
    open_ = {};
    open_end_ += def_.bin;
  }
}

void MeasuredList::add(double t, double roll) {
  if (!std::isfinite(t) || !std::isfinite(roll)) return;
  if (!started_) {
    started_ = true;
    open_end_ = (std::floor(t / def_.bin) + 1) * def_.bin;
  } else if (t < open_end_ - def_.bin) {
    reset();  // time went back: a new time line
    add(t, roll);
    return;
  }
  close_bins_until(t);
  open_.sum += roll;
  ++open_.count;
}

double MeasuredList::window_for(double natural_frequency) const {
  const double w = natural_frequency > 0 && std::isfinite(natural_frequency)
                       ? def_.window_periods * 2 * kPi / natural_frequency
                       : def_.fallback_window;
  return std::min(w, def_.max_window);
}

ListEstimate MeasuredList::estimate(double window) const {
  ListEstimate e;
  const std::size_t want = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(std::min(window, def_.max_window) / def_.bin)), 1,
      ring_.size());
  e.window = static_cast<double>(want) * def_.bin;
  if (!def_.enabled || filled_ < want) return e;
  double sum = 0;
  std::size_t covered = 0;
  for (std::size_t k = 1; k <= want; ++k) {
    const Bin& b = ring_[(next_ + ring_.size() - k) % ring_.size()];
    if (b.count == 0) continue;
    // Each bin weighs the same whatever its sample count, so an uneven IMU rate within a
    // period does not tilt the mean towards one side of the roll.
    sum += b.sum / b.count;
    e.samples += b.count;
    ++covered;
  }
  if (static_cast<double>(covered) < def_.min_coverage * static_cast<double>(want)) return e;
  e.list = sum / static_cast<double>(covered);
  e.valid = true;
  return e;
}

}  // namespace holdwatch::predictor
