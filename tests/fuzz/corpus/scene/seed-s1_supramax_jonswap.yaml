# Validation S1 (validation.md): the Supramax of sim_core/hull/supramax.cpp (supramax_s1(): every
# particular, the GZ table, the five hold lengths, roll period 13.86 s, damping and kappa_eff are
# sourced or marked there) with nickel ore in five holds, in long-crested JONSWAP beam seas.
# Numbers here: "S1" = supramax.cpp, "derived" = computed from it, "assumed" = chosen here.
name: s1_supramax_jonswap
# Midship hold section of supramax_s1() = hull::hold_section(supramax_s1()) (checked by a test),
# hull frame, roll axis at KG = 10.58 m above the keel.
hold:
  shape: polygon
  points_m: [[-10.53, -8.78], [10.53, -8.78], [16.13, -3.18], [16.13, 2.42], [9.0, 6.5365],
             [9.0, 9.22], [-9.0, 9.22], [-9.0, 6.5365], [-16.13, 2.42], [-16.13, -3.18]]
cargo:
  # Coarse DEM (assumed): 512 disks of r = 0.35 m ("a hypothetical assembly of many grains",
  # physics.md 1) per hold section. Particle density 1950 kg/m^3 (assumed: the S1 bulk density
  # 1600 kg/m^3 over a 2D disk packing of ~0.82) gives 512 pi 0.35^2 1950 = 384.2 t per metre,
  # x 139.2 m of holds = 53 487 t, the S1 cargo mass (derived).
  particles: {count: 512, radius_m: 0.35, density_kg_m3: 1950}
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
    - {name: hold1, length_m: 25.6, seed: 11}
    - {name: hold2, length_m: 28.8, seed: 12}
    # assumed: No. 3 loaded wetter, above its TML (MC 0.44: mu 0.025, mu_r 0.02), the hold that
    # liquefies first in this scene
    - {name: hold3, length_m: 28.8, seed: 13, moisture_content: 0.44}
    - {name: hold4, length_m: 28.8, seed: 14}
    - {name: hold5, length_m: 27.2, seed: 15}
# Beam seas, WMO sea state 6 "rough" (Hs 4-6 m); Hs 5 m, Tp 11 s, gamma 3.3 (assumed: a winter
# monsoon sea on the Indonesia - China nickel-ore route). 300 jittered components (waves/wave_field.hpp).
waves: {type: jonswap, significant_height_m: 5.0, peak_period_s: 11.0, gamma: 3.3, seed: 1, components: 300}
time: {duration_s: 600, output_interval_s: 0.5}
