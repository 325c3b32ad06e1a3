// The liquefaction model of a DEM cargo (physics.md §2): a ParticleProcess that runs the
// UBCSAND point model (ubcsand.hpp) in every particle every k DEM steps and couples the result
// back to the DEM through the particle radius and the contact friction.
//
// Design note, one update (after the DEM step's kick, `elapsed` seconds since the last one):
//  1. Particle stress (§2.1). The DEM leaves the contact sums Σ -f⊗l of the step [N m] in
//     stress_yy/zz/yz, the shear part already symmetrised ((yz + zy)/2). σ = sum / V_p with
//     V_p = π r² t (1 + e) = π r² t / (1 - n). The moment-imbalance term of §2.1 is
//     antisymmetric and drops out of the symmetric part; the spin kinetic energy term 2K_s/(3V_p)
//     is below 1e-4 of the contact stress in these scenes (a disk spinning at 1 rad/s: ~0.03 Pa
//     against ~1 kPa) and is left out.
//  2. Smoothing in time. A single step's particle stress jumps with every contact that opens or
//     closes. Each component is passed through a first-order low-pass filter with the time
//     constant τ_f (stress_filter_time): σ_f += (1 - exp(-Δt/τ_f)) (σ - σ_f). Because the weight
//     uses the elapsed time, the filter is the same continuous-time filter, sampled every k
//     steps, whatever k is; as k shrinks the samples converge to it. τ_f = 0 switches it off.
//     At the first update σ_f starts at σ. The default 0.05 s is 1/20 of the V4 roll period and
//     ~8 contact durations of the r = 1 cm disks: it removes the contact chatter and keeps the
//     load cycle.
//  3. Effective stress. p' = (σ_f,yy + σ_f,zz)/2 - u_e, t = |deviator|, η = t/p' (η = 0 when
//     p' <= 0: a particle without compressive contacts, or one whose load has gone to the pore
//     water). The DEM contact stress is taken as the effective stress of the unsaturated cargo:
//     its friction comes from tilt tests on the moist ore (§2.6), which already contain the
//     suction's apparent strength, so Bishop's χ s is not added a second time; only the excess
//     pore pressure of a saturated particle (§2.3) is subtracted.
//  4. Shear strain increment. ubcsand::update is stress-driven and uses the strain increment
//     only on the peak envelope (perfect plastic flow). It is the elastic shear strain of the
//     change of the filtered deviator, dγ = |Δ s| / G(p'), s = ((σ_yy - σ_zz)/2, σ_yz) — the
//     same hypo-elastic G of the point model that the element test (V5) uses, so the particle
//     and the element test are one constitutive model. The DEM's own kinematic strain was not
//     used: it is set by the numerically soft contacts (E* = 1e5 Pa, overlaps ~10 % of a
//     diameter, chosen for the time step) and by rearrangement of the disks, neither of which is
//     the strain of the grain assembly inside one disk.
//  5. UBCSAND update, compaction, saturation and excess pore pressure: ubcsand::update and
//     apply_compaction (design note of ubcsand.hpp). A particle whose η_y lies inside its yield
//     surface (within reversal_tolerance below sin φ_mob) is skipped: update() would not change
//     its state (exactly the same branch test, so skipping is not an approximation). A particle
//     in steady flow on the peak envelope (surface at the peak, still loading) takes update()'s
//     peak branch written on the arrays: flow dγ, dilation (sin φ_p - sin φ_cv) dγ and
//     apply_dilation(), the same equations without gathering the state.
//  6. Liquefied: a particle is liquefied from the update at which S first reaches S_sat
//     (§2.3), and stays so: in V4 a few liquefied disks on the peak envelope dilate past the
//     undrained (cavitation) headroom, so that S falls a little below S_sat again; the flag is
//     kept (a liquefied disk has lost its grain structure) and S itself is reported as it is.
//     Liquefied fraction = liquefied mass / cargo mass. Pore
//     water pressure u = -ρ_w g ψ(S) (van Genuchten, §2.4) + u_e, computed when asked.
//  7. Coupling (§2.5): friction μ = friction_from_saturation(S), μ_r =
//     rolling_friction_from_saturation(S), written for every particle at the first update
//     (replacing the fill's moisture-basis values) and then whenever a particle's S has moved
//     more than 1e-6 from the S they were computed at (μ lags by at most 2e-5 of itself)
//     (no list rebuild; a contact takes the weaker particle's value in the DEM).
//     A layer with an explicit `friction:` (or `rolling_friction:`) keeps it as the value at
//     its initial saturation S0 and the law is scaled to it: μ = μ_layer f(S) / f(S0). Why
//     scaled, not replaced or refused: the law is the tilt-test curve of one cargo (§2.6);
//     a scene's explicit value is its own cargo's friction as loaded, the one measured point
//     it has. What the water does to the contacts as it fills the pores (the suction's
//     apparent strength goes, the film lubricates) is the law's relative fall, f(S)/f(S0),
//     so that ratio is carried over; the contact keeps its given friction at S0 (no jump at
//     the first update) and loses the same share of it by S_sat as the fit does. A layer
//     whose value equals the law at S0 (V4: μ 0.8, μ_r 0.6 at S0 0.5) has the factor 1
//     exactly, so nothing changes for it. A coarse-grained bed multiplies both laws by its
//     calibrated contact_friction_scale (analysis/coarse_graining.hpp); the cargo itself uses 1.
//     The radius follows the volume, r = r0 sqrt((1 + e)/(1 + e0)), at most 1.1 radius_max (the
//     neighbour grid's headroom), with the disk's inverse inertia 2/(m r²) (mass is kept: water and
//     solids stay). Radii are written, and radii_adjusted() called (the DEM rebuilds its lists
//     only once growth plus motion use up half the skin), only when some particle's target
//     radius has moved by more than radius_tolerance r0 from the radius the DEM has: tested as
//     the void ratio leaving a window computed when the radius was written.
//
// Cost (docs/performance.md): pass 1 over all particles (stress, filter, p', η, η_y, |Δs|)
// and pass 2 (item 5's steady flow on the peak envelope, with apply_dilation's two cases as
// selects) run as one branch-free loop that vectorises, also compiled for AVX2 and AVX-512
// where the CPU has them. Pass 3 runs, scalar, only for the particles pass 2 marks (another
// branch of the point model, a first saturation, friction due), listed first (by AVX-512
// compress where the CPU has it, nonzero_indices()) and sorted into those that keep loading
// below the peak, which harden on the arrays through the point model's own
// hardening_increment() and apply_plastic_increment() (the same bits as update()), and the
// rest, which go through update() itself.
// The friction-angle sines and the hardening law's a = R_f / sin φ_p are computed once; the
// exponents 0.5 of the moduli and the hardening law are square roots, G and K_B share one, and
// its reciprocal comes from 1/p' (already formed for η). The radius write is a vectorised pass.
//
// State is struct-of-arrays (one vector per field); update() does not allocate. A dry scene
// never constructs this class: nothing is allocated and the DEM's process stage stays off.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sim_core/dem/cargo_model.hpp"
#include "sim_core/liquefaction/soil_water.hpp"
#include "sim_core/liquefaction/ubcsand.hpp"

namespace holdwatch::liquefaction {

/// The liquefaction component of a cargo scene.
struct CargoLiquefactionDef {
  UbcsandParams ubcsand = liquefaction_scene_params();  ///< point model; s_sat used for both
  SoilWaterParams soil_water;                           ///< van Genuchten curve
  double specific_gravity = 2.65;                       ///< G_s of the solids [-]
  double initial_porosity = 0.5;                        ///< n0 [-], e0 = n0 / (1 - n0)
  /// S0 [-] of every particle; unset: from the layer moisture, S = w G_s / e0, w = MC/(1 - MC).
  std::optional<double> initial_saturation;
  int update_interval_steps = 10;    ///< k: the update runs every k DEM steps [-]
  double stress_filter_time = 0.05;  ///< τ_f of the stress low-pass filter [s]; 0 = off
  double radius_tolerance = 1e-3;    ///< relative radius change that triggers a radius update [-]
  /// Multiplies the friction and rolling friction the saturation laws give every particle [-]:
  /// 1 for the cargo itself; a coarse-grained bed's calibrated value otherwise
  /// (predictor.model.friction_scale, analysis/coarse_graining.hpp).
  double contact_friction_scale = 1.0;
  /// The tracked particle is the one nearest this point (hold frame) after settling [m];
  /// unset: nearest the cargo's centre of gravity.
  std::optional<Vec2> tracked_point;
};

/// Throws std::invalid_argument naming the first inconsistent field.
void validate(const CargoLiquefactionDef& def);

/// Initial saturation of a particle of moisture content MC [-] under `def` [-].
double initial_saturation(const CargoLiquefactionDef& def, double moisture_content);

/// Whole-cargo figures at one time.
struct LiquefactionSummary {
  double liquefied_fraction = 0;         ///< liquefied mass / cargo mass [-]
  double mean_saturation = 0;            ///< mass-weighted mean S [-]
  double tracked_saturation = 0;         ///< S of the tracked particle [-]
  double mean_pore_pressure = 0;         ///< mass-weighted mean pore water pressure u [Pa]
  double mean_excess_pore_pressure = 0;  ///< mass-weighted mean u_e [Pa]
  int liquefied_count = 0;               ///< particles that have reached S_sat [-]
};

class CargoLiquefaction final : public dem::ParticleProcess {
 public:
  /// Initial state from the model's particles (after settling). Throws std::invalid_argument
  /// when `def` is inconsistent or a particle's initial saturation exceeds S_sat.
  CargoLiquefaction(const CargoLiquefactionDef& def, const dem::CargoModel& model);

  const char* name() const override { return "liquefaction"; }
  void update(dem::CargoModel& model, double elapsed) override;
  std::unique_ptr<dem::ParticleProcess> clone() const override;

  const CargoLiquefactionDef& def() const { return def_; }
  std::size_t size() const { return saturation_.size(); }
  LiquefactionSummary summary() const;
  int tracked_particle() const { return tracked_; }
  long updates() const { return updates_; }
  long radius_updates() const { return radius_updates_; }

  // Per-particle state (one entry per particle).
  const std::vector<double>& saturation() const { return saturation_; }
  const std::vector<double>& void_ratio() const { return void_ratio_; }
  const std::vector<double>& excess_pore_pressure() const { return excess_pore_pressure_; }
  const std::vector<double>& plastic_shear_strain() const { return plastic_shear_; }
  const std::vector<double>& plastic_volumetric_strain() const { return plastic_volumetric_; }
  const std::vector<std::int32_t>& reversal_count() const { return reversal_count_; }
  /// 1 once the particle has reached S_sat (kept afterwards, design note item 6).
  const std::vector<std::uint8_t>& liquefied() const { return liquefied_; }
  /// Time at which each particle first liquefied [s] (model time); -1 while it has not.
  const std::vector<double>& liquefaction_time() const { return liquefied_at_; }
  /// Filtered effective stress (p', η) of particle i as used at the last update.
  StressPoint stress_point(std::size_t i) const;
  /// Pore water pressure u_i = -ρ_w g ψ(S_i) + u_e,i [Pa].
  double pore_pressure(std::size_t i) const;

  /// On: every particle that moves goes through the point model's update() itself, none through
  /// the vectorised steady-flow branch (design note item 5) or pass 3's hardening on the arrays.
  /// Slower; for checking those paths against the point model.
  void set_point_model_only(bool on) { point_model_only_ = on; }

  /// Overwrites particle i's saturation and void ratio (state transfer, assimilation, tests);
  /// the friction of every particle is rewritten from its saturation at the next update.
  void set_particle_state(std::size_t i, double saturation, double void_ratio);
  /// Sets the plastic shear modulus number K_G^p (the ensemble nowcast's estimate of a coarse
  /// bed's hardening); it takes effect at the next update. Throws std::invalid_argument unless
  /// finite and > 0.
  void set_plastic_modulus_number(double k_g_p);

 private:
  void gather(std::size_t i, ParticleLiquefactionState& s) const;
  void scatter(std::size_t i, const ParticleLiquefactionState& s);
  void apply_radii(dem::CargoModel& model);
  void set_radius_window(std::size_t i);

  CargoLiquefactionDef def_;
  double thickness_ = 1;
  double total_mass_ = 0;
  double radius_cap_ = 0;
  UbcsandConstants constants_;
  double sin_peak_ = 0, cohesion_shift_ = 0;
  int tracked_ = 0;
  bool started_ = false;
  bool friction_stale_ = true;  ///< rewrite every particle's friction at the next update
  bool point_model_only_ = false;
  long updates_ = 0, radius_updates_ = 0;

  // Filtered stress [Pa] and the deviator at the last update [Pa].
  std::vector<double> sigma_yy_, sigma_zz_, sigma_yz_;
  std::vector<double> dev_a_, dev_b_;
  std::vector<double> mean_effective_, stress_ratio_;
  // Scratch of one update: yield ratio η_y [-] and |Δ deviator| since the last update [Pa].
  std::vector<double> yield_ratio_, deviator_change_;
  // UBCSAND state, one array per field of ParticleLiquefactionState.
  std::vector<double> sin_phi_mob_, plastic_shear_, plastic_volumetric_, dilative_;
  std::vector<double> void_ratio_, saturation_, excess_pore_pressure_;
  std::vector<double> loading_dilation_, recoverable_dilation_, reversal_ratio_;
  std::vector<std::int32_t> reversal_count_, loading_direction_;
  // Coupling.
  std::vector<double> radius0_, void_ratio0_;
  // The radius last written to the DEM [m] and the void ratios between which the target
  // radius stays within radius_tolerance of it [-].
  std::vector<double> radius_applied_, void_ratio_low_, void_ratio_high_;
  std::vector<double> friction_saturation_;  ///< S at which the friction was last written [-]
  /// μ_layer / f(S0) and μ_r,layer / g(S0) of a particle whose layer gives its friction
  /// explicitly, else 1 (n x 1) [-].
  std::vector<double> friction_scale_, rolling_friction_scale_;
  std::vector<std::uint8_t> liquefied_;
  std::vector<double> liquefied_at_;
  std::vector<double> mass_;
  // Scratch of one update: the particles pass 3 must see; a loading direction that no particle
  // has (exponents other than 0.5: no steady-flow shortcut).
  std::vector<double> attention_;     ///< 1 or 0 (a double: one vector type in pass 2)
  std::vector<std::int32_t> marked_;  ///< indices of the particles with attention, in order
  // Of those, the ones that keep loading below the peak and the others that move.
  std::vector<std::int32_t> hardening_list_, general_list_;
  std::vector<double> saturation_next_, void_ratio_next_, excess_next_;
  std::vector<std::int32_t> no_direction_;
};

/// Builds the process from the model's particles and attaches it to run every
/// def.update_interval_steps steps. Returns the attached process (owned by the model).
CargoLiquefaction& attach_liquefaction(dem::CargoModel& model, const CargoLiquefactionDef& def);

/// The model's liquefaction process, or nullptr when none is attached.
const CargoLiquefaction* liquefaction_of(const dem::CargoModel& model);

}  // namespace holdwatch::liquefaction
