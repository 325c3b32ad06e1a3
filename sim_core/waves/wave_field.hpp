// Long-crested linear wave field: a sum of Airy components travelling along +x_w.
//
// Design: a regular wave is a field of one component, an irregular JONSWAP sea a field of many;
// both evaluate through the same loop over precomputed per-component constants (amplitude
// products, wave numbers, phases) held as struct-of-arrays, so sample() is one sin/cos pair per
// component and allocates nothing.
//
// Irregular sea discretisation (physics.md section 3): the band [f_lo w_p, f_hi w_p] (default
// 0.5 to 5 w_p, which holds all but ~0.3 % of the JONSWAP energy) is cut into N bins of equal
// width in log(w) (so Delta w_i grows with w and bins are densest near the peak); each
// component's frequency is drawn uniformly inside its bin ("jittered", seeded
// holdwatch::Random), a_i = sqrt(2 S(w_i) Delta w_i) with Delta w_i that bin's width, and a
// uniform random phase. Equal spacing would repeat the record after 2 pi / Delta w (~20 min
// for 300 components at T_p = 10 s); with jittered frequencies there is no common period and
// the autocorrelation stays at the 1/sqrt(N_eff) noise level over a 24 h voyage (worst
// |R(tau)|/R(0) for 10 min < tau < 24 h is 0.31-0.36 over seeds for N = 300; tested < 0.5).
// Default N = 300.
//
// Hull use: for beam seas x_w is the hull's +y axis (waves travelling from starboard to port)
// and the hull sits at x_w = 0.
#pragma once

#include <cstdint>
#include <vector>

#include "sim_core/waves/dispersion.hpp"
#include "sim_core/waves/jonswap.hpp"

namespace holdwatch::waves {

/// One regular Airy wave eta = a cos(k x - w t + phase).
struct RegularWaveDef {
  double amplitude = 1.0;     ///< a [m]
  double omega = 0.6;         ///< w [rad/s]
  double phase = 0.0;         ///< phase at x = 0, t = 0 [rad]
  double depth = kDeepWater;  ///< water depth h [m]; kDeepWater for deep water
};

/// An irregular long-crested sea sampled from a JONSWAP spectrum.
struct JonswapSeaDef {
  JonswapSpectrum spectrum;       ///< target spectrum
  int component_count = 300;      ///< N [-]
  double omega_min_factor = 0.5;  ///< lower band edge as a multiple of w_p [-]
  double omega_max_factor = 5.0;  ///< upper band edge as a multiple of w_p [-]
  double depth = kDeepWater;      ///< water depth h [m]
  std::uint64_t seed = 1;         ///< seeds frequency jitter and phases
};

/// Surface quantities at one point and time (linear theory, at z = 0).
struct WaveSample {
  double elevation = 0.0;            ///< eta [m]
  double elevation_rate = 0.0;       ///< d eta / dt [m/s]
  double elevation_accel = 0.0;      ///< d2 eta / dt2 [m/s^2]
  double slope = 0.0;                ///< d eta / dx_w [-] (rad for small slopes)
  double slope_rate = 0.0;           ///< d2 eta / dx_w dt [1/s]
  double horizontal_velocity = 0.0;  ///< surface particle velocity along x_w [m/s]
  double horizontal_accel = 0.0;     ///< its time derivative [m/s^2]
};

class WaveField {
 public:
  /// Calm water (no components).
  WaveField() = default;
  /// Throws std::invalid_argument for a negative amplitude or non-positive frequency.
  static WaveField regular(const RegularWaveDef& def);
  /// Throws std::invalid_argument for non-positive H_s, T_p, N or an empty band.
  static WaveField jonswap(const JonswapSeaDef& def);

  /// All surface quantities at x_w [m], time t [s]. No allocation.
  WaveSample sample(double x, double t) const;
  /// eta [m] only.
  double elevation(double x, double t) const;
  /// d eta / dx_w [-] only (the roll excitation needs just this).
  double slope(double x, double t) const;

  /// Zeroth spectral moment of the components, sum a_i^2 / 2 [m^2] (the variance of eta over
  /// an infinitely long record).
  double variance() const;
  /// Normalised autocorrelation of eta at lag tau [s]: sum a_i^2 cos(w_i tau) / sum a_i^2.
  double autocorrelation(double tau) const;

  std::size_t size() const { return omega_.size(); }
  double depth() const { return depth_; }
  // Per-component data, each (size() x 1).
  const std::vector<double>& amplitudes() const { return amplitude_; }  ///< a_i [m]
  const std::vector<double>& frequencies() const { return omega_; }     ///< w_i [rad/s]
  const std::vector<double>& bin_widths() const { return bin_width_; }  ///< Delta w_i [rad/s]
  const std::vector<double>& wave_numbers() const { return k_; }        ///< k_i [rad/m]
  const std::vector<double>& phases() const { return phase_; }          ///< phase_i [rad]

 private:
  void add_component(double amplitude, double omega, double bin_width, double phase);

  double depth_ = kDeepWater;
  std::vector<double> amplitude_;
  std::vector<double> omega_;
  std::vector<double> bin_width_;
  std::vector<double> k_;
  std::vector<double> phase_;
  // Precomputed products: a k, a w, a w^2, a w coth(k h), a w^2 coth(k h).
  std::vector<double> ak_;
  std::vector<double> aw_;
  std::vector<double> aw2_;
  std::vector<double> u_amp_;
  std::vector<double> du_amp_;
};

}  // namespace holdwatch::waves
