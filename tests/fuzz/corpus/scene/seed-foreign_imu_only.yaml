# The predictor's view of a ship that has only a hull IMU (no pore-pressure transducers): used to
# replay bags recorded by someone else's IMU driver (e.g. sensor_msgs/Imu on /imu/data), with
#   holdwatch replay their.bag --scene bags/scenes/foreign_imu_only.yaml --topic-map /imu/data=/hull/imu --out DIR
# The ship and cargo are T1's (launch_configs/scenes/t1_small_voyage.yaml): the S1 Supramax with
# one coarse wet cargo model for the five holds. No sensors component and no pressure sensors in
# the predictor: it runs its nowcast and forecasts on the IMU alone, without assimilation.
name: foreign_imu_only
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
time: {duration_s: 60, output_interval_s: 0.5}
predictor:
  holds: [1]
  model: {particle_count: 24, liquefaction_interval_steps: 5, settle_time_s: 2.0}
  forecast: {horizon_s: 20, period_s: 10, members: 4, threads: 1, seed: 1, output_step_s: 2.0}
  roll_identification: {min_history_s: 8}
