// The stochastic EnKF analysis against the Kalman filter's answer in the linear Gaussian case,
// its localisation mask, its relaxation to the prior spread, and refused input.
#include "sim_core/predictor/ensemble_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace holdwatch::predictor {
namespace {

struct Moments {
  double mean = 0, sd = 0;
};
Moments moments(const Eigen::RowVectorXd& x) {
  Moments m;
  m.mean = x.mean();
  m.sd = std::sqrt((x.array() - m.mean).square().sum() / static_cast<double>(x.size() - 1));
  return m;
}

// A scalar x ~ N(1, 0.5^2) observed directly (y = 2, sigma_o = 0.5), and z = 2 x observed only
// through its covariance with x; the third row is masked off.
struct Case {
  Eigen::MatrixXd state;
  EnsembleAnalysisInput in;
};
Case linear_gaussian(int members, double alpha) {
  Random draw(17);
  Case c;
  c.state.resize(3, members);
  for (int k = 0; k < members; ++k) {
    const double x = 1.0 + 0.5 * draw.normal();
    c.state(0, k) = x;
    c.state(1, k) = 2 * x;
    c.state(2, k) = x;
  }
  c.in.predicted = c.state.row(0);
  c.in.observed = Eigen::VectorXd::Constant(1, 2.0);
  c.in.error_sd = Eigen::VectorXd::Constant(1, 0.5);
  c.in.mask = Eigen::MatrixXd::Zero(3, 1);
  c.in.mask(0, 0) = 1;
  c.in.mask(1, 0) = 1;
  c.in.prior_spread_relaxation = alpha;
  return c;
}

TEST(EnsembleAnalysis, ALargeEnsembleGivesTheKalmanFiltersMeanAndSpread) {
  Case c = linear_gaussian(20000, 0.0);
  const Eigen::MatrixXd prior = c.state;
  Random random(5);
  ASSERT_TRUE(ensemble_analysis(c.state, c.in, random));
  // Kalman: gain 0.25 / (0.25 + 0.25) = 0.5, mean 1.5, variance 0.125.
  const Moments x = moments(c.state.row(0));
  EXPECT_NEAR(x.mean, 1.5, 0.02);
  EXPECT_NEAR(x.sd, std::sqrt(0.125), 0.01);
  const Moments z = moments(c.state.row(1));
  EXPECT_NEAR(z.mean, 3.0, 0.04) << "an unobserved variable follows through its covariance";
  EXPECT_NEAR(z.sd, 2 * std::sqrt(0.125), 0.02);
  EXPECT_EQ(c.state.row(2), prior.row(2)) << "a masked row is left alone";
}

TEST(EnsembleAnalysis, RelaxationToThePriorSpreadKeepsTheSpreadAndMovesTheMean) {
  Case c = linear_gaussian(20000, 1.0);
  const Moments before = moments(c.state.row(0));
  Random random(5);
  ASSERT_TRUE(ensemble_analysis(c.state, c.in, random));
  const Moments after = moments(c.state.row(0));
  EXPECT_NEAR(after.mean, 1.5, 0.02);
  EXPECT_NEAR(after.sd, before.sd, 1e-9);
  Case half = linear_gaussian(20000, 0.5);
  Random random_half(5);
  ASSERT_TRUE(ensemble_analysis(half.state, half.in, random_half));
  EXPECT_NEAR(moments(half.state.row(0)).sd, 0.5 * before.sd + 0.5 * std::sqrt(0.125), 0.01);
}

TEST(EnsembleAnalysis, TheSameSeedGivesTheSameAnalysis) {
  Case a = linear_gaussian(16, 0.5), b = linear_gaussian(16, 0.5);
  Random ra(9), rb(9);
  ASSERT_TRUE(ensemble_analysis(a.state, a.in, ra));
  ASSERT_TRUE(ensemble_analysis(b.state, b.in, rb));
  EXPECT_EQ(a.state, b.state);
}

TEST(EnsembleAnalysis, BadInputIsRefusedAndTheStateKept) {
  Random random(1);
  {
    Case c = linear_gaussian(1, 0.5);
    const Eigen::MatrixXd prior = c.state;
    EXPECT_FALSE(ensemble_analysis(c.state, c.in, random)) << "one member has no covariance";
    EXPECT_EQ(c.state, prior);
  }
  {
    Case c = linear_gaussian(8, 0.5);
    c.in.mask = Eigen::MatrixXd::Ones(2, 1);
    EXPECT_FALSE(ensemble_analysis(c.state, c.in, random)) << "mask of the wrong shape";
  }
  {
    Case c = linear_gaussian(8, 0.5);
    c.in.error_sd(0) = 0;
    EXPECT_FALSE(ensemble_analysis(c.state, c.in, random)) << "no observation error";
  }
  {
    Case c = linear_gaussian(8, 0.5);
    const Eigen::MatrixXd prior = c.state;
    c.in.observed(0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(ensemble_analysis(c.state, c.in, random));
    EXPECT_EQ(c.state, prior);
  }
}

}  // namespace
}  // namespace holdwatch::predictor
