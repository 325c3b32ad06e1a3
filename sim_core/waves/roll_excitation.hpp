// Beam-sea roll excitation from the effective wave slope (Froude-Krylov, long-wave limit).
//
// A ship much narrower than the wave length heels towards the local wave-surface normal, so
// in linear theory the exciting moment is M = Delta g GM alpha, alpha = d eta / dy the surface
// slope at the hull. Finite beam and draft reduce this because the dynamic pressure decays
// with depth (the "Smith effect"); the usual correction is an effective wave slope coefficient
// kappa_eff (called r in the 2008 IS Code, Part A 2.3.4, weather criterion):
//   kappa_eff = 0.73 + 0.6 OG / d,  OG = KG - d  (G above the waterline: OG > 0), capped at 1.
// It is applied as one constant to every component (an assumption: the IS Code derives it
// for waves near the roll resonance, which dominate the roll response).
// Sign (REP-103): waves travel towards +y (from starboard). A surface rising towards port
// (alpha > 0) tilts the normal to starboard and drives positive roll (starboard down).
#pragma once

#include "sim_core/waves/wave_field.hpp"

namespace holdwatch::waves {

/// kappa_eff = 0.73 + 0.6 (KG - d) / d clamped to [0, 1] (2008 IS Code Part A 2.3.4).
/// kg: vertical centre of gravity above the keel [m]; draft: mean draught d [m] (> 0).
double effective_wave_slope_coefficient(double kg, double draft);

/// M_wave(t) = Delta g GM kappa_eff alpha(y_hull, t).
class BeamSeaRollExcitation {
 public:
  /// field must outlive this object (held by pointer, not copied).
  /// displacement: Delta [kg]; gm: metacentric height [m]; kappa_eff [-]; position: the
  /// hull's location along the wave direction [m].
  BeamSeaRollExcitation(const WaveField& field, double displacement, double gm, double kappa_eff,
                        double position = 0.0);

  /// Exciting roll moment [N m] at time t [s]. No allocation.
  double moment(double t) const { return coefficient_ * field_->slope(position_, t); }
  /// Delta g GM kappa_eff [N m / rad].
  double coefficient() const { return coefficient_; }
  const WaveField& field() const { return *field_; }
  double position() const { return position_; }

 private:
  const WaveField* field_;
  double coefficient_;
  double position_;
};

}  // namespace holdwatch::waves
