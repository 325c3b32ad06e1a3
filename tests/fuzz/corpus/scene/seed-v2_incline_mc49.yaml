# Validation V2 (validation.md): the V1 container (1024 disks) tilted slowly to 50 deg and held.
# At MC = 24 % (mu 0.9, mu_r 0.6) the pile stays essentially in place; at MC = 49 % it flows to
# the low side. Friction from the moisture through the clamped fits of physics.md 2.6.
name: v2_incline_mc49
hold: {shape: rectangle, width_m: 0.5, height_m: 0.5, centre_y_m: 0.0, bottom_z_m: 0.0}
cargo:
  particles: {count: 1024, radius_m: 0.005, density_kg_m3: 2500}
  fill: {shape: flat, seed: 7, spacing_factor: 1.02, settle_time_s: 1.5}
  layers:
    - {mass_fraction: 1.0, moisture_content: 0.49}
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e5}
motion:
  type: prescribed
  tilt: {angle_deg: 50, ramp_time_s: 10, start_time_s: 0}
time: {duration_s: 15, output_interval_s: 0.05, snapshot_interval_s: 5}
