#include "sim_core/predictor/ensemble_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace holdwatch::predictor {

bool ensemble_analysis(Eigen::MatrixXd& state, const EnsembleAnalysisInput& in, Random& random) {
  const Eigen::Index n = state.rows(), m = state.cols(), p = in.observed.size();
  if (m < 2 || in.predicted.rows() != p || in.predicted.cols() != m || in.error_sd.size() != p ||
      in.mask.rows() != n || in.mask.cols() != p) {
    return false;
  }
  if (!state.allFinite() || !in.predicted.allFinite() || !in.observed.allFinite() ||
      !in.error_sd.allFinite() || (in.error_sd.array() <= 0).any()) {
    return false;
  }
  const double alpha = std::clamp(in.prior_spread_relaxation, 0.0, 1.0);
  const double scale = 1.0 / static_cast<double>(m - 1);
  const Eigen::VectorXd x_mean = state.rowwise().mean();
  const Eigen::VectorXd y_mean = in.predicted.rowwise().mean();
  const Eigen::MatrixXd x_anomaly = state.colwise() - x_mean;
  const Eigen::MatrixXd y_anomaly = in.predicted.colwise() - y_mean;
  const Eigen::MatrixXd c_xy = scale * x_anomaly * y_anomaly.transpose();  // n x p
  const Eigen::MatrixXd c_yy = scale * y_anomaly * y_anomaly.transpose();  // p x p
  // Perturbed observations, one draw per observation and member, shared by every state row.
  Eigen::MatrixXd innovation(p, m);
  for (Eigen::Index j = 0; j < p; ++j) {
    for (Eigen::Index k = 0; k < m; ++k) {
      innovation(j, k) = in.observed(j) + in.error_sd(j) * random.normal() - in.predicted(j, k);
    }
  }
  Eigen::MatrixXd analysed = state;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<Eigen::Index> used;
    for (Eigen::Index j = 0; j < p; ++j) {
      if (in.mask(i, j) != 0) used.push_back(j);
    }
    if (used.empty()) continue;
    const Eigen::Index q = static_cast<Eigen::Index>(used.size());
    Eigen::MatrixXd s(q, q);
    Eigen::RowVectorXd c(q);
    Eigen::MatrixXd d(q, m);
    for (Eigen::Index a = 0; a < q; ++a) {
      c(a) = c_xy(i, used[a]);
      d.row(a) = innovation.row(used[a]);
      for (Eigen::Index b = 0; b < q; ++b) s(a, b) = c_yy(used[a], used[b]);
      s(a, a) += in.error_sd(used[a]) * in.error_sd(used[a]);
    }
    // K_i = c S^-1 (S symmetric positive definite: the observation errors are > 0).
    const Eigen::RowVectorXd gain = s.ldlt().solve(c.transpose()).transpose();
    analysed.row(i) += gain * d;
    // RTPS: the row's spread relaxed towards its prior spread.
    const double sigma_b = std::sqrt(scale * x_anomaly.row(i).squaredNorm());
    const double mean_a = analysed.row(i).mean();
    const Eigen::RowVectorXd anomaly_a = analysed.row(i).array() - mean_a;
    const double sigma_a = std::sqrt(scale * anomaly_a.squaredNorm());
    if (sigma_a > 0) {
      const double factor = alpha * sigma_b / sigma_a + (1 - alpha);
      analysed.row(i) = (anomaly_a * factor).array() + mean_a;
    }
  }
  if (!analysed.allFinite()) return false;
  state = analysed;
  return true;
}

}  // namespace holdwatch::predictor
