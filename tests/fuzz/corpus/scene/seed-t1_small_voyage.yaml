# T1: a small, fast voyage for the node integration tests and the node benchmarks (not a
# validation case). The S1 Supramax (sim_core/hull/supramax.cpp) in JONSWAP beam seas with ONE
# coarse cargo model standing for all five holds: 96 disks of r = 0.8 m per section (assumed),
# density 1990 kg/m^3 so that 96 pi 0.8^2 1990 = 384 t per metre as in S1 (derived), x 28.8 m
# x 5 holds = 55 300 t. The cargo is wet (MC 0.44, the S1 hold-3 condition) with the
# liquefaction model on. Sensors: a 100 Hz IMU and two pore-pressure transducers in the lower
# bed; sensor 1 drops out from 5 s to 40 s, so the predictor reports it lost (a caution).
name: t1_small_voyage
hold:
  shape: polygon
  points_m: [[-10.53, -8.78], [10.53, -8.78], [16.13, -3.18], [16.13, 2.42], [9.0, 6.5365],
             [9.0, 9.22], [-9.0, 9.22], [-9.0, 6.5365], [-16.13, 2.42], [-16.13, -3.18]]
cargo:
  particles: {count: 96, radius_m: 0.8, density_kg_m3: 1990}
  fill: {shape: flat, seed: 3, spacing_factor: 1.02, settle_time_s: 4.0}
  layers:
    - {mass_fraction: 1.0, moisture_content: 0.44}
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e7}
liquefaction:
  update_interval_steps: 10
  initial_porosity: 0.5
  initial_saturation: 0.8
hull:
  type: dynamic
  ship: supramax_s1
  holds:
    - {name: holds, length_m: 28.8, count: 5, seed: 3}
waves: {type: jonswap, significant_height_m: 5.0, peak_period_s: 11.0, gamma: 3.3, seed: 7, components: 200}
sensors:
  imu: {rate_hz: 100, latency_s: 0.005, seed: 101}
  pore_pressure:
    - {hold: 1, index: 0, y_m: -3.0, z_m: -7.5, radius_m: 1.2, rate_hz: 2, noise_pa: 50, seed: 202}
    - {hold: 1, index: 1, y_m: 3.0, z_m: -7.5, radius_m: 1.2, rate_hz: 2, noise_pa: 50, seed: 203,
       faults: [{type: dropout, start_s: 5, end_s: 40}]}
time: {duration_s: 60, output_interval_s: 0.5}
# The predictor monitors the one hold with a 24-disk reduced model and the two transducers; a
# short roll history and forecast so that a 30 s test run sees forecasts (assumed, test only).
predictor:
  holds: [1]
  model: {particle_count: 24, liquefaction_interval_steps: 5, settle_time_s: 2.0}
  pressure_sensors:
    - {hold: 1, index: 0, y_m: -3.0, z_m: -7.5, radius_m: 2.0}
    - {hold: 1, index: 1, y_m: 3.0, z_m: -7.5, radius_m: 2.0}
  forecast: {horizon_s: 20, period_s: 10, members: 4, threads: 1, seed: 1, output_step_s: 2.0}
  roll_identification: {min_history_s: 8}
