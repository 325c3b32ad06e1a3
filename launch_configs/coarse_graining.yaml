# Coarse-graining rule of the predictor's reduced bed (predictor.model.coarse_graining),
# written by `holdwatch calibrate` (analysis/coarse_graining.hpp says how it is fitted):
#   holdwatch calibrate --counts 32,64 --out launch_configs/coarse_graining.yaml  (verification seeds drawn with seed 532569517)
# The hardening scale multiplies K_G^p, the friction scale both contact friction laws,
# of a reduced bed whose disks are radius_ratio times the full bed's; a scene's reduced
# bed takes them interpolated in ln(ratio). Fitted on one hold section (the reference's);
# a hold of another shape uses them by its ratio (assumed). Moment ratios are geometric
# means over the voyages.
# Errors are against the full bed, the same roll driving both: calibration seeds were
# fitted on, verification seeds only scored.
reference: {scene: s1_supramax_liquefaction.yaml, hold: 3, particle_count: 256, radius_m: 0.495, duration_s: 240, fills: 3}
conditions: [hs1.5, hs5, hs7]
calibration_seeds: [1, 2]
verification_seeds: [407286448, 636031134]
levels:
  - radius_ratio: 2.82842712
    particle_count: 32
    hardening_scale: 0.5451
    friction_scale: 4
    calibration_uncalibrated: {liquefied_rms: 0.07432, t50_error_s: 12.67, moment_sd_ratio: 1.55, shift_moment_ratio: 1.97}
    calibration_calibrated: {liquefied_rms: 0.05765, t50_error_s: 10.5, moment_sd_ratio: 1.14, shift_moment_ratio: 0.924}
    verification_uncalibrated: {liquefied_rms: 0.08335, t50_error_s: 9, moment_sd_ratio: 1.6, shift_moment_ratio: 1.89}
    verification_calibrated: {liquefied_rms: 0.06041, t50_error_s: 5, moment_sd_ratio: 1.33, shift_moment_ratio: 1.03}
  - radius_ratio: 2
    particle_count: 64
    hardening_scale: 0.6362
    friction_scale: 3.562
    calibration_uncalibrated: {liquefied_rms: 0.09212, t50_error_s: 12, moment_sd_ratio: 1.29, shift_moment_ratio: 1.84}
    calibration_calibrated: {liquefied_rms: 0.04879, t50_error_s: 5.667, moment_sd_ratio: 1.25, shift_moment_ratio: 1.03}
    verification_uncalibrated: {liquefied_rms: 0.09273, t50_error_s: 3.5, moment_sd_ratio: 1.62, shift_moment_ratio: 2.76}
    verification_calibrated: {liquefied_rms: 0.07759, t50_error_s: 3.333, moment_sd_ratio: 1.71, shift_moment_ratio: 1.95}
