// Linear (Airy) wave dispersion relation omega^2 = g k tanh(k h).
#pragma once

#include <limits>

namespace holdwatch::waves {

/// Water depth that selects the deep-water relation omega^2 = g k [m].
constexpr double kDeepWater = std::numeric_limits<double>::infinity();

/// Wave number k [rad/m] of a wave of angular frequency omega [rad/s] in water of depth
/// depth [m] (kDeepWater, or any depth <= 0, means deep water). Solved by Newton's method on
/// x tanh x = k0 h (x = k h) from Fenton's explicit approximation, which converges in a few
/// iterations for every k0 h; omega <= 0 gives 0.
double wave_number(double omega, double depth);

/// Angular frequency omega [rad/s] of wave number k [rad/m] at depth [m] (inverse of
/// wave_number).
double angular_frequency(double k, double depth);

/// Phase speed omega / k [m/s]; 0 for omega <= 0.
double phase_speed(double omega, double depth);

}  // namespace holdwatch::waves
