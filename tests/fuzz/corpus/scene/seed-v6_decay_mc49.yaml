# Validation V6 (validation.md): a model-scale box 0.3 m x 0.3 m floating at a draft of one sixth
# of its height (0.05 m), roll inertia 0.236 kg m^2, natural roll frequency 6.75 rad/s, 726 disks
# r = 0.002 m, density 1642.865 kg/m^3 (14.988 kg per metre), MC 49 %. Roll decay from 15 deg in
# calm water. A 2D section of unit thickness: every mass, inertia and moment is per metre.
# Sources: V6 = validation.md; "derived" = computed here from V6; "assumed" = chosen here.
name: v6_decay_mc49
# The box's inside, roll axis at the waterline on the centre line (assumed): floor 0.05 m below.
hold: {shape: rectangle, width_m: 0.3, height_m: 0.3, centre_y_m: 0.0, bottom_z_m: -0.05}
cargo:
  particles: {count: 726, radius_m: 0.002, density_kg_m3: 1642.865}   # V6
  fill: {shape: flat, seed: 1, spacing_factor: 1.02, settle_time_s: 1.0}
  layers:
    - {mass_fraction: 1.0, moisture_content: 0.49}   # V6; friction from physics.md 2.6
  contact: {model: rolling_resistance_linear, effective_modulus_pa: 1.0e5}   # physics.md 2.7
hull:
  type: dynamic
  displacement_kg: 15.0            # derived: fresh water 1000 kg/m^3 x 0.3 m x 0.05 m (assumed fresh)
  roll_inertia_kg_m2: 0.236        # V6, the loaded box (cargo included, added inertia included)
  natural_frequency_rad_s: 6.75    # V6; with the two above GM = 0.0731 m (derived)
  damping_ratio: 0.1               # assumed: not given by V6; sharp-bilged box at model scale
  gz: {type: wall_sided, bm_m: 0.15, cap_angle_deg: 18.43}   # derived: BM = B^2 / (12 T); cap at
                                   # bilge emergence atan(2 T / B)
  wave_slope_coefficient: 1.0      # assumed (the IS Code formula exceeds 1 for this box)
  initial_roll_deg: 15             # V6
  holds:
    - {name: box, length_m: 1.0}   # the unit-thickness section itself
waves: {type: none}
time: {duration_s: 8, output_interval_s: 0.01}
