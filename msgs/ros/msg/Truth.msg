# True values from the simulator for evaluation, published on /truth/state; never read by the
# predictor. Units: SI; "[-]" = dimensionless. Angles about the ship x axis, + to starboard down
# (REP-103 roll about x forward).
Header header                # [-] stamp: simulation time
float64 roll                 # [rad] true instantaneous roll angle
float64 heel                 # [rad] true mean heel angle (roll averaged over the roll period)
HoldTruth[] holds            # [-] one entry per simulated hold
