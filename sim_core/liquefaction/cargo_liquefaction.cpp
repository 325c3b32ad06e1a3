#include "sim_core/liquefaction/cargo_liquefaction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/nonzero_indices.hpp"
#include "sim_core/common/vector_clones.hpp"
#include "sim_core/liquefaction/friction_laws.hpp"

namespace holdwatch::liquefaction {
namespace {

// The neighbour grid of the DEM keeps 10 % headroom over radius_max (cargo_model.cpp,
// build_cells); a dilating particle stops growing just below it.
constexpr double kRadiusHeadroom = 1.1 * (1.0 - 1e-9);

// ubcsand.cpp's tolerance for "on the peak envelope"; the skip test must match update().
constexpr double kPeakRoundingTolerance = 1e-12;

// A particle's friction is rewritten once its saturation has moved this far from the value the
// friction was last computed at: the fit's steepest part (d ln mu / dS = -18.95) then lags by
// at most 2e-5 of mu, and the exp is not evaluated at every update of a flowing particle.
constexpr double kFrictionSaturationStep = 1e-6;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// Items 1-3 for particle i (pass 1): filtered stress, p', η, η_y and |Δs|; stores the filter
// and deviator state and returns the rest. Without cohesion η_y = η p/(p + 0) is η itself,
// without the division. η = t (1/p'): the reciprocal also serves pass 2's 1/sqrt(p'/P_A).
struct FilteredStress {
  double p_eff, inv_p, eta, eta_y, path;
};

template <bool kCohesion>
inline FilteredStress filter_stress(std::size_t i, double weight, double area_factor, double min_p,
                                    double shift, const double* __restrict radius,
                                    const double* __restrict s_yy, const double* __restrict s_zz,
                                    const double* __restrict s_yz, const double* __restrict e,
                                    const double* __restrict u_e, double* __restrict f_yy,
                                    double* __restrict f_zz, double* __restrict f_yz,
                                    double* __restrict dev_a, double* __restrict dev_b) {
  // 1-2. Particle stress from the contact sums, low-pass filtered.
  const double r = radius[i];
  const double inv_v = 1.0 / (area_factor * r * r * (1.0 + e[i]));
  const double syy = f_yy[i] += weight * (s_yy[i] * inv_v - f_yy[i]);
  const double szz = f_zz[i] += weight * (s_zz[i] * inv_v - f_zz[i]);
  const double syz = f_yz[i] += weight * (s_yz[i] * inv_v - f_yz[i]);
  // 3. Effective stress and stress ratio (the division is not conditional: no branch).
  const double a = 0.5 * (syy - szz);
  const double t = std::sqrt(a * a + syz * syz);
  const double p_eff = 0.5 * (syy + szz) - u_e[i];
  const double inv_p = 1.0 / (p_eff > 0 ? p_eff : 1.0);
  const double eta = p_eff > 0 ? t * inv_p : 0.0;
  const double da = a - dev_a[i], db = syz - dev_b[i];
  dev_a[i] = a;
  dev_b[i] = syz;
  double eta_y = eta;
  if constexpr (kCohesion) {
    const double pf = std::max(p_eff, min_p);
    eta_y = eta * pf / (pf + shift);
  }
  return {p_eff, inv_p, eta, eta_y, std::sqrt(da * da + db * db)};
}

// Pass 1 alone, for the first update (no flow yet). A function of its own so that the compiler
// takes the arrays as unaliased (restrict on parameters) and vectorises the loop.
// The passes are also compiled for AVX2 and AVX-512 (HOLDWATCH_VECTOR_CLONES).

template <bool kCohesion>
HOLDWATCH_VECTOR_CLONES void filter_stress_pass(
    std::size_t n, double weight, double area_factor, double min_p, double shift,
    const double* __restrict radius, const double* __restrict s_yy, const double* __restrict s_zz,
    const double* __restrict s_yz, const double* __restrict e, const double* __restrict u_e,
    double* __restrict f_yy, double* __restrict f_zz, double* __restrict f_yz,
    double* __restrict dev_a, double* __restrict dev_b, double* __restrict p_out,
    double* __restrict eta_out, double* __restrict eta_y_out, double* __restrict path_out) {
  for (std::size_t i = 0; i < n; ++i) {
    const FilteredStress f =
        filter_stress<kCohesion>(i, weight, area_factor, min_p, shift, radius, s_yy, s_zz, s_yz, e,
                                 u_e, f_yy, f_zz, f_yz, dev_a, dev_b);
    p_out[i] = f.p_eff;
    eta_out[i] = f.eta;
    eta_y_out[i] = f.eta_y;
    path_out[i] = f.path;
  }
}

// Constants of update_pass().
struct SteadyFlowConstants {
  double peak_test, sin_peak, tolerance, dilatancy;
  double min_p, p_a, shear_scale, bulk_scale;  // G = shear_scale sqrt(p/P_A), K_B likewise
  double s_sat, saturation_step;
};

// Passes 1 and 2 of update() in one loop over every particle, branch-free so that it
// vectorises. Pass 1 as filter_stress_pass(). Pass 2: update()'s branch for a particle in
// steady flow on the peak envelope (the surface already at the peak, still loading, design
// note item 5), written on the arrays, with apply_dilation()'s two cases as selects; every
// other particle keeps its state here. G and K_B share (p'/P_A)^0.5 (both exponents 0.5; the
// caller checks), and 1/(p'/P_A)^0.5 is (p'/P_A)^0.5 P_A/p' (pass 1's reciprocal; P_A/min_p
// below the floor). attention[i] = 1 for a particle that the scalar pass must see: one that
// moves (update() would change it) and takes another branch of update(), reaches S_sat for the
// first time, or whose friction is due for rewriting.
// The saturation, void ratio and excess pore pressure are read from *_in and written to
// *_out (other arrays: a select that may keep the old value would otherwise become a
// conditional store, which does not vectorise).
template <bool kCohesion>
HOLDWATCH_VECTOR_CLONES __attribute__((noinline)) void update_pass(
    std::size_t n, double weight, double area_factor, double shift, SteadyFlowConstants c,
    const double* __restrict radius, const double* __restrict s_yy, const double* __restrict s_zz,
    const double* __restrict s_yz, double* __restrict f_yy, double* __restrict f_zz,
    double* __restrict f_yz, double* __restrict dev_a, double* __restrict dev_b,
    double* __restrict p_out, double* __restrict eta_out, double* __restrict eta_y_out,
    double* __restrict path_out, const double* __restrict mob,
    const std::int32_t* __restrict direction, const double* __restrict liquefied_at,
    const double* __restrict friction_saturation, double* __restrict plastic_shear,
    double* __restrict plastic_volumetric, double* __restrict dilative,
    double* __restrict loading_dilation, const double* __restrict sat_in,
    const double* __restrict e_in, const double* __restrict u_in, double* __restrict sat_out,
    double* __restrict e_out, double* __restrict u_out, double* __restrict attention) {
  constexpr double kCavitationExcessPressure = -kAtmosphericPressure;
  const double peak_test = c.peak_test, sin_peak = c.sin_peak, tolerance = c.tolerance;
  const double dilatancy = c.dilatancy, min_p = c.min_p, inv_p_a = 1.0 / c.p_a, p_a = c.p_a;
  const double p_a_over_min_p = c.p_a / c.min_p;
  const double bulk_scale = c.bulk_scale;
  const double inv_shear_scale = 1.0 / c.shear_scale, inv_bulk_scale = 1.0 / c.bulk_scale;
  const double s_sat = c.s_sat, saturation_step = c.saturation_step;
  // Every branch's value is computed and selected: no control flow in the loop. Conditions are
  // combined with the non-short-circuit & and | (mask operations) where GCC still vectorises
  // the loop that way, and as 1/0 doubles (products and maxima) where it does not: a condition
  // kept in a named bool and used in a select of doubles (saturated, dilates) stops it.
  const auto flag = [](bool b) { return b ? 1.0 : 0.0; };
  for (std::size_t i = 0; i < n; ++i) {
    const FilteredStress f =
        filter_stress<kCohesion>(i, weight, area_factor, min_p, shift, radius, s_yy, s_zz, s_yz,
                                 e_in, u_in, f_yy, f_zz, f_yz, dev_a, dev_b);
    p_out[i] = f.p_eff;
    eta_out[i] = f.eta;
    eta_y_out[i] = f.eta_y;
    path_out[i] = f.path;
    const double ey = f.eta_y, m = mob[i], dir = direction[i], pe = f.p_eff;
    const double sat = sat_in[i], e = e_in[i], u = u_in[i];
    const double liquefied_before = flag(liquefied_at[i] >= 0.0);
    const bool on_peak = ey >= peak_test;
    const bool moves = (ey > m) | on_peak | (ey < m - tolerance);
    const bool steady = on_peak & (m >= sin_peak) & (dir == 1.0);
    // G = shear_scale root and K_B = bulk_scale root: one reciprocal of root serves both.
    const bool floored = pe >= min_p;
    const double root = std::sqrt((floored ? pe : min_p) * inv_p_a);
    const double inv_root = root * (floored ? p_a * f.inv_p : p_a_over_min_p);
    const double strain = f.path * inv_root * inv_shear_scale;
    const double flow = steady ? strain : 0.0;
    const double dilation = dilatancy * flow;
    plastic_shear[i] += flow;
    plastic_volumetric[i] -= dilation;
    dilative[i] += dilation;
    loading_dilation[i] += dilation;
    // apply_dilation(): a saturated particle's water takes the dilation as tension down to
    // cavitation; the rest opens the pores.
    const double k = bulk_scale * root;
    const double headroom = u - kCavitationExcessPressure;
    const double beyond = dilation - headroom * inv_root * inv_bulk_scale;
    const bool absorbed = (sat >= s_sat) & (k * dilation <= headroom);
    const double remaining = sat >= s_sat ? beyond : dilation;
    const bool opens = (dilation > 0.0) & !absorbed & (remaining > 0.0);
    const double e_new = e + (1.0 + e) * remaining;
    const double sat_opened = sat * (e / e_new);
    const double sat_new = opens ? sat_opened : sat;
    sat_out[i] = sat_new;
    e_out[i] = opens ? e_new : e;
    const double u_absorbed = u - k * dilation;
    const double u_kept = opens ? 0.0 : u;
    u_out[i] = ((dilation > 0.0) & absorbed) ? u_absorbed : u_kept;
    const double first_saturation = flag(sat_new >= s_sat) * (1.0 - liquefied_before);
    const double friction_due = flag(std::fabs(sat_new - friction_saturation[i]) > saturation_step);
    attention[i] = moves ? std::max(flag(!steady), std::max(first_saturation, friction_due)) : 0.0;
  }
}

// Whether some particle's void ratio has left its radius window [lo, hi] or its DEM radius r
// differs from the one last written (r_set): three comparisons a particle, no branch.
// (64-bit integer flags: the same lane count as the doubles, so that the loop vectorises.)
HOLDWATCH_VECTOR_CLONES bool radius_window_left(std::size_t n, const double* __restrict e,
                                                const double* __restrict lo,
                                                const double* __restrict hi,
                                                const double* __restrict r,
                                                const double* __restrict r_set) {
  std::int64_t out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t below = e[i] < lo[i] ? 1 : 0;
    const std::int64_t above = e[i] > hi[i] ? 1 : 0;
    const std::int64_t moved = r[i] != r_set[i] ? 1 : 0;
    out |= below | above | moved;
  }
  return out != 0;
}

// r_target = min(r0 sqrt((1 + e)/(1 + e0)), cap) moves more than tol r0 from the radius r it
// was written at exactly when e leaves ((r -/+ tol r0)^2 (1 + e0)/r0^2 - 1); the cap closes the
// upper side once r + tol r0 >= cap. Selects, no branch (the radius pass vectorises).
inline void radius_window(double r, double r0, double e0, double tol, double cap, double& low,
                          double& high) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double band = tol * r0;
  const double q = (1.0 + e0) / (r0 * r0);
  const double below = r - band;
  const double above = r + band;
  low = below > 0.0 ? below * below * q - 1.0 : -kInf;
  high = above < cap ? above * above * q - 1.0 : kInf;
}

// Item 7's radius write for every particle: r = min(r0 sqrt((1 + e)/(1 + e0)), cap) (as
// radius_scale()), the disk's inverse inertia 2/(m r^2) and the new radius window.
HOLDWATCH_VECTOR_CLONES void write_radii_pass(
    std::size_t n, double tol, double cap, const double* __restrict e, const double* __restrict e0,
    const double* __restrict r0, const double* __restrict mass, double* __restrict radius,
    double* __restrict inv_inertia, double* __restrict applied, double* __restrict low,
    double* __restrict high) {
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::min(r0[i] * std::sqrt((1.0 + e[i]) / (1.0 + e0[i])), cap);
    radius[i] = r;
    inv_inertia[i] = 2.0 / (mass[i] * r * r);
    applied[i] = r;
    radius_window(r, r0[i], e0[i], tol, cap, low[i], high[i]);
  }
}

}  // namespace

void validate(const CargoLiquefactionDef& d) {
  validate(d.ubcsand);
  validate(d.soil_water);
  require(d.soil_water.s_sat == d.ubcsand.s_sat,
          "liquefaction: the soil-water curve and the point model need the same S_sat");
  require(std::isfinite(d.specific_gravity) && d.specific_gravity > 0,
          "liquefaction.specific_gravity must be finite and > 0");
  require(std::isfinite(d.initial_porosity) && d.initial_porosity > 0 && d.initial_porosity < 1,
          "liquefaction.initial_porosity must be in (0, 1)");
  if (d.initial_saturation) {
    require(std::isfinite(*d.initial_saturation) && *d.initial_saturation >= 0 &&
                *d.initial_saturation <= d.ubcsand.s_sat,
            "liquefaction.initial_saturation must be in [0, S_sat]");
  }
  require(d.update_interval_steps >= 1, "liquefaction.update_interval_steps must be >= 1");
  require(std::isfinite(d.stress_filter_time) && d.stress_filter_time >= 0,
          "liquefaction.stress_filter_time must be finite and >= 0 [s]");
  require(std::isfinite(d.radius_tolerance) && d.radius_tolerance > 0 && d.radius_tolerance < 0.1,
          "liquefaction.radius_tolerance must be in (0, 0.1)");
  require(std::isfinite(d.contact_friction_scale) && d.contact_friction_scale > 0,
          "liquefaction: the contact friction scale must be finite and > 0");
}

double initial_saturation(const CargoLiquefactionDef& def, double moisture_content) {
  if (def.initial_saturation) return *def.initial_saturation;
  return saturation_from_moisture(moisture_content, def.specific_gravity,
                                  void_ratio_from_porosity(def.initial_porosity));
}

CargoLiquefaction::CargoLiquefaction(const CargoLiquefactionDef& def, const dem::CargoModel& model)
    : def_(def) {
  validate(def_);
  const dem::ParticleArrays& p = model.particles();
  const std::size_t n = p.size();
  thickness_ = model.scene().thickness;
  total_mass_ = model.total_mass();
  radius_cap_ = kRadiusHeadroom * model.scene().particles.radius_max;
  constants_ = ubcsand_constants(def_.ubcsand);
  sin_peak_ = constants_.sin_peak;
  cohesion_shift_ = constants_.cohesion_shift;

  for (auto* v : {&sigma_yy_, &sigma_zz_, &sigma_yz_, &dev_a_, &dev_b_, &mean_effective_,
                  &stress_ratio_, &yield_ratio_, &deviator_change_, &sin_phi_mob_, &plastic_shear_,
                  &plastic_volumetric_, &dilative_, &excess_pore_pressure_, &loading_dilation_,
                  &recoverable_dilation_, &reversal_ratio_}) {
    v->assign(n, 0.0);
  }
  reversal_count_.assign(n, 0);
  loading_direction_.assign(n, 0);
  liquefied_.assign(n, 0);
  liquefied_at_.assign(n, -1.0);
  attention_.assign(n, 0.0);
  marked_.assign(n + kNonzeroIndicesSlack, 0);
  hardening_list_.assign(n, 0);
  general_list_.assign(n, 0);
  saturation_next_.assign(n, 0.0);
  void_ratio_next_.assign(n, 0.0);
  excess_next_.assign(n, 0.0);
  no_direction_.assign(n, 2);
  radius0_.assign(p.radius.begin(), p.radius.end());
  radius_applied_ = radius0_;
  void_ratio_low_.resize(n);
  void_ratio_high_.resize(n);
  friction_saturation_.assign(n, 0.0);
  friction_scale_.assign(n, def_.contact_friction_scale);
  rolling_friction_scale_.assign(n, def_.contact_friction_scale);
  mass_.assign(p.mass.begin(), p.mass.end());
  const double e0 = void_ratio_from_porosity(def_.initial_porosity);
  void_ratio0_.assign(n, e0);
  void_ratio_.assign(n, e0);
  saturation_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = initial_saturation(def_, p.moisture[i]);
    if (!(s <= def_.ubcsand.s_sat)) {
      throw std::invalid_argument("liquefaction: particle " + std::to_string(i) +
                                  " with moisture content " + std::to_string(p.moisture[i]) +
                                  " would start at saturation " + std::to_string(s) +
                                  " > S_sat: the water does not fit in the pores at porosity " +
                                  std::to_string(def_.initial_porosity) + " and specific gravity " +
                                  std::to_string(def_.specific_gravity));
    }
    saturation_[i] = s;
    set_radius_window(i);
    // An explicit layer friction scales the saturation law (design note, item 7).
    const std::vector<dem::LayerDef>& layers = model.scene().layers;
    const std::vector<std::size_t>& layer_of = model.particle_layer();
    if (!layer_of.empty()) {
      const dem::LayerDef& l = layers[layer_of[i]];
      if (l.friction)
        friction_scale_[i] =
            def_.contact_friction_scale * *l.friction / friction_from_saturation(s);
      if (l.rolling_friction)
        rolling_friction_scale_[i] =
            def_.contact_friction_scale * *l.rolling_friction / rolling_friction_from_saturation(s);
    }
    if (s >= def_.ubcsand.s_sat) {
      liquefied_[i] = 1;
      liquefied_at_[i] = model.time();
    }
  }

  Vec2 point;
  if (def_.tracked_point) {
    point = *def_.tracked_point;
  } else {
    double my = 0, mz = 0;
    for (std::size_t i = 0; i < n; ++i) {
      my += p.mass[i] * p.y[i];
      mz += p.mass[i] * p.z[i];
    }
    point = {my / total_mass_, mz / total_mass_};
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::hypot(p.y[i] - point.y, p.z[i] - point.z);
    if (d < best) {
      best = d;
      tracked_ = static_cast<int>(i);
    }
  }
}

std::unique_ptr<dem::ParticleProcess> CargoLiquefaction::clone() const {
  return std::make_unique<CargoLiquefaction>(*this);
}

void CargoLiquefaction::gather(std::size_t i, ParticleLiquefactionState& s) const {
  s.sin_phi_mob = sin_phi_mob_[i];
  s.plastic_shear_strain = plastic_shear_[i];
  s.plastic_volumetric_strain = plastic_volumetric_[i];
  s.dilative_strain = dilative_[i];
  s.void_ratio = void_ratio_[i];
  s.saturation = saturation_[i];
  s.excess_pore_pressure = excess_pore_pressure_[i];
  s.loading_dilation = loading_dilation_[i];
  s.recoverable_dilation = recoverable_dilation_[i];
  s.reversal_stress_ratio = reversal_ratio_[i];
  s.reversal_count = reversal_count_[i];
  s.loading_direction = loading_direction_[i];
}

void CargoLiquefaction::scatter(std::size_t i, const ParticleLiquefactionState& s) {
  sin_phi_mob_[i] = s.sin_phi_mob;
  plastic_shear_[i] = s.plastic_shear_strain;
  plastic_volumetric_[i] = s.plastic_volumetric_strain;
  dilative_[i] = s.dilative_strain;
  void_ratio_[i] = s.void_ratio;
  saturation_[i] = s.saturation;
  excess_pore_pressure_[i] = s.excess_pore_pressure;
  loading_dilation_[i] = s.loading_dilation;
  recoverable_dilation_[i] = s.recoverable_dilation;
  reversal_ratio_[i] = s.reversal_stress_ratio;
  reversal_count_[i] = s.reversal_count;
  loading_direction_[i] = s.loading_direction;
}

void CargoLiquefaction::update(dem::CargoModel& model, double elapsed) {
  dem::ParticleArrays& p = model.process_particles();
  const std::size_t n = saturation_.size();
  const UbcsandParams& up = def_.ubcsand;
  const double s_sat = up.s_sat;
  const double tol = up.reversal_tolerance;
  const double peak_test = sin_peak_ * (1.0 - kPeakRoundingTolerance);
  const double weight = (!started_ || def_.stress_filter_time <= 0)
                            ? 1.0
                            : -std::expm1(-elapsed / def_.stress_filter_time);
  const double area_factor = kPi * thickness_;
  const double now = model.time();
  if (friction_stale_) {
    for (std::size_t i = 0; i < n; ++i) {
      p.friction[i] = friction_scale_[i] * friction_from_saturation(saturation_[i]);
      p.rolling_friction[i] =
          rolling_friction_scale_[i] * rolling_friction_from_saturation(saturation_[i]);
      friction_saturation_[i] = saturation_[i];
    }
    friction_stale_ = false;
  }

  if (!started_) {
    // Pass 1 over every particle, branch-free so that it vectorises: filtered stress, p', η,
    // the yield ratio η_y and the length of the deviator change.
    (cohesion_shift_ != 0
         ? filter_stress_pass<true>
         : filter_stress_pass<false>)(n, weight, area_factor, up.min_mean_stress, cohesion_shift_,
                                      p.radius.data(), p.stress_yy.data(), p.stress_zz.data(),
                                      p.stress_yz.data(), void_ratio_.data(),
                                      excess_pore_pressure_.data(), sigma_yy_.data(),
                                      sigma_zz_.data(), sigma_yz_.data(), dev_a_.data(),
                                      dev_b_.data(), mean_effective_.data(), stress_ratio_.data(),
                                      yield_ratio_.data(), deviator_change_.data());
    // The settled fill is consolidated to its own stress ratio: the initial yield surface.
    for (std::size_t i = 0; i < n; ++i) sin_phi_mob_[i] = std::min(yield_ratio_[i], sin_peak_);
    started_ = true;
    ++updates_;
    return;
  }

  // Passes 1 and 2 in one vectorised loop: pass 1 as above, then steady flow on the peak
  // envelope (most flowing particles at most updates) on the arrays; marks the particles that
  // need pass 3.
  const bool shared_root = !point_model_only_ && up.ne == 0.5 && up.me == 0.5;
  const SteadyFlowConstants sc{peak_test,
                               sin_peak_,
                               tol,
                               sin_peak_ - constants_.sin_cv,
                               up.min_mean_stress,
                               up.p_a,
                               up.k_g_e * up.p_a,
                               up.k_b_e * up.p_a,
                               s_sat,
                               kFrictionSaturationStep};
  // Other exponents: no particle is taken as steady here (direction 2 never matches), pass 3
  // runs update() for all that move.
  (cohesion_shift_ != 0
       ? update_pass<true>
       : update_pass<false>)(n, weight, area_factor, cohesion_shift_, sc, p.radius.data(),
                             p.stress_yy.data(), p.stress_zz.data(), p.stress_yz.data(),
                             sigma_yy_.data(), sigma_zz_.data(), sigma_yz_.data(), dev_a_.data(),
                             dev_b_.data(), mean_effective_.data(), stress_ratio_.data(),
                             yield_ratio_.data(), deviator_change_.data(), sin_phi_mob_.data(),
                             shared_root ? loading_direction_.data() : no_direction_.data(),
                             liquefied_at_.data(), friction_saturation_.data(),
                             plastic_shear_.data(), plastic_volumetric_.data(), dilative_.data(),
                             loading_dilation_.data(), saturation_.data(), void_ratio_.data(),
                             excess_pore_pressure_.data(), saturation_next_.data(),
                             void_ratio_next_.data(), excess_next_.data(), attention_.data());
  saturation_.swap(saturation_next_);
  void_ratio_.swap(void_ratio_next_);
  excess_pore_pressure_.swap(excess_next_);

  // Pass 3, scalar, for the marked particles: update() itself for every other branch
  // (hardening below the peak, reversals, unloading), then 6. the liquefied flag and 7.
  // friction. Their indices are collected first without a branch (a test per particle in
  // the loop mispredicted on the scattered ~10 % marked), and sorted the same way into those
  // that keep loading below the peak (most of them) and the rest, so that each loop below runs
  // one branch of the point model and the CPU overlaps its particles.
  const std::size_t marked = nonzero_indices(attention_.data(), n, marked_.data());
  std::size_t hardening = 0, general = 0;
  for (std::size_t q = 0; q < marked; ++q) {
    const std::size_t i = static_cast<std::size_t>(marked_[q]);
    const double eta_yield = yield_ratio_[i];
    const double mob = sin_phi_mob_[i];
    const bool on_peak = eta_yield >= peak_test;
    const bool moves = (eta_yield > mob || on_peak) || eta_yield < mob - tol;
    const bool loading = loading_direction_[i] == 1;
    const bool steady = shared_root && on_peak && mob >= sin_peak_ && loading;
    const bool hardens = !point_model_only_ && !on_peak && eta_yield > mob && loading;
    hardening_list_[hardening] = marked_[q];
    general_list_[general] = marked_[q];
    hardening += static_cast<std::size_t>(hardens);
    general += static_cast<std::size_t>(moves && !steady && !hardens);
  }
  for (std::size_t q = 0; q < hardening; ++q) {
    // update()'s branch for a particle that keeps loading below the peak, on the arrays: the
    // surface hardens to η_y, then the increment is applied. The same functions update()
    // calls, so the same bits, without gathering the state.
    const std::size_t i = static_cast<std::size_t>(hardening_list_[q]);
    const double p_eff = mean_effective_[i];
    const double eta_yield = yield_ratio_[i];
    const PlasticIncrement inc = hardening_increment(
        up, constants_, std::max(p_eff, up.min_mean_stress), sin_phi_mob_[i], eta_yield,
        plastic_modulus_number(up, reversal_count_[i], dilative_[i]));
    sin_phi_mob_[i] = eta_yield;
    apply_plastic_increment(up, inc, p_eff, plastic_shear_[i], plastic_volumetric_[i], dilative_[i],
                            loading_dilation_[i], saturation_[i], void_ratio_[i],
                            excess_pore_pressure_[i]);
  }
  for (std::size_t q = 0; q < general; ++q) {
    const std::size_t i = static_cast<std::size_t>(general_list_[q]);
    const double p_eff = mean_effective_[i];
    // 4. The strain is the elastic shear strain of the deviator change.
    const bool on_peak = yield_ratio_[i] >= peak_test;
    const double d_gamma = on_peak ? deviator_change_[i] / elastic_shear_modulus(up, p_eff) : 0.0;
    ParticleLiquefactionState s;
    gather(i, s);
    liquefaction::update(up, constants_, {p_eff, stress_ratio_[i]}, d_gamma, s);
    scatter(i, s);
  }
  for (std::size_t q = 0; q < marked; ++q) {
    const std::size_t i = static_cast<std::size_t>(marked_[q]);
    const double sat = saturation_[i];
    if (sat >= s_sat && !liquefied_[i]) {
      liquefied_[i] = 1;
      liquefied_at_[i] = now;
    }
    if (std::fabs(sat - friction_saturation_[i]) > kFrictionSaturationStep) {
      p.friction[i] = friction_scale_[i] * friction_from_saturation(sat);
      p.rolling_friction[i] = rolling_friction_scale_[i] * rolling_friction_from_saturation(sat);
      friction_saturation_[i] = sat;
    }
  }
  started_ = true;
  ++updates_;

  // 7. Radii: a particle's target radius has left the tolerance around the DEM's radius once
  // its void ratio leaves the window set when that radius was written (no sqrt or division
  // per particle); a radius changed from outside is caught too.
  if (radius_window_left(n, void_ratio_.data(), void_ratio_low_.data(), void_ratio_high_.data(),
                         p.radius.data(), radius_applied_.data())) {
    apply_radii(model);
  }
}

void CargoLiquefaction::set_radius_window(std::size_t i) {
  radius_window(radius_applied_[i], radius0_[i], void_ratio0_[i], def_.radius_tolerance,
                radius_cap_, void_ratio_low_[i], void_ratio_high_[i]);
}

void CargoLiquefaction::apply_radii(dem::CargoModel& model) {
  dem::ParticleArrays& p = model.process_particles();
  write_radii_pass(saturation_.size(), def_.radius_tolerance, radius_cap_, void_ratio_.data(),
                   void_ratio0_.data(), radius0_.data(), p.mass.data(), p.radius.data(),
                   p.inv_inertia.data(), radius_applied_.data(), void_ratio_low_.data(),
                   void_ratio_high_.data());
  model.radii_adjusted();
  ++radius_updates_;
}

StressPoint CargoLiquefaction::stress_point(std::size_t i) const {
  return {mean_effective_[i], stress_ratio_[i]};
}

double CargoLiquefaction::pore_pressure(std::size_t i) const {
  return pore_water_pressure(def_.soil_water, saturation_[i]) + excess_pore_pressure_[i];
}

void CargoLiquefaction::set_plastic_modulus_number(double k_g_p) {
  require(std::isfinite(k_g_p) && k_g_p > 0, "set_plastic_modulus_number: K_G^p must be > 0");
  def_.ubcsand.k_g_p = k_g_p;
}

void CargoLiquefaction::set_particle_state(std::size_t i, double saturation, double void_ratio) {
  if (i >= saturation_.size()) throw std::out_of_range("set_particle_state: no such particle");
  require(std::isfinite(saturation) && saturation >= 0 && saturation <= def_.ubcsand.s_sat,
          "set_particle_state: saturation must be in [0, S_sat]");
  require(std::isfinite(void_ratio) && void_ratio > 0,
          "set_particle_state: void ratio must be > 0");
  saturation_[i] = saturation;
  void_ratio_[i] = void_ratio;
  const bool liq = saturation >= def_.ubcsand.s_sat;
  liquefied_[i] = liq ? 1 : 0;
  if (!liq) liquefied_at_[i] = -1.0;
  friction_stale_ = true;
}

LiquefactionSummary CargoLiquefaction::summary() const {
  LiquefactionSummary s;
  const std::size_t n = saturation_.size();
  double liquefied_mass = 0, ms = 0, mu = 0, mue = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = mass_[i];
    if (liquefied_[i]) {
      liquefied_mass += m;
      ++s.liquefied_count;
    }
    ms += m * saturation_[i];
    mu += m * pore_pressure(i);
    mue += m * excess_pore_pressure_[i];
  }
  const double inv = total_mass_ > 0 ? 1.0 / total_mass_ : 0.0;
  s.liquefied_fraction = liquefied_mass * inv;
  s.mean_saturation = ms * inv;
  s.mean_pore_pressure = mu * inv;
  s.mean_excess_pore_pressure = mue * inv;
  s.tracked_saturation = n ? saturation_[static_cast<std::size_t>(tracked_)] : 0.0;
  return s;
}

CargoLiquefaction& attach_liquefaction(dem::CargoModel& model, const CargoLiquefactionDef& def) {
  auto process = std::make_unique<CargoLiquefaction>(def, model);
  CargoLiquefaction& ref = *process;
  model.attach_process(std::move(process), def.update_interval_steps);
  return ref;
}

const CargoLiquefaction* liquefaction_of(const dem::CargoModel& model) {
  return dynamic_cast<const CargoLiquefaction*>(model.process());
}

}  // namespace holdwatch::liquefaction
