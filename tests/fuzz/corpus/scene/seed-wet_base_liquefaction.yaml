# A wet base: the bottom fifth of the cargo (by mass) at MC 49 %, the rest at MC 30 %, in the V4
# container and roll (0.3 rad at 1 Hz) with V4's calibrated point model. Saturation from the
# moisture, S = w G_s / e0 (w = MC / (1 - MC)): at G_s 2.65 and porosity 0.72 (e0 2.571) the
# base starts at S = 0.990 (friction 0.0045) and the rest at S = 0.442 (friction 0.9). Porosity
# 0.72 is the lowest round value at which MC 49 % fits in the pores (0.5 would give S = 2.5).
# Run: holdwatch run launch_configs/scenes/wet_base_liquefaction.yaml --out out/wet_base
name: wet_base_liquefaction
hold: {shape: rectangle, width_m: 0.5, height_m: 0.5, centre_y_m: 0.0, bottom_z_m: 0.0}
cargo:
  particles: {count: 256, radius_m: 0.01, density_kg_m3: 2500}
  fill: {shape: flat, seed: 4, spacing_factor: 1.02, settle_time_s: 1.5}
  layers:
    - {mass_fraction: 0.2, moisture_content: 0.49}
    - {mass_fraction: 0.8, moisture_content: 0.30}
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e5}
liquefaction:
  update_interval_steps: 10
  stress_filter_time_s: 0.1
  specific_gravity: 2.65
  initial_porosity: 0.72
  tracked_particle_yz_m: [0.0, 0.1]
  ubcsand: {k_g_p: 1.5, secondary_factor: 1.0, reversal_factor: 0.0, reversal_tolerance: 0.05}
motion:
  type: prescribed
  roll: {amplitude_rad: 0.3, frequency_hz: 1.0}
time: {duration_s: 60, output_interval_s: 0.05, snapshot_interval_s: 10}
