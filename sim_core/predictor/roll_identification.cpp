#include "sim_core/predictor/roll_identification.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "sim_core/common/constants.hpp"

namespace holdwatch::predictor {

RollIdentifier::RollIdentifier(const RollIdentificationDef& def) : def_(def) {
  if (def_.order < 2 || def_.order > kMaxOrder) throw std::invalid_argument("AR order must be 2..8");
  if (!(def_.step > 0) || !(def_.memory > def_.step)) throw std::invalid_argument("step > 0 and memory > step");
  lambda_ = 1.0 - def_.step / def_.memory;
  theta_ = Eigen::VectorXd::Zero(def_.order);
  p_ = Eigen::MatrixXd::Identity(def_.order, def_.order) * 1e3;
}

void RollIdentifier::add(double t, double roll) {
  if (!std::isfinite(t) || !std::isfinite(roll) || t <= last_t_) {
    ++rejected_;
    return;
  }
  if (!started_) {
    started_ = true;
    next_t_ = t;
    last_t_ = t;
    last_roll_ = roll;
  }
  // Linear interpolation onto the fixed grid.
  while (next_t_ <= t) {
    const double w = t > last_t_ ? (next_t_ - last_t_) / (t - last_t_) : 1.0;
    add_resampled(last_roll_ + w * (roll - last_roll_));
    next_t_ += def_.step;
  }
  last_t_ = t;
  last_roll_ = roll;
}

void RollIdentifier::add_resampled(double roll) {
  const int p = def_.order;
  ++samples_;
  // Running mean and variance with the same memory.
  const double alpha = 1.0 - lambda_;
  if (samples_ == 1) {
    mean_ = roll;
  } else {
    const double d = roll - mean_;
    mean_ += alpha * d;
    var_ = (1 - alpha) * (var_ + alpha * d * d);
  }
  if (history_count_ >= p) {
    Eigen::VectorXd x(p);
    for (int k = 0; k < p; ++k) x[k] = history_[k] - mean_;
    const double y = roll - mean_;
    const double err = y - theta_.dot(x);
    const Eigen::VectorXd px = p_ * x;
    const double denom = lambda_ + x.dot(px);
    const Eigen::VectorXd gain = px / denom;
    theta_ += gain * err;
    p_ = (p_ - gain * px.transpose()) / lambda_;
    innovation_var_ = lambda_ * innovation_var_ + (1 - lambda_) * err * err;
  }
  for (int k = kMaxOrder - 1; k > 0; --k) history_[k] = history_[k - 1];
  history_[0] = roll;
  if (history_count_ < kMaxOrder) ++history_count_;
}

RollModelEstimate RollIdentifier::estimate() const {
  RollModelEstimate e;
  e.roll_std = std::sqrt(var_);
  e.mean_roll = mean_;
  e.innovation_std = std::sqrt(innovation_var_);
  const int p = def_.order;
  if (static_cast<double>(samples_) * def_.step < def_.min_history) return e;
  // Poles: eigenvalues of the companion matrix of z^p - a1 z^{p-1} - ... - ap.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(p, p);
  for (int k = 0; k < p; ++k) companion(0, k) = theta_[k];
  for (int k = 1; k < p; ++k) companion(k, k - 1) = 1.0;
  const Eigen::VectorXcd poles = companion.eigenvalues();
  double best_radius = -1;
  std::complex<double> best;
  for (int k = 0; k < p; ++k) {
    const std::complex<double> z = poles[k];
    if (z.imag() <= 1e-9) continue;  // one of each complex pair
    if (std::abs(z) > best_radius) {
      best_radius = std::abs(z);
      best = z;
    }
  }
  if (best_radius <= 0 || best_radius >= 1.0) return e;  // no stable oscillatory pole
  const std::complex<double> s = std::log(best) / def_.step;
  const double wn = std::abs(s);
  e.natural_frequency = wn;
  e.damping_ratio = -s.real() / wn;
  e.valid = std::isfinite(wn) && wn > 0;
  return e;
}

double RollIdentifier::spectrum(double omega) const {
  std::complex<double> a(1.0, 0.0);
  for (int k = 0; k < def_.order; ++k) a -= theta_[k] * std::exp(std::complex<double>(0, -omega * def_.step * (k + 1)));
  return innovation_var_ * def_.step / (kPi * std::norm(a));
}

std::array<double, RollIdentifier::kMaxOrder> RollIdentifier::recent() const { return history_; }

RollFuture::RollFuture(const RollIdentifier& id, double total_roll_inertia, std::uint64_t seed)
    : rng_(seed) {
  const RollModelEstimate e = id.estimate();
  order_ = id.def().order;
  h_ = id.def().step;
  for (int k = 0; k < order_; ++k) a_[k] = id.coefficients()[k];
  hist_ = id.recent();
  sigma_ = e.innovation_std;
  // Input gain of a moment: scaled so that a steady moment lists the ship by exactly
  // dM / (I w_n^2) = dM / (Delta g GM), the static answer, whatever the fitted order; without a
  // trusted estimate, the free-inertia response h^2 / I.
  double sum_a = 0;
  for (int k = 0; k < order_; ++k) sum_a += a_[k];
  const double inv_i = total_roll_inertia > 0 ? 1.0 / total_roll_inertia : 0.0;
  input_gain_ = e.valid ? (1.0 - sum_a) * inv_i / (e.natural_frequency * e.natural_frequency)
                        : h_ * h_ * inv_i;
  // The recursion runs on deviations from the mean list; carry the mean separately.
  mean_ = e.mean_roll;
  for (int k = 0; k < RollIdentifier::kMaxOrder; ++k) hist_[k] -= mean_;
}

double RollFuture::advance(double cargo_moment_change) {
  double next = sigma_ * rng_.normal() + cargo_moment_change * input_gain_;
  for (int k = 0; k < order_; ++k) next += a_[k] * hist_[k];
  for (int k = RollIdentifier::kMaxOrder - 1; k > 0; --k) hist_[k] = hist_[k - 1];
  hist_[0] = next;
  return next + mean_;
}

}  // namespace holdwatch::predictor
