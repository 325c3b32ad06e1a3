# Ensemble forecast from the predictor, published on /cargo/forecast after every forecast.
# Every array has one entry per element of `times` (n samples). Units: SI; "[-]" = dimensionless.
Header header                        # [-] stamp: model time the forecast starts from
float64 horizon                      # [s] forecast horizon
float64[] times                      # [s] sample times after header.stamp (n)
float64[] liquefied_fraction_p10     # [-] 10th percentile of the liquefied fraction (n)
float64[] liquefied_fraction_p50     # [-] median liquefied fraction (n)
float64[] liquefied_fraction_p90     # [-] 90th percentile of the liquefied fraction (n)
float64[] heeling_moment_p10         # [N m] 10th percentile of the cargo heeling moment (n)
float64[] heeling_moment_p50         # [N m] median cargo heeling moment (n)
float64[] heeling_moment_p90         # [N m] 90th percentile of the cargo heeling moment (n)
float64[] heel_angle_p10             # [rad] 10th percentile of the mean heel angle, + to starboard (n)
float64[] heel_angle_p50             # [rad] median mean heel angle (n)
float64[] heel_angle_p90             # [rad] 90th percentile of the mean heel angle (n)
float64[] residual_gz_area_p10       # [m rad] 10th percentile of the residual GZ area (n)
float64[] residual_gz_area_p50       # [m rad] median residual GZ area (n)
float64[] residual_gz_area_p90       # [m rad] 90th percentile of the residual GZ area (n)
ThresholdForecast[] thresholds       # [-] one entry per warning threshold
