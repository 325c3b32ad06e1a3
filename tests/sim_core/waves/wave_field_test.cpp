#include "sim_core/waves/wave_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_core/common/constants.hpp"
#include "sim_core/waves/roll_excitation.hpp"

namespace holdwatch::waves {
namespace {

JonswapSeaDef sea(double hs, double tp, std::uint64_t seed = 7) {
  JonswapSeaDef d;
  d.spectrum.significant_height = hs;
  d.spectrum.peak_period = tp;
  d.seed = seed;
  return d;
}

TEST(RegularWave, ElevationSlopeAndRatesMatchAiry) {
  RegularWaveDef def;
  def.amplitude = 1.5;
  def.omega = 0.7;
  def.phase = 0.3;
  def.depth = 25.0;
  const WaveField f = WaveField::regular(def);
  const double k = wave_number(def.omega, def.depth);
  const double eps = 1e-5;
  for (double t : {0.0, 1.3, 17.0}) {
    for (double x : {-20.0, 0.0, 33.0}) {
      const double theta = k * x - def.omega * t + def.phase;
      const WaveSample s = f.sample(x, t);
      EXPECT_NEAR(s.elevation, def.amplitude * std::cos(theta), 1e-12);
      EXPECT_NEAR(f.elevation(x, t), s.elevation, 1e-12);
      EXPECT_NEAR(f.slope(x, t), s.slope, 1e-12);
      EXPECT_NEAR(s.slope, (f.elevation(x + eps, t) - f.elevation(x - eps, t)) / (2 * eps), 1e-8);
      EXPECT_NEAR(s.elevation_rate, (f.elevation(x, t + eps) - f.elevation(x, t - eps)) / (2 * eps),
                  1e-8);
      EXPECT_NEAR(
          s.elevation_accel,
          (f.sample(x, t + eps).elevation_rate - f.sample(x, t - eps).elevation_rate) / (2 * eps),
          1e-7);
      EXPECT_NEAR(s.slope_rate, (f.slope(x, t + eps) - f.slope(x, t - eps)) / (2 * eps), 1e-8);
      // Surface particle velocity a w coth(k h) cos(theta).
      EXPECT_NEAR(s.horizontal_velocity,
                  def.amplitude * def.omega / std::tanh(k * def.depth) * std::cos(theta), 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(f.variance(), 0.5 * def.amplitude * def.amplitude);
}

TEST(RegularWave, RejectsBadInput) {
  RegularWaveDef def;
  def.omega = 0.0;
  EXPECT_THROW(WaveField::regular(def), std::invalid_argument);
  EXPECT_THROW(WaveField::jonswap(sea(0.0, 10.0)), std::invalid_argument);
}

TEST(Jonswap, SpectrumIntegratesToHsSquaredOver16AndPeaksAtOmegaP) {
  JonswapSpectrum s;
  s.significant_height = 4.0;
  s.peak_period = 11.0;
  double m0 = 0.0;
  double best = 0.0;
  double best_w = 0.0;
  const double dw = 1e-4;
  for (double w = dw; w < 20.0; w += dw) {
    const double d = s.density(w);
    m0 += d * dw;
    if (d > best) {
      best = d;
      best_w = w;
    }
  }
  EXPECT_NEAR(m0, 1.0, 0.02);  // Hs^2/16 = 1 m^2 (the formula's normalisation, ~1 %)
  EXPECT_NEAR(best_w, s.peak_frequency(), 2 * dw);
}

// P5: the realised sea has m0 = Hs^2/16 within 3 % and its peak at w_p.
TEST(JonswapSea, RealisedVarianceAndPeak) {
  const JonswapSeaDef def = sea(3.0, 10.0);
  const WaveField f = WaveField::jonswap(def);
  ASSERT_EQ(f.size(), 300u);
  const double target = 9.0 / 16.0;
  EXPECT_NEAR(f.variance() / target, 1.0, 0.03);

  // Component spectrum estimate a^2 / (2 dw) peaks in the bin holding w_p.
  const double wp = def.spectrum.peak_frequency();
  std::size_t ipk = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double si = f.amplitudes()[i] * f.amplitudes()[i] / (2 * f.bin_widths()[i]);
    const double sp = f.amplitudes()[ipk] * f.amplitudes()[ipk] / (2 * f.bin_widths()[ipk]);
    if (si > sp) ipk = i;
  }
  EXPECT_NEAR(f.frequencies()[ipk], wp, 2.0 * f.bin_widths()[ipk]);

  // A 6 h record sampled at 0.5 s: variance and band-averaged periodogram peak.
  const double dt = 0.5;
  const int n = 43200;
  std::vector<double> eta(n);
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    eta[i] = f.elevation(0.0, i * dt);
    sum += eta[i];
    sum2 += eta[i] * eta[i];
  }
  const double mean = sum / n;
  EXPECT_NEAR((sum2 / n - mean * mean) / target, 1.0, 0.03);
  EXPECT_NEAR(mean, 0.0, 0.01);

  // Periodogram on 12 segments of 30 min, averaged over 0.02 rad/s bands.
  const int segments = 12;
  const int len = n / segments;
  double best = 0.0;
  double best_w = 0.0;
  for (double w = 0.3; w < 1.5; w += 0.02) {
    double power = 0.0;
    for (double wf = w - 0.01; wf < w + 0.0099; wf += 0.0025) {
      for (int sg = 0; sg < segments; ++sg) {
        double re = 0.0;
        double im = 0.0;
        for (int i = 0; i < len; ++i) {
          const double t = i * dt;
          re += eta[sg * len + i] * std::cos(wf * t);
          im += eta[sg * len + i] * std::sin(wf * t);
        }
        power += re * re + im * im;
      }
    }
    if (power > best) {
      best = power;
      best_w = w;
    }
  }
  EXPECT_NEAR(best_w, wp, 0.03);
}

// The record must not repeat within a 24 h voyage: the autocorrelation sum a^2 cos(w tau)/sum a^2
// stays at noise level for lags from 10 min to 24 h, while an equally spaced discretisation
// with the same count correlates fully at 2 pi / dw.
TEST(JonswapSea, NoRepeatWithin24Hours) {
  const JonswapSeaDef def = sea(3.0, 10.0);
  const WaveField f = WaveField::jonswap(def);
  double worst = 0.0;
  for (double tau = 600.0; tau <= 86400.0; tau += 1.0) {
    worst = std::max(worst, std::abs(f.autocorrelation(tau)));
  }
  EXPECT_LT(worst, 0.5);

  // Control: equal spacing over the same band.
  const double wp = def.spectrum.peak_frequency();
  const double dw = (def.omega_max_factor - def.omega_min_factor) * wp / def.component_count;
  const double lo = std::round(def.omega_min_factor * wp / dw) * dw;  // on the dw lattice
  const double repeat = 2.0 * kPi / dw;
  double num = 0.0;
  double den = 0.0;
  for (int i = 0; i < def.component_count; ++i) {
    const double w = lo + i * dw;
    const double a2 = 2.0 * def.spectrum.density(w) * dw;
    num += a2 * std::cos(w * repeat);
    den += a2;
  }
  EXPECT_GT(std::abs(num / den), 0.99);
  EXPECT_LT(repeat, 86400.0);
  // The realised record at that lag is uncorrelated as well.
  double c = 0.0;
  double v = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double t = 0.5 * i;
    c += f.elevation(0.0, t) * f.elevation(0.0, t + repeat);
    v += f.elevation(0.0, t) * f.elevation(0.0, t);
  }
  EXPECT_LT(std::abs(c / v), 0.5);
}

TEST(JonswapSea, SeedDeterminesTheRealisation) {
  const WaveField a = WaveField::jonswap(sea(2.0, 9.0, 11));
  const WaveField b = WaveField::jonswap(sea(2.0, 9.0, 11));
  const WaveField c = WaveField::jonswap(sea(2.0, 9.0, 12));
  EXPECT_EQ(a.phases(), b.phases());
  EXPECT_EQ(a.frequencies(), b.frequencies());
  EXPECT_EQ(a.elevation(3.0, 1234.5), b.elevation(3.0, 1234.5));
  EXPECT_NE(a.phases(), c.phases());
  // Frequencies are jittered: no two bins share a width-to-offset ratio.
  EXPECT_NE(a.frequencies()[1] - a.frequencies()[0], a.frequencies()[2] - a.frequencies()[1]);
}

TEST(BeamSeaExcitation, EffectiveSlopeCoefficientFollowsIsCode) {
  EXPECT_NEAR(effective_wave_slope_coefficient(12.8, 12.8), 0.73, 1e-12);  // G at waterline
  EXPECT_NEAR(effective_wave_slope_coefficient(10.58, 12.8), 0.73 + 0.6 * (-2.22 / 12.8), 1e-12);
  EXPECT_DOUBLE_EQ(effective_wave_slope_coefficient(30.0, 5.0), 1.0);  // capped
  EXPECT_THROW(effective_wave_slope_coefficient(1.0, 0.0), std::invalid_argument);
}

TEST(BeamSeaExcitation, MomentIsDeltaGGMKappaTimesSlope) {
  RegularWaveDef def;
  def.amplitude = 2.0;
  def.omega = 0.5;
  const WaveField f = WaveField::regular(def);
  const double delta = 6.0e7;
  const double gm = 2.5;
  const double kappa = 0.7;
  const BeamSeaRollExcitation ex(f, delta, gm, kappa);
  EXPECT_DOUBLE_EQ(ex.coefficient(), delta * kGravity * gm * kappa);
  for (double t : {0.0, 2.0, 5.5}) {
    EXPECT_DOUBLE_EQ(ex.moment(t), ex.coefficient() * f.slope(0.0, t));
  }
  // Surface rising towards port (positive slope) drives positive roll.
  const double t_up = 0.5 * kPi / def.omega;  // slope = -a k sin(-w t) = a k at w t = pi/2
  EXPECT_GT(f.slope(0.0, t_up), 0.0);
  EXPECT_GT(ex.moment(t_up), 0.0);
}

}  // namespace
}  // namespace holdwatch::waves
