# Validation V1 (validation.md): 0.5 m x 0.5 m container, 201.06 kg of cargo per metre
# (1024 disks of r = 0.005 m, 2500 kg/m^3), swayed horizontally y(t) = 0.3 (1 - cos(2 pi 0.5 t)) m
# (the form of the LAMMPS peer scripts) for 40 s after a 3 s settle. Contacts of physics.md 2.7
# with the friction of MC = 44 %. dt = 5e-4 s.
name: v1_sway_1024_dt5e-4
hold: {shape: rectangle, width_m: 0.5, height_m: 0.5, centre_y_m: 0.0, bottom_z_m: 0.0}
cargo:
  particles: {count: 1024, radius_m: 0.005, density_kg_m3: 2500}
  fill: {shape: flat, seed: 12345, spacing_factor: 1.02, settle_time_s: 3.0}
  layers:
    - {mass_fraction: 1.0, moisture_content: 0.44}
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e5, normal_to_shear_ratio: 2.0,
            damping_normal: 0.2, damping_shear: 0.2, dashpot_mode: 3}
motion:
  type: prescribed
  sway: {amplitude_m: 0.3, frequency_hz: 0.5, waveform: one_minus_cos}
time: {duration_s: 40, dt_s: 5e-4, output_interval_s: 0.01}
