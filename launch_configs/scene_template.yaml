# holdwatch scene template: every key, its unit and its default. Copy what you need; a key you
# leave out takes the default shown, a component you leave out is not built at all. Unknown keys,
# wrong types, non-finite or out-of-range values are refused at load with the file, the key path
# and the reason (`holdwatch validate <scene.yaml>` checks a file without running it).
# Frames: hull frame, y to port, z up, roll axis at the origin; positive roll = starboard down.

name: example                 # scene name used in reports [text]; default: the file name
description: ""              # free text

gravity_m_s2: 9.81            # gravitational acceleration [m/s^2], >= 0

# Hold walls: a closed polygon in the hull frame. Needed by the cargo component.
hold:
  shape: rectangle            # rectangle | bulk_carrier_section | polygon
  thickness_m: 1.0            # section thickness t [m] (results are per this thickness of hold)
  # rectangle
  width_m: 0.5                # [m], required for a rectangle
  height_m: 0.5               # [m], required for a rectangle
  centre_y_m: 0.0             # y of the rectangle's centre line [m]
  bottom_z_m: 0.0             # z of the floor relative to the roll axis [m]
  # bulk_carrier_section (symmetric about y = 0; defaults are a Supramax hold)
  # breadth_m: 32.26          # moulded breadth [m]
  # depth_m: 18.0             # moulded depth to the main deck [m]
  # double_bottom_m: 1.8      # inner-bottom height above the baseline [m]
  # hopper_width_m: 5.0       # horizontal width of a hopper tank [m]
  # hopper_height_m: 3.5      # vertical rise of the hopper slope [m]
  # topside_height_m: 4.0     # vertical drop of the topside-tank slope at the side shell [m]
  # hatch_half_width_m: 8.5   # half the hatch width [m]
  # coaming_height_m: 2.0     # hatch coaming above the deck [m]
  # keel_z_m: -9.0            # baseline z relative to the roll axis [m]
  # polygon
  # points_m: [[-0.25, 0], [0.25, 0], [0.25, 0.5], [-0.25, 0.5]]   # [y, z] vertices [m]

# Cargo: 2D DEM of disks (physics.md section 1). Naming it builds the cargo model.
cargo:
  particles:
    count: 256                # number of disks, 1 .. 1e6
    radius_m: 0.01            # one radius [m], or radius_min_m / radius_max_m for a uniform spread
    # radius_min_m: 0.01      # [m]
    # radius_max_m: 0.01      # [m], >= radius_min_m
    density_kg_m3: 2500       # particle density rho_p [kg/m^3]
  fill:
    shape: flat               # flat (trimmed) | peak (cone at the repose angle)
    seed: 1                   # seed of the deterministic fill, 0 .. 2^31-1
    spacing_factor: 1.05      # lattice pitch / particle diameter, 0.9 .. 3 (1 = touching at start)
    jitter: 0.5               # random shift as a share of the free gap, 0 .. 1
    repose_angle_deg: 35      # slope of a peak pile [deg], 0 .. 80
    peak_y_m: 0.0             # y of the peak [m]
    settle_time_s: 1.0        # settling under gravity with the hold at rest before t = 0 [s]
  layers:                     # counted from the bottom by mass; default one layer at MC 0.35
    - mass_fraction: 1.0      # share of the cargo mass (0, 1]; the layers add up to 1
      moisture_content: 0.35  # MC, wet basis, 0 .. 0.99; friction follows physics.md 2.6
      # friction: 0.8         # override of the sliding friction mu [-]; with liquefaction it
      #                       # is mu at the layer's initial saturation S0 and the saturation
      #                       # law is scaled to it: mu(S) = friction f(S)/f(S0)
      # rolling_friction: 0.6 # override of the rolling friction mu_r [-]; likewise scaled
  contact:
    model: rolling_resistance_linear   # linear | rolling_resistance_linear
    effective_modulus_pa: 1.0e5        # E* [Pa]; k_n = 2 rbar t E* / L (PFC), (0, 1e12]
    normal_to_shear_ratio: 2.0         # kappa* = k_n / k_s [-], 1 .. 100
    damping_normal: 0.2                # beta_n, critical damping ratio [-], 0 .. 0.99
    damping_shear: 0.2                 # beta_s [-], 0 .. 0.99
    dashpot_mode: 3                    # PFC mode 0..3: bit 0 no tension, bit 1 no shear dashpot when sliding

# Liquefaction of the cargo (physics.md section 2): a UBCSAND point model in every disk, run
# every update_interval_steps DEM steps; saturation rises with compaction, friction falls with
# saturation, radii follow the void ratio. Needs the cargo component. Leave it out for a dry
# cargo: no liquefaction state is built and the DEM's process stage stays off.
liquefaction:
  update_interval_steps: 10        # k: update every k DEM steps [-], >= 1
  stress_filter_time_s: 0.05       # time constant of the particle-stress low-pass filter [s]; 0 = off
  radius_tolerance: 1.0e-3         # relative radius change that triggers a radius update [-], (0, 0.1)
  specific_gravity: 2.65           # G_s of the solids [-]
  initial_porosity: 0.5            # n0 [-], (0, 1); e0 = n0 / (1 - n0)
  saturation_at_liquefaction: 1.0  # S_sat [-], (0, 1]: liquefied at S >= S_sat (point model and curve)
  initial_saturation: 0.5          # S0 of every disk [-]; leave out to derive it from each layer's
                                   # moisture_content, S = w G_s / e0 with w = MC / (1 - MC) (refused
                                   # if above S_sat; MC 0.35 here would give 1.43 at porosity 0.5)
  tracked_particle_yz_m: [0.0, 0.05]  # [y, z] [m]: the disk nearest it is tracked; default: nearest the CoG
  ubcsand:                         # point model (physics.md 2.2); defaults are physics.md 2.7's
    phi_peak_deg: 33.0             # peak friction angle [deg]
    phi_cv_deg: 32.0               # constant-volume friction angle [deg], <= phi_peak_deg
    cohesion_pa: 0.0               # c' [Pa]
    k_b_e: 5.0e5                   # elastic bulk modulus number [-]
    k_g_e: 1.0e5                   # elastic shear modulus number [-]
    k_g_p: 1.0e5                   # plastic shear modulus number K_G^p [-] (V4 calibrates 1.5)
    me: 0.5                        # bulk modulus exponent [-], 0 .. 1
    ne: 0.5                        # shear modulus exponent [-], 0 .. 1
    np: 0.5                        # plastic modulus exponent [-], 0 .. 1
    r_f: 0.98                      # failure ratio [-], (0, 1)
    p_a_pa: 1.0e5                  # reference pressure P_A [Pa]
    n1_60: 10                      # (N1)60 [-]; hard = min(1, max(0.5, 0.1 (N1)60))
    fac_hard: 1.0                  # densification multiplier on secondary surfaces [-], > 0
    secondary_factor: 4.0          # a in K (a + b n_rev) on secondary surfaces [-] (UBC3D-PLM 4)
    reversal_factor: 0.5           # b in K (a + b n_rev) [-] (UBC3D-PLM 0.5)
    fac_post: 1.0                  # floor of the post-liquefaction degradation [-], (0, 1]; 1 = none
    reversal_tolerance: 0.0        # drop of the stress ratio below the surface that is not a reversal [-]
    min_mean_stress_pa: 1.0        # floor on p' in the moduli and hardening law [Pa]
  soil_water:                      # van Genuchten curve (physics.md 2.4)
    g_a_1_m: 0.5                   # alpha [1/m]
    g_n: 1.23                      # n [-]
    g_c: -0.624                    # exponent (-m) [-], < 0
    s_res: 0.0                     # residual saturation [-], below saturation_at_liquefaction
    max_suction_head_m: 1.0e5      # dry-end clamp of the suction head [m of water]

# Motion of the hold with the hull.
motion:
  type: prescribed            # none | prescribed (the parts below need prescribed)
  sway:                       # y_O(t) [m]: amplitude sin(2 pi f t + phase) or amplitude (1 - cos(...))
    amplitude_m: 0.0          # [m]
    frequency_hz: 0.0         # [Hz], > 0 with an amplitude
    phase_rad: 0.0            # [rad]
    waveform: sine            # sine | one_minus_cos
  heave:                      # z_O(t) [m], same keys as sway
    amplitude_m: 0.0
  roll:                       # phi(t) [rad]
    amplitude_rad: 0.0        # [rad]
    frequency_hz: 0.0         # [Hz]
    phase_rad: 0.0            # [rad]
    waveform: sine            # sine | one_minus_cos
  tilt:                       # static incline: half-cosine ramp from 0 to angle_deg, then held
    angle_deg: 0              # [deg], -180 .. 180 (required when tilt is given)
    ramp_time_s: 0            # [s]
    start_time_s: 0           # [s]
  time_series:                # sampled motion added to the above
    file: example_motion.csv  # CSV relative to the scene file, header t_s,sway_m,heave_m,roll_rad

# Hull roll (physics.md 4, scene/ship_schema.cpp). prescribed: the hold follows `motion:`.
# dynamic: the hull rolls in the waves, two-way coupled with one cargo model per hold (motion must
# then be none); the ship data describe the LOADED ship, the cargo included as a rigid body.
hull:
  type: prescribed            # prescribed | dynamic
  # ship: custom              # custom (the keys below) | supramax_s1 (sim_core/hull/supramax.cpp)
  # displacement_kg: 15.0     # Delta [kg], required for custom
  # gm_m: 0.073               # GM0 [m]; give two of gm_m, roll_inertia_kg_m2 and
  # roll_inertia_kg_m2: 0.236 #   I44 + A44 of the loaded ship [kg m^2]
  # natural_frequency_rad_s: 6.75  # w_n [rad/s] (or roll_period_s [s]); all three must agree to 1 %
  # roll_period_s: 0.93       # T_r [s], instead of natural_frequency_rad_s
  # added_inertia_ratio: 0    # A44 / I44 [-], >= 0; default 0
  # damping_ratio: 0.05       # linear roll damping ratio zeta [-], >= 0; default 0.05
  # quadratic_damping_ratio: 0  # B2 / (I44 + A44) [1/rad], >= 0; default 0
  # cog_offset_y_m: 0         # transverse CoG offset of the loaded ship, port positive [m]
  # gz:                       # righting arm of the loaded condition
  #   type: wall_sided        # wall_sided | table | section
  #   bm_m: 0.15              # BM [m], required for wall_sided: GZ = sin(phi) (GM + BM tan^2 / 2)
  #   cap_angle_deg: 40       # tan^2 held beyond this heel (deck edge / bilge) [deg], (0, 90)
  #   heel_deg: [0, 10, 20, 30, 40]          # table: heel angles [deg], ascending in [0, 180]
  #   gz_m: [0, 0.05, 0.11, 0.14, 0.12]      # table: GZ at those angles [m]
  #   shape: rectangle        # section: the watertight hull section (hull frame: y to port, z up,
  #                           #   roll axis at the origin), rectangle | polygon; GZ at 0..180 deg
  #                           #   from the waterline that floats the displacement at each heel,
  #                           #   G on the centre line where it gives gm_m (sim_core/hull/hull_section.hpp)
  #   width_m: 0.3            # section rectangle: breadth [m], required
  #   height_m: 0.3           # section rectangle: depth, keel to deck [m], required
  #   bottom_z_m: -0.05       # section rectangle: keel z [m], default 0
  #   points_m: [[-0.15, -0.05], [0.15, -0.05], [0.15, 0.25], [-0.15, 0.25]]
  #                           # section polygon: [y, z] vertices [m], simple, symmetric about y = 0
  #   length_m: 1.0           # section: prismatic length [m]; submerged area =
  #                           #   displacement / (water_density length); default 1 (unit thickness)
  #   water_density_kg_m3: 1025   # section: [kg/m^3], default 1025
  # wave_slope_coefficient: 1.0   # kappa_eff [-], 0..1; default 1 (supramax_s1: its data)
  # flooding_angle_deg: 180   # down-flooding angle [deg] (IS Code, residual area); 180 = none
  # deck_edge_angle_deg: 180  # deck-edge immersion [deg] (Grain Code heel limit); 180 = none
  # initial_roll_deg: 0       # phi(0) [deg], -90..90
  # initial_roll_rate_deg_s: 0  # phi'(0) [deg/s]
  # coupling_interval_s: 0    # hull-cargo exchange h [s]; 0 = automatic, min(T_r / 200, t_c);
  #                           #   above the cargo contact duration t_c it is refused
  # holds:                    # one cargo model (a copy of `cargo:`) per entry; required for
  #                           #   custom, default the data set's holds for supramax_s1
  #   - name: hold1           # column prefix in timeseries.csv; default hold<k>
  #     length_m: 25.6        # length of one hold [m] (section moments x length / thickness)
  #     count: 1              # identical holds this model stands for, 1..100
  #     moisture_content: 0.37  # replaces cargo.layers by one layer at this MC [-]
  #     seed: 11              # fill seed of this hold, default cargo.fill.seed

# Waves (physics.md 3), long-crested beam seas from starboard; need a dynamic hull.
waves:
  type: none                  # none | regular | jonswap
  # depth_m: 0                # water depth [m]; 0 = deep water
  # amplitude_m: 0.02         # regular: a [m], required
  # frequency_rad_s: 6.75     # regular: w [rad/s], required
  # phase_rad: 0              # regular: phase at t = 0 [rad]
  # significant_height_m: 5.0 # jonswap: Hs [m], required
  # peak_period_s: 11.0       # jonswap: Tp [s], required
  # gamma: 3.3                # jonswap: peak enhancement, 1..10
  # seed: 1                   # jonswap: seed of phases and frequency jitter
  # components: 300           # jonswap: number of components, 1..100000

# The liquefaction predictor (system.md "The predictor"); needs a dynamic hull (the ship whose
# stability it assesses). Not named: no predictor is built.
# predictor:
#   holds: [1, 3]             # monitored hold numbers (1..), default every hold
#   model:                    # the reduced cargo model of each monitored hold
#     particle_count: 64      # disks per hold section, 4..100000; radius grows to keep the mass
#     settle_time_s: 6.0      # settling of the reduced model [s], default cargo.fill.settle_time_s
#     liquefaction_interval_steps: 5   # liquefaction update every k steps, 1..1000
#     dt_of_stable_limit: 0.7 # time step as a share of the stable limit, (0, 1]
#     coarse_graining: ../coarse_graining.yaml   # the rule `holdwatch calibrate` wrote (relative
#                             # to this file): the two scales below at the bed's radius ratio
#                             # r_reduced / r; refused beside them, or outside the fitted ratios
#     hardening_scale: 1.0    # or given: K_G^p of the reduced model over the simulator's (the
#                             # compaction rate), default 1
#     friction_scale: 1.0     # and the multiplier of both contact friction laws (the bed's shift),
#                             # default 1
#     dt_s: 0.005             # or an explicit time step [s] (refused above the stable limit)
#   pressure_sensors:         # installed transducers the predictor assimilates
#     - {hold: 3, index: 0, y_m: 0.0, z_m: -6.8, radius_m: 2.0}   # index j, position [m],
#                             # particles within radius_m [m] are averaged (default 1.5)
#   assimilation: {enabled: true, time_constant_s: 30, max_saturation_step: 0.02}
#                             # nudging relaxation time [s]; largest saturation change per reading
#   ensemble:                 # the nowcast as an ensemble (sim_core/predictor/ensemble_analysis.hpp)
#     members: 1                    # 1: one model, nudged (assimilation above); more: each member
#                                   # draws the moisture, hardening scale and fill, and a stochastic
#                                   # EnKF updates them all; forecast members start from them
#     moisture_sd: 0.01             # std of a member's cargo-wide moisture offset (wet basis) [-]
#     hardening_log_sd: 0           # std of ln(hardening scale) of a member [-], analysed from
#                                   # the excess pore pressure (0: every member the declared one)
#     analysis_interval_s: 10       # time between analyses [s]
#     observation_error_pa: 300     # std of reading minus model at a sensor [Pa]
#     prior_spread_relaxation: 0.5  # RTPS alpha: share of the prior spread kept [-]
#     seed: 1                       # the members' draws
#   forecast: {enabled: true, horizon_s: 120, period_s: 30, members: 8, threads: 2, seed: 1,
#              output_step_s: 2.0}   # horizon, time between forecasts, sampling [s]; ensemble size
#   roll_identification: {order: 4, step_s: 1.0, memory_s: 300, min_history_s: 30}
#                             # AR order 2..8, resampling step (also the knot spacing of the
#                             # roll futures: shorter puts more acceleration noise in them),
#                             # RLS memory, history before trust [s]
#   alerts:
#     onset_fraction: 0.05          # caution: liquefied fraction [-]
#     liquefied_fraction: 0.5       # warning: liquefied fraction [-]
#     forecast_probability: 0.5     # warning: P(liquefied within the horizon) [-]
#     heel_forecast_probability: 0.3  # warning: P(heel beyond the limit within the horizon) [-]
#     heel_alarm_probability: 0.5   # that warning becomes an alarm at this P [-] ...
#     heel_alarm_within_s: 30       # ... with the members' median time to the limit this near [s]
#                                   # (0: never; the heel goes from 5 deg to capsizing in seconds)
#     heel_limit_deg: 12            # alarm: static heel from the cargo shift [deg]
#     residual_area_min_m_rad: 0.075  # alarm: residual area [m rad]
#     min_on_time_s: 5              # a condition must hold this long to raise [s]
#     forecast_min_on_time_s: 0     # the same for the forecast rules (9102, 9104): their value
#                                   # changes only when a forecast arrives, a hold time only delays
#     min_off_time_s: 30            # and be clear this long to clear [s]
#     escalation_time_s: 300        # unacknowledged warning -> alarm [s]
#   use_accelerometer: true   # drive the model with the IMU's specific force (sway, heave)
#   motion_filter:            # Kalman filter of the IMU roll before it drives the models
#                             # (sim_core/predictor/motion_filter.hpp: the roll acceleration
#                             # shakes the cargo, so sensor noise must not reach it)
#     enabled: true
#     roll_noise_rad: 0.0005        # orientation noise std the filter assumes [rad]
#     roll_rate_noise_rad_s: 0.001  # gyro noise std [rad/s]
#     jerk_density: 2.0e-4          # white-jerk spectral density: the filter's bandwidth [rad^2/s^5]
#     accel_time_constant_s: 0.1    # low-pass of the specific force [s]
#   sensor_check:             # transducers that disagree with their hold's others are suspect
#                             # (caution 9202) and left out of the assimilation until they agree
#                             # (sim_core/predictor/sensor_check.hpp)
#     enabled: true
#     window_s: 20                  # time constant of a sensor's mean innovation [s]
#     suspect_innovation_pa: 400    # its mean minus the others' beyond this ... [Pa]
#     suspect_after_s: 20           # ... this long: suspect [s]
#     agree_after_s: 60             # within half the limit this long: trusted again [s]
#   measured_list:            # the IMU roll averaged over whole roll periods: the ship's list,
#                             # which raises the heel alarm (9105) beside the model's heel
#                             # (sim_core/predictor/measured_list.hpp)
#     enabled: true
#     window_periods: 2             # averaging window in identified roll periods [-]
#     fallback_window_s: 30         # window while no roll period is identified [s]
#     max_window_s: 120             # longest window [s]
# Simulated sensors (physics.md 6, scene/sensor_schema.cpp); need a dynamic hull. What is not
# named is not built. The simulator node publishes them on /hull/imu and
# /hold/<hold>/pore_pressure/<index>; each sensor draws from its own seeded stream.
# sensors:
#   imu:                      # the hull IMU (sensor_msgs/Imu: roll quaternion, rates, specific force)
#     rate_hz: 50             # sampling rate [Hz], 1..1000; default 50
#     noise:                  # white noise standard deviations
#       roll_rad: 0.0005      # of the roll angle [rad]; default 0.0005
#       roll_rate_rad_s: 0.001  # of the roll rate [rad/s]; default 0.001
#       accel_m_s2: 0.01      # of each acceleration axis [m/s^2]; default 0.01
#     bias:                   # constant offsets
#       roll_rad: 0           # [rad], -0.5..0.5; default 0
#       roll_rate_rad_s: 0    # [rad/s], -0.5..0.5; default 0
#     quantisation_rad: 0     # quantisation step of the roll output [rad], 0..0.1; 0 = none
#     latency_s: 0.005        # measurement to delivery [s], 0..10; default 0.005
#     dropout: 0              # probability that a sample is lost [-], 0..1; default 0
#     seed: 101               # noise stream seed; default 101
#   pore_pressure:            # transducers; FluidPressure readings are absolute [Pa]
#     - hold: 1               # hold number (1 = first entry of hull.holds); default 1
#       index: 0              # sensor number j in /hold/<k>/pore_pressure/<j>, 0..999; default
#                             #   its position in this list; (hold, index) must be unique
#       y_m: 0.0              # position in the hold section, hull frame [m], required, inside
#       z_m: -7.0             #   the hold polygon
#       radius_m: 0.05        # pore pressure averaged over particles within this distance [m];
#                             #   the nearest particle when none is that close; default 0.05
#       rate_hz: 2            # sampling rate [Hz], 0.01..100; default 2
#       noise_pa: 50          # white noise standard deviation [Pa]; default 50
#       dropout: 0            # probability that a reading is lost [-], 0..1; default 0
#       faults:               # faults active over [start_s, end_s]; default none
#         - type: stuck       # stuck (holds the reading) | drift | dropout (no readings)
#           start_s: 100      # [s] of simulated time; default 0
#           end_s: 200        # [s]; default never
#           drift_pa_s: 0     # drift rate [Pa/s], required for (and only for) type: drift
#       seed: 202             # noise stream seed; default 202 + position in the list

time:
  duration_s: 2               # simulated time after settling [s]
  dt_s: 1.0e-4                # time step [s]; leave out for the automatic step. A step above the
                              # stability limit is refused (holdwatch validate prints the limit)
  auto_dt_fraction: 0.1       # automatic dt as a share of the contact duration, (0, 0.1]
  output_interval_s: 0.01     # time-series sampling [s]; wall loads are means over the interval
  snapshot_interval_s: 0      # particle snapshots [s]; 0 = none

outputs:
  plot: true                  # write plot.png (and snapshot pictures) with gnuplot
  snapshots: true             # write snapshots/ when snapshot_interval_s > 0
