# Validation V3 (validation.md): a peak pile poured into a wide box and left to slump; the
# repose angle of its free surface falls as the moisture content rises (friction table of
# physics.md 2.6). Change the moisture with --set cargo.layers... or use the test sweep.
name: v3_repose
hold: {shape: rectangle, width_m: 1.0, height_m: 0.5, centre_y_m: 0.0, bottom_z_m: 0.0}
cargo:
  particles: {count: 800, radius_m: 0.005, density_kg_m3: 2500}
  fill: {shape: peak, seed: 3, spacing_factor: 1.02, repose_angle_deg: 60, peak_y_m: 0.0, settle_time_s: 0.0}
  layers:
    - {mass_fraction: 1.0, moisture_content: 0.24}
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e5}
motion: {type: none}
time: {duration_s: 3, output_interval_s: 0.05, snapshot_interval_s: 3}
