// JONSWAP wave spectrum in the form of physics.md section 3 (the ITTC form with T_p).
//
// S(w) = 320 Hs^2 / Tp^4 w^-5 exp(-1950 / (Tp^4 w^4)) gamma^A,
// A = exp(-((w / wp - 1) / (sigma sqrt 2))^2), wp = 2 pi / Tp.
// The constants 320 and 1950 already contain the JONSWAP normalisation for gamma = 3.3
// (320 / (2 pi)^4 = 0.205 = 5/16 * (1 - 0.287 ln 3.3)), so m0 = Hs^2 / 16 to about 1 % for the
// default gamma; other gamma values change m0 and are not renormalised (the formula is used as
// specified).
#pragma once

namespace holdwatch::waves {

struct JonswapSpectrum {
  double significant_height = 2.0;  ///< H_s [m]
  double peak_period = 10.0;        ///< T_p [s]
  double gamma = 3.3;               ///< peak enhancement factor [-]
  double sigma_low = 0.07;          ///< peak width for w <= w_p [-]
  double sigma_high = 0.09;         ///< peak width for w > w_p [-]

  /// Peak angular frequency w_p = 2 pi / T_p [rad/s].
  double peak_frequency() const;
  /// One-sided spectral density S(w) [m^2 s / rad]; 0 for w <= 0.
  double density(double omega) const;
};

}  // namespace holdwatch::waves
