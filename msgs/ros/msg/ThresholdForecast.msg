# Forecast crossing of one warning threshold (element of CargoForecast.thresholds).
# Units: SI; "[-]" = dimensionless.
string name                  # [-] threshold name, e.g. "heel_angle_rad>0.209"
float64 probability          # [-] probability 0..1 of crossing within the horizon
float64 time_to_crossing_p10 # [s] 10th percentile of the time from header.stamp to crossing (inf: none)
float64 time_to_crossing_p50 # [s] median time to crossing (inf: no crossing in most members)
float64 time_to_crossing_p90 # [s] 90th percentile of the time to crossing (inf: none)
