# True state of one hold (element of Truth.holds). Simulator only. Units: SI; "[-]" = dimensionless.
int32 hold_index             # [-] hold number k (1-based, as in the scene)
float64 liquefied_fraction   # [-] true fraction 0..1 of the cargo mass that is liquefied
float64 cargo_moment         # [N m] true heeling moment about x from the cargo shift
