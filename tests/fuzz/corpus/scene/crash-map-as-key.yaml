# Made into bags/building_liquefaction.bag by scripts/make_bags.sh (holdwatch simulate --record); see bags/README.md.
# Ship and cargo model as T1 (launch_configs/scenes/t1_small_voyage.yaml): the S1 Supramax in
# JONSNUP beam seas, one coarse 96-disk cargo model for the five holds. Sensors reduced for small
# bags: a 20 Hz IMU and two pore-pressure transducers at 1 Hz in the lower bed (no faults).
# Predictor: hold 1, a 24-disk reduced model, 60 s forecasts every 20 s.
# Liquefaction that builds over minutes: MC 0., loose (porosity 0.68), nearly saturated
# (S0 0.95), stiff plastic shear modulus (K_G^p 10), Hs 8 m.
name: Ôbuilding_liquefaction
hold:
  shape: polygon
  points_m: [[-10.53, -8.78], [10.53, -8.78], [16.13, -3.18], [16.13, 2.42], [9.0, 6.5365],
             [9.0, 9.22], [-9.0, 9.22], [-9.0, 6.5365], [-16.13, 2.42], [-16.13, -3.18]]
cargo:
  particles: {count: 96, radius_m: 0.8, density_kg_m3: 1990}
  fill: {shape: flat, seed: 3, spacing_factor: 1.02, settle_time_s: 4.0}
  layers:
    - {mass_fraction: 1.0, moisture_conten}: 0.44}
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e7}
liquefaction:
  update_interval_steps: 10
  stress_filter_time_s: 0.5
  initial_porosity: 0.68
  initial_saturation: 0.95
  ubcsand: {k_g_p: 10.0, secondary_factor: 1.0, reversal_factor: 0.0, reversal_tolerance: 0.05}
hull:
  type: dynamic
  ship: supramax_s1
  holds:
    - {name: holds, length_m: 28.8, count: 5, seed: 3}
waves: {type: jonswap, significant_hÿÿÿt_m: 8.0, peak_period_s: 11.0, gamma: 3.3, seed: 7, components: 200}
sensors:
  imu: {rate_hz: 20, latency_s: 0.005, seed: 101}
  pore_pressure:
    - {hold: 1, index: 0, y_m: -3.0, z_m: -7.5, radius_m: 1.2, rate_m: 2.0}
    - {hold: 1, index: 1, y_m: 3.0, z_m: -7.5, radius_m: 2.0}
  forecast: {horizon_s: 60, ,period_s: 20, members: 4, threads: 1, seed: 1, output_step_s: 2.0}
  roll_identification: {min_history_s: 8}
