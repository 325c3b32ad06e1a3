# Nowcast state of the cargo in one hold, published on /cargo/<k>/state (>= 1 Hz).
# Units: SI; "[-]" = dimensionless, "[enum]" = one of the constants below.
# Frames (REP-103, ship body frame): x forward, y to port, z up; origin of the hold frame
# "hold_<k>" at the centre of the hold's floor.
uint8 HEALTH_OK=0
uint8 HEALTH_DEGRADED=1
uint8 HEALTH_FAILED=2

Header header                # [-] stamp: model time of the nowcast; frame_id: hold frame
int32 hold_index             # [-] hold number k (1-based, as in the scene), as in the topic name
float64 liquefied_fraction   # [-] fraction 0..1 of the cargo mass that is liquefied
float64 mean_saturation      # [-] mean degree of saturation 0..1 of the pore space
float64 cog_shift_y          # [m] transverse shift of the cargo centre of gravity from upright
float64 cog_shift_z          # [m] vertical shift of the cargo centre of gravity from upright
float64 cargo_moment         # [N m] heeling moment about x from the cargo shift
float64 liquefied_fraction_p10  # [-] p10 of liquefied_fraction over the nowcast's ensemble members
float64 liquefied_fraction_p50  # [-] median (p50) of liquefied_fraction over the members
float64 liquefied_fraction_p90  # [-] p90 of liquefied_fraction over the members
float64 cargo_moment_p10     # [N m] p10 of cargo_moment over the members
float64 cargo_moment_p50     # [N m] median (p50) of cargo_moment over the members
float64 cargo_moment_p90     # [N m] p90 of cargo_moment over the members
float64 saturation_spread    # [-] standard deviation of the members' mean_saturation (0: one member)
int32 ensemble_members       # [-] ensemble members of the nowcast (>= 1; 1: percentiles = value)
float64[] pore_pressure      # [Pa] modelled excess pore pressure at each sensor j (one per sensor)
uint8 model_health           # [enum] HEALTH_*
