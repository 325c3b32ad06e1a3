// Nonlinear single-degree-of-freedom roll of the hull, coupled to a cargo model.
//
//   (I44 + A44) phi'' + B1 phi' + B2 phi' |phi'| + Delta g (GZ(phi) + y_G cos phi)
//       = M_wave(t) + M_cargo(t)
//
// phi [rad] is the REP-103 roll (positive = starboard down), about the roll axis at the hull
// frame origin. y_G is a transverse offset of the ship's CoG (port positive), zero for an
// upright ship.
//
// Coupling (staggered, explicit, "hull leads"): over each coupling step [t_n, t_n + h]
//   1. the hull integrates with RK4, M_wave sampled at t_n, t_n + h/2, t_n + h and the cargo
//      moment held at M_n, the value the cargo model reported at t_n (zero-order hold);
//   2. step() returns a RollInterval; the cargo model samples it at its own sub-steps (a quintic
//      Hermite through phi, phi', phi'' at both ends, so the hold motion is C2 across steps);
//   3. the cargo model reports M_{n+1} at t_n + h and the loop repeats.
// The cargo moment thus lags by one coupling step. Two parts of it make that lag harmful: the
// cargo's inertial reaction (-I_c phi'') makes the explicit exchange unstable once the cargo
// roll inertia exceeds the hull's (the added-mass instability of partitioned schemes; the S1
// ore cargo does), and the cargo weight's moment (dM/dphi ~ m g z_c, a large share of the
// restoring stiffness) lagging by h acts as negative damping. A CargoCouplingHint removes
// both to first order: with I_h and K_h the hull integrates
//   (I44 + A44 + I_h) phi'' + ... = M_wave + M_n + I_h phi''_n + K_h (phi - phi_n),
// i.e. the cargo moment linearised about the last exchange, its inertial and stiffness parts
// treated implicitly, only the remainder (sloshing, flow, nonlinearity) lagging. A zero hint
// gives the plain scheme. Recommended: I_h = the cargo's rigid roll inertia about the roll
// axis, K_h = m g z_c (its weight times the CoG height above the roll axis, negative for cargo
// below it), both ship scale and from the settled cargo; for a cargo moment exactly linear in
// phi and phi'' the lag then vanishes (tested with glued rigid cargo: 1e-4 relative error).
// With a cargo model the coefficients and GZ must exclude the cargo it simulates (build them
// with without_rigid_cargo() in rigid_cargo.hpp); Delta stays the whole displacement.
//
// Events: capsize (|phi| past the angle of vanishing stability on that side) and divergence
// (non-finite input or state) are flags on RollState read after each step; nothing throws in
// a step. After capsize the physics continues (the GZ curve is defined for all angles and
// holds the ship upside down); after divergence the state is frozen at its last finite value.
#pragma once

#include "sim_core/stability/gz_curve.hpp"
#include "sim_core/waves/roll_excitation.hpp"

namespace holdwatch::hull {

/// Physical roll coefficients.
struct RollCoefficients {
  double displacement = 0.0;       ///< Delta, the ship's mass displacement [kg]
  double roll_inertia = 0.0;       ///< I44 about the roll axis, of the masses the hull model
                                   ///< carries (exclude cargo simulated separately) [kg m^2]
  double added_inertia = 0.0;      ///< A44 hydrodynamic added inertia [kg m^2]
  double linear_damping = 0.0;     ///< B1 [N m s / rad]
  double quadratic_damping = 0.0;  ///< B2 [N m s^2 / rad^2]
  double cog_offset_y = 0.0;       ///< y_G transverse CoG offset, port positive [m]
};

/// Roll parameters in the form a scene or sea trial gives them.
struct NaturalRollDef {
  double displacement = 0.0;             ///< Delta [kg]
  double gm = 0.0;                       ///< GM0 [m] (> 0)
  double natural_frequency = 0.0;        ///< w_n [rad/s] (> 0)
  double damping_ratio = 0.0;            ///< zeta = B1 / (2 w_n (I44 + A44)) [-]
  double quadratic_damping_ratio = 0.0;  ///< B2 / (I44 + A44) [1/rad]
  double added_inertia_ratio = 0.0;      ///< A44 / I44 [-]
};

/// w_n = sqrt(Delta g GM / (I44 + A44)) gives I44 + A44 = Delta g GM / w_n^2, split by the
/// added-inertia ratio; B1 = 2 zeta w_n (I44 + A44); B2 = ratio (I44 + A44).
/// Throws std::invalid_argument for Delta, GM or w_n <= 0 or negative ratios.
RollCoefficients coefficients_from_natural(const NaturalRollDef& def);
/// w_n [rad/s] for a given GM [m]; 0 if GM <= 0 or the inertia is 0.
double natural_frequency(const RollCoefficients& c, double gm);
/// zeta [-] for a given GM [m]; 0 if w_n is 0.
double damping_ratio(const RollCoefficients& c, double gm);

/// Hull motion handed to the cargo model (hold frame origin on the roll axis).
struct RollKinematics {
  double time = 0.0;         ///< t [s]
  double roll = 0.0;         ///< phi [rad]
  double roll_rate = 0.0;    ///< phi' [rad/s]
  double roll_accel = 0.0;   ///< phi'' [rad/s^2]
  double sway_accel = 0.0;   ///< hold-origin acceleration along hull y [m/s^2]; 0 in this
                             ///< roll-only model, for a caller with sway (e.g. an IMU)
  double heave_accel = 0.0;  ///< along hull z [m/s^2]; 0 here, as sway_accel
};

/// Roll state, changed by every step.
struct RollState {
  double time = 0.0;          ///< t [s]
  double roll = 0.0;          ///< phi [rad] (not wrapped: a capsized ship may pass pi)
  double roll_rate = 0.0;     ///< phi' [rad/s]
  double roll_accel = 0.0;    ///< phi'' at time [rad/s^2], with the moments of the last step
  double max_abs_roll = 0.0;  ///< largest |phi| so far [rad]
  bool capsized = false;      ///< |phi| has passed the angle of vanishing stability
  double capsize_time = 0.0;  ///< end of the step in which it first did [s]
  bool diverged = false;      ///< a non-finite input or state; the state is frozen
};

/// M_wave at the three RK4 stage times of one step [N m].
struct WaveMomentSamples {
  double start = 0.0;  ///< at t_n
  double mid = 0.0;    ///< at t_n + h/2
  double end = 0.0;    ///< at t_n + h
};

/// The motion over one coupling step, to be sampled by the cargo model at its sub-steps.
struct RollInterval {
  RollKinematics start;       ///< at t_n
  RollKinematics end;         ///< at t_n + h
  bool capsized_now = false;  ///< capsize happened in this step (event)
  /// Quintic Hermite through roll, rate and accel at both ends; time clamped to the interval.
  RollKinematics sample(double time) const;
};

/// Linearisation of the cargo moment used by the staggered coupling (see the note above).
struct CargoCouplingHint {
  double inertia = 0.0;    ///< I_h = -dM_cargo/dphi'' [kg m^2] (>= 0)
  double stiffness = 0.0;  ///< K_h = dM_cargo/dphi [N m / rad]
};

class RollModel {
 public:
  /// Throws std::invalid_argument for Delta <= 0, a non-positive total inertia, negative
  /// damping, a negative hint inertia or non-finite values.
  RollModel(const RollCoefficients& coefficients, const stability::GzCurve& gz,
            const CargoCouplingHint& hint = {});

  /// The state at time [s] with roll [rad] and rate [rad/s]; phi'' solved from the equation
  /// with the wave and cargo moments [N m] at that time (the cargo moment as the cargo model
  /// reports it, including its inertial reaction to this phi'').
  RollState initial_state(double roll, double roll_rate, double time = 0.0,
                          double wave_moment = 0.0, double cargo_moment = 0.0) const;

  /// Advances state by h [s] (> 0) with the cargo moment [N m] the cargo model reported at
  /// state.time, held over the step. No allocation; never throws.
  RollInterval step(RollState& state, double h, const WaveMomentSamples& wave,
                    double cargo_moment) const;
  /// As above with M_wave from a beam-sea excitation (nullptr: calm water).
  RollInterval step(RollState& state, double h, const waves::BeamSeaRollExcitation* wave,
                    double cargo_moment) const;

  /// Delta g (GZ(phi) + y_G cos phi) [N m].
  double restoring_moment(double roll) const;
  /// phi'' [rad/s^2] for phi, phi' and the total external moment [N m] (no inertia hint).
  double acceleration(double roll, double roll_rate, double external_moment) const;
  /// Angle of vanishing stability on the positive / negative side, as magnitudes [rad]
  /// (stability::vanishing_angle_under_arm of GZ + y_G cos phi and of its mirror image).
  double vanishing_angle_positive() const { return vanish_pos_; }
  double vanishing_angle_negative() const { return vanish_neg_; }

  static RollKinematics kinematics(const RollState& s);
  const RollCoefficients& coefficients() const { return c_; }
  const stability::GzCurve& gz() const { return gz_; }
  const CargoCouplingHint& hint() const { return hint_; }

 private:
  double accel_with_hint(double roll, double roll_rate, double moment) const;

  RollCoefficients c_;
  stability::GzCurve gz_;
  CargoCouplingHint hint_;
  double weight_ = 0.0;  // Delta g [N]
  double vanish_pos_ = 0.0;
  double vanish_neg_ = 0.0;
};

}  // namespace holdwatch::hull
