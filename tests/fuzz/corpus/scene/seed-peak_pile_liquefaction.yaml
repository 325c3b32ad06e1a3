# A peak pile (cone at 35 deg) of the V4 cargo, rolled 0.3 rad at 1 Hz with V4's calibrated
# point model and initial saturation 0.5: the pile slumps as its friction falls with saturation.
# Run: holdwatch run launch_configs/scenes/peak_pile_liquefaction.yaml --out out/peak_pile
name: peak_pile_liquefaction
hold: {shape: rectangle, width_m: 0.5, height_m: 0.5, centre_y_m: 0.0, bottom_z_m: 0.0}
cargo:
  particles: {count: 256, radius_m: 0.01, density_kg_m3: 2500}
  fill: {shape: peak, seed: 4, spacing_factor: 1.02, repose_angle_deg: 35, peak_y_m: 0.0, settle_time_s: 1.5}
  layers:
    - {mass_fraction: 1.0, moisture_content: 0.5, friction: 0.8, rolling_friction: 0.6}
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e5}
liquefaction:
  update_interval_steps: 10
  stress_filter_time_s: 0.1
  initial_porosity: 0.5
  initial_saturation: 0.5
  ubcsand: {k_g_p: 1.5, secondary_factor: 1.0, reversal_factor: 0.0, reversal_tolerance: 0.05}
motion:
  type: prescribed
  roll: {amplitude_rad: 0.3, frequency_hz: 1.0}
time: {duration_s: 70, output_interval_s: 0.05, snapshot_interval_s: 10}
