# S1 heel case for the predictor's acceptance (`holdwatch report s1`): every hold loaded above
# its TML in a high beam sea near roll resonance, so that the cargo of all five holds weakens and
# shifts and the truth's static heel from the cargo shift passes 12 deg (alarm criterion). Every
# hold carries two pore-pressure transducers and is monitored by the predictor.
# Everything not named below is s1_supramax_liquefaction.yaml (ship, hold section, cargo model,
# liquefaction constants, sensor model, predictor model and assimilation), copied unchanged.
# Seen (holdwatch run <this> --set waves.seed=N, 2026-12-13): the bed of every hold gives way in
# one roll past about 8 deg; the shift heel goes from 5 to 12 deg within about 2 s and the ship
# capsizes about 5 s later (seed 1: 12 deg at 190 s, seed 2: 32 s, seed 3: 227 s). In the scene's
# own Hs 5 m, Tp 11 s sea the same loading rolled 300 s without a heel beyond 3 deg; with every
# hold at MC 0.40 instead (mu 0.09, mu_r 0.02 at fill) the cargo shifted before any hold was 50 %
# liquefied (12 deg at 31-110 s), so 0.44 is the case in which liquefaction comes first.
# Validation S1: the Supramax of sim_core/hull/supramax.cpp (supramax_s1(): every
# particular, the GZ table, the five hold lengths, roll period 13.86 s, damping and kappa_eff are
# sourced or marked there) with nickel ore in five holds, in long-crested JONSWAP beam seas.
# Numbers here: "S1" = supramax.cpp, "derived" = computed from it, "assumed" = chosen here.
name: s1_supramax_heel
# Midship hold section of supramax_s1() = hull::hold_section(supramax_s1()) (checked by a test),
# hull frame, roll axis at KG = 10.58 m above the keel.
hold:
  shape: polygon
  points_m: [[-10.53, -8.78], [10.53, -8.78], [16.13, -3.18], [16.13, 2.42], [9.0, 6.5365],
             [9.0, 9.22], [-9.0, 9.22], [-9.0, 6.5365], [-16.13, 2.42], [-16.13, -3.18]]
cargo:
  # The simulator's ("full") model: 256 disks of r = 0.495 m carry the same 384.2 t per metre
  # as the 512 disks of r = 0.35 m below (coarse graining keeps the mass), so the voyage runs
  # faster than real time on one core. (From s1_supramax_jonswap.yaml:)
  # Coarse DEM (assumed): 512 disks of r = 0.35 m ("a hypothetical assembly of many grains",
  # physics.md 1) per hold section. Particle density 1950 kg/m^3 (assumed: the S1 bulk density
  # 1600 kg/m^3 over a 2D disk packing of ~0.82) gives 512 pi 0.35^2 1950 = 384.2 t per metre,
  # x 139.2 m of holds = 53 487 t, the S1 cargo mass (derived).
  particles: {count: 256, radius_m: 0.495, density_kg_m3: 1950}
  fill: {shape: flat, seed: 11, spacing_factor: 1.02, settle_time_s: 6.0}
  layers:
    # Nickel ore declared near its TML (assumed MC 0.37: mu 0.37, mu_r 0.35 by physics.md 2.6).
    - {mass_fraction: 1.0, moisture_content: 0.37}
  # E* = 1e7 Pa (assumed): k_n = 1e7 N/m per metre keeps the overlap under the ~8 m bed's weight
  # below 1 % of a diameter; t_c = 9.6 ms, automatic dt 0.96 ms.
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e7}
hull:
  type: dynamic
  ship: supramax_s1
  initial_roll_deg: 0
  holds:                                     # S1 hold lengths, No. 1 forward
    # assumed: every hold loaded above its TML (MC 0.44: mu 0.025, mu_r 0.02, S 0.98), the
    # moisture of S1's hold 3 (a whole cargo declared below its TML that was not)
    - {name: hold1, length_m: 25.6, seed: 11, moisture_content: 0.44}
    - {name: hold2, length_m: 28.8, seed: 12, moisture_content: 0.44}
    - {name: hold3, length_m: 28.8, seed: 13, moisture_content: 0.44}
    - {name: hold4, length_m: 28.8, seed: 14, moisture_content: 0.44}
    - {name: hold5, length_m: 27.2, seed: 15, moisture_content: 0.44}
# Beam seas, WMO sea state 7 "high" (Hs 6-9 m): Hs 7 m, Tp 13.5 s, gamma 3.3 (assumed: the peak
# near the loaded ship's 13.86 s roll period, the worst heading and period for rolling).
waves: {type: jonswap, significant_height_m: 7.0, peak_period_s: 13.5, gamma: 3.3, seed: 1, components: 300}
# Liquefaction (physics.md 2): the V4 constants (v4_roll_liquefaction.yaml) except K_G^p. The
# hardening rate scales as (p/P_A)^np P_A/p_m, ten times lower at the ~100 kPa of a ship's hold
# than at the ~1 kPa of the 0.5 m container, so K_G^p was raised to 10 (calibrated here: with it
# hold 3 crosses 50 % liquefied at about 110-120 s in s1_supramax_liquefaction.yaml's Hs 5 m sea
# and the drier holds do not liquefy
# within 240 s; K_G^p 1.5 liquefies every hold within a minute, 40 only hold 3 to 23 % in 240 s;
# command: holdwatch run <this> --set time.duration_s=240 --set liquefaction.ubcsand.k_g_p=K).
# Initial porosity 0.68
# (assumed, a loose nickel-ore stow, e = 2.1) puts the declared MC 0.37 at S = 0.73 and hold 3's
# MC 0.44 at S = 0.98, a hold loaded above its TML.
liquefaction:
  update_interval_steps: 10
  stress_filter_time_s: 0.5
  initial_porosity: 0.68
  ubcsand: {k_g_p: 10.0, secondary_factor: 1.0, reversal_factor: 0.0, reversal_tolerance: 0.05}
# Simulated sensors (physics.md 6): a hull IMU at 50 Hz and two pore-pressure transducers per hold at
# the positions the predictor knows (assumed: 2 m above the inner bottom, on the centreline and
# towards the starboard hopper), 2 Hz, 200 Pa noise.
sensors:
  imu: {rate_hz: 50, latency_s: 0.005, seed: 101}
  pore_pressure:
    - {hold: 1, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 201}
    - {hold: 1, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 202}
    - {hold: 2, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 203}
    - {hold: 2, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 204}
    - {hold: 3, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 205}
    - {hold: 3, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 206}
    - {hold: 4, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 207}
    - {hold: 4, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 208}
    - {hold: 5, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 209}
    - {hold: 5, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 1.5, rate_hz: 2, noise_pa: 200, seed: 210}
predictor:
  holds: [1, 2, 3, 4, 5]        # every hold monitored
  # Coarse graining calibrated against the simulator's bed (holdwatch calibrate, README).
  model: {particle_count: 64, liquefaction_interval_steps: 5, coarse_graining: ../coarse_graining.yaml}
  pressure_sensors:             # transducers installed on the centreline, 2 m above the inner bottom
    - {hold: 1, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 1, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 2, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 2, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 3, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 3, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 4, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 4, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 5, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 2.0}
    - {hold: 5, index: 1, y_m: -6.0, z_m: -6.8, radius_m: 2.0}
  # Strong nudging (assumed, tuned on this scene): the coarse model's own compaction rate differs
  # from the full model's (bench error), so the readings are followed closely.
  assimilation: {time_constant_s: 5, max_saturation_step: 0.05}
  forecast: {horizon_s: 120, period_s: 30, members: 8, threads: 2, seed: 1}
  alerts: {onset_fraction: 0.05, liquefied_fraction: 0.5, heel_limit_deg: 12}
time: {duration_s: 480, output_interval_s: 0.5}
