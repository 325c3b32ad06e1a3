// The analysis step of the ensemble nowcast: a stochastic ensemble Kalman filter with perturbed
// observations (Burgers, van Leeuwen and Evensen 1998; Evensen, "Data Assimilation: The Ensemble
// Kalman Filter", 2009, ch. 9), localised by a mask and followed by relaxation to the prior
// spread (RTPS, Whitaker and Hamill 2012).
//
// Design notes
// * Why a stochastic EnKF and not a particle filter: a hold's state is a few hundred particle
//   saturations and the ensemble holds 8-16 members, far too few for a particle filter's weights
//   not to collapse onto one member; the EnKF needs only the members' covariance between what is
//   observed (the suction at each sensor) and what is corrected (the saturation of the whole
//   cargo and near each sensor). The perturbed observations keep the analysis spread right for
//   a linear model (a deterministic square-root filter would do as well; with one to four
//   observations per hold the stochastic form is the simpler one).
// * Localisation by a mask (Houtekamer and Mitchell 1998): state variable i is updated only by
//   the observations mask(i, j) = 1. With 8 members the sample covariance between a sensor's
//   reading and the saturation at another sensor is mostly noise, so the saturation near sensor
//   j sees only sensor j, and the cargo-wide saturation only the readings that carry cargo-wide
//   information.
// * RTPS: the readings arrive every analysis interval for hours, while the model's own error
//   (a coarse bed, a wrong compaction rate) is not in the ensemble; without relaxation the
//   spread collapses and the filter stops listening. Each row's analysis anomalies are scaled
//   so that its spread is alpha sigma_b + (1 - alpha) sigma_a.
#pragma once

#include <Eigen/Dense>

#include "sim_core/common/random.hpp"

namespace holdwatch::predictor {

struct EnsembleAnalysisInput {
  Eigen::MatrixXd predicted;  ///< observations as each member predicts them [observation][member]
  Eigen::VectorXd observed;   ///< the observations
  Eigen::VectorXd error_sd;   ///< their error standard deviations (> 0)
  /// mask(i, j) != 0: state variable i is updated by observation j [state][observation].
  Eigen::MatrixXd mask;
  double prior_spread_relaxation = 0.5;  ///< RTPS alpha in [0, 1]
};

/// Updates `state` [variable][member] in place. Returns false (and leaves it unchanged) when the
/// shapes disagree, there are fewer than two members, or an input is not finite.
bool ensemble_analysis(Eigen::MatrixXd& state, const EnsembleAnalysisInput& in, Random& random);

}  // namespace holdwatch::predictor
