// Contact friction of a moist fine-ore cargo as a function of its water (physics.md §2.6).
//
// Design note. The source research gives a tilt-test table (ClassNK) and two sets of published
// piecewise fits, one on moisture content MC (wet basis) and one on degree of saturation S. As
// published, the fits jump or turn upward at several breakpoints. The DEM needs curves that are
// continuous (no friction jump when a particle's water crosses a breakpoint) and monotone
// non-increasing (more water never means more friction), so each curve below is the published
// fit clamped to its plateau and floor. Where the pieces meet:
//
// friction_from_moisture (μ, MC wet basis):
//   0.9                                    MC <= 0.24
//   clamp(20 MC² - 12.6 MC + 2.772, 0.8, 0.9)
//                                          0.24 .. 0.34   the quadratic passes through the table
//                                                         at 0.24, 0.29 and 0.34 but dips to
//                                                         0.7875 at MC 0.315 between the last
//                                                         two; clamped to the 0.8 plateau, so
//                                                         it is 0.8 from MC 0.29 on
//   min(599320.6345 e^(-38.665 MC), 0.8)   0.34 .. 0.50   the exponential gives 1.17 at 0.34;
//                                                         clamped to the 0.8 plateau, it meets
//                                                         the plateau at MC 0.349843
//   0.0024080                              MC >= 0.50     floor: the fit's value at MC 0.50
//
// rolling_friction_from_moisture (μ_r):
//   clamp(-16.5 MC + 6.45, 0.02, 0.6) for every MC: the linear piece gives 0.675 at its start
//   (MC 0.35) and 0.015 at its end (MC 0.39); clamped, it meets the 0.6 plateau at MC 0.354545
//   and the 0.02 floor at MC 0.389697.
//
// friction_from_saturation (μ, degree of saturation S):
//   0.9                                    S <= 0.38
//   1.28 - S                               0.38 .. 0.48   ramp (see below)
//   min(599492 e^(-18.95 S), 0.8)          0.48 .. 1.0    the exponential gives 1.257 at its
//                                                         start S 0.69; clamped to the 0.8
//                                                         plateau it meets it at S 0.713825
//   0.0035310                              S >= 1.0       floor: the fit's value at S 1
//   The published fit steps from 0.9 to 0.8 at S 0.48, which no clamp can make continuous.
//   The step is replaced by a linear ramp of width 0.10 in S that ends at 0.48, so the 0.8
//   plateau that the liquefaction scene starts on (S0 = 0.5, μ 0.8 in physics.md §2.7) is kept
//   exactly. The width is that of the MC fit's step (MC 0.24 -> 0.29) mapped to saturation: the
//   saturation breakpoints of the published fits are twice the MC ones (0.48/0.24, 0.69/0.345,
//   0.80/0.40, 1.0/0.5).
//
// rolling_friction_from_saturation (μ_r):
//   clamp(-8.0 S + 6.45, 0.02, 0.6) for every S: the published linear piece gives 0.77 at its
//   start (S 0.71) and 0.05 at its end (S 0.80), then jumps to 0.02. Clamped and extended to the
//   floor, it meets the 0.6 plateau at S 0.73125 and the 0.02 floor at S 0.80375.
//
// Input outside the fitted range is clamped (drier: the dry plateau; wetter: the wet floor);
// ±infinity is clamped the same way. NaN throws std::invalid_argument: a NaN moisture or
// saturation is an upstream bug and no friction value would be right for it.
#pragma once

#include <array>
#include <cstddef>

namespace holdwatch::liquefaction {

/// The ClassNK tilt-test table of physics.md §2.6, for reports and tests.
struct FrictionTable {
  static constexpr std::size_t kRows = 12;
  std::array<double, kRows> moisture_content;  ///< MC, wet basis (water mass / total mass) [-]
  std::array<double, kRows> friction;          ///< contact friction coefficient μ [-]
  std::array<double, kRows> rolling_friction;  ///< rolling friction coefficient μ_r [-]
};

inline constexpr FrictionTable kFrictionTable{
    {0.24, 0.29, 0.34, 0.35, 0.36, 0.37, 0.38, 0.39, 0.40, 0.42, 0.44, 0.49},
    {0.9, 0.8, 0.8, 0.7, 0.7, 0.3, 0.3, 0.2, 0.1, 0.08, 0.01, 0.005},
    {0.6, 0.6, 0.6, 0.6, 0.5, 0.4, 0.1, 0.05, 0.02, 0.02, 0.02, 0.02}};

/// Contact friction μ [-] from moisture content MC (wet basis, 0..1) [-].
double friction_from_moisture(double moisture_content);

/// Rolling friction μ_r [-] from moisture content MC (wet basis, 0..1) [-].
double rolling_friction_from_moisture(double moisture_content);

/// Contact friction μ [-] from degree of saturation S (0..1) [-].
double friction_from_saturation(double saturation);

/// Rolling friction μ_r [-] from degree of saturation S (0..1) [-].
double rolling_friction_from_saturation(double saturation);

}  // namespace holdwatch::liquefaction
