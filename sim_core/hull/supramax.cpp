// S1 Supramax data set.
//
// No single real ship: principal dimensions are those common to 55-58 000 t DWT Supramax
// designs of the 2000s-2010s (LOA ~190 m, Panamax-lock breadth 32.26 m, depth ~18 m, scantling
// draught ~12.8 m, five holds), marked "typical". The cross curves are estimated here by a
// prismatic-midship-section calculation (scripts/s1_gz_table.py: constant displaced area,
// bilge radius 2 m, no hatch-cover buoyancy), not taken from a stability booklet; they give
// KM = 13.23 m, close to the KB + BM estimate for C_b 0.84 (6.7 + 6.7 m).
//
// Loading condition (assumed): full-draught nickel-ore condition with KG 10.58 m (GM 2.65 m,
// inside the 1.5-3 m band the project asked for). A homogeneous, trimmed ore load in all five
// holds would sit lower (cargo CoG ~5.5 m above keel gives KG ~6.5 m and GM ~6.7 m, a very
// stiff ship); the chosen KG stands for a higher-stowed cargo with a roll period nearer the
// wave periods, the case that matters for liquefaction.
#include "sim_core/hull/supramax.hpp"

#include <cmath>

#include "sim_core/common/constants.hpp"

namespace holdwatch::hull {

ShipData supramax_s1() {
  using stability::deg_to_rad;
  ShipData s;
  s.length_overall = 190.0;    // typical (e.g. 56-58k designs: 189.99 m)
  s.length_pp = 185.6;         // typical
  s.length_waterline = 189.0;  // assumed, ~1.02 L_pp at full draught
  s.breadth = 32.26;           // typical (Panamax lock limit)
  s.depth = 18.0;              // typical
  s.draft = 12.8;              // typical scantling draught
  s.block_coefficient = 0.84;  // assumed, typical 0.83-0.86 for Supramax
  // derived: rho_sw L_pp B T C_b = 65 987 t
  s.displacement = kSeawaterDensity * s.length_pp * s.breadth * s.draft * s.block_coefficient;
  s.lightship = 10.3e6;   // assumed, typical 10-11 000 t
  s.consumables = 2.2e6;  // assumed: bunkers, fresh water, stores
  // derived: deadweight 55 687 t, of which cargo 53 487 t
  s.cargo_mass = s.displacement - s.lightship - s.consumables;
  s.km = 13.23;               // derived: scripts/s1_gz_table.py (GZ/sin phi + KG at 1 deg)
  s.kg = 10.58;               // assumed loading condition (see note above); GM0 = 2.65 m
  s.roll_axis_height = s.kg;  // assumed: roll axis through G, the usual 1-DOF choice
  // derived: 2008 IS Code Part A 2.3.4 T_r = 2 C B / sqrt(GM),
  // C = 0.373 + 0.023 B/d - 0.043 L_wl/100 = 0.3497 -> 13.86 s
  {
    const double c = 0.373 + 0.023 * s.breadth / s.draft - 0.043 * s.length_waterline / 100.0;
    s.roll_period = 2.0 * c * s.breadth / std::sqrt(s.gm());
  }
  s.damping_ratio = 0.05;               // assumed, bilge keels, zero speed (typical 0.03-0.08)
  s.quadratic_damping_ratio = 0.2;      // assumed; adds zeta ~0.03 at 20 deg amplitude
  s.added_inertia_ratio = 0.2;          // assumed, typical 0.1-0.3 of the dry inertia
  s.flooding_angle = deg_to_rad(45.0);  // assumed: air pipes and ventilators
  // derived: atan(2 (D - T) / B) = 17.9 deg
  s.deck_edge_angle = std::atan(2.0 * (s.depth - s.draft) / s.breadth);
  // derived: 2008 IS Code 2.3.4 r = 0.73 + 0.6 (KG - T) / T = 0.626
  s.wave_slope_coefficient = 0.73 + 0.6 * (s.kg - s.draft) / s.draft;
  // derived: scripts/s1_gz_table.py 0 (KN, prismatic midship section), every 5 deg
  const double kn[] = {0.000, 1.155, 2.316, 3.487, 4.652, 5.644, 6.488, 7.224, 7.871, 8.426,
                       8.877, 9.216, 9.451, 9.589, 9.637, 9.600, 9.482, 9.286, 9.018, 8.681,
                       8.280, 7.821, 7.311, 6.757, 6.169, 5.558, 4.939, 4.335, 3.748, 3.151,
                       2.562, 2.013, 1.554, 1.189, 0.819, 0.418, 0.000};
  for (int i = 0; i < 37; ++i) {
    s.kn_heel.push_back(deg_to_rad(5.0 * i));
    s.kn.push_back(kn[i]);
  }
  // assumed: No. 1 (forward, shorter) to No. 5; 139.2 m of cargo length, 75 % of L_pp
  s.hold_lengths = {25.6, 28.8, 28.8, 28.8, 27.2};
  s.hold.double_bottom_height = 1.8;        // assumed, typical 1.6-2.0 m
  s.hold.hopper_angle = deg_to_rad(45.0);   // assumed, typical 40-50 deg
  s.hold.hopper_width = 5.6;                // assumed
  s.hold.topside_knuckle_height = 13.0;     // assumed
  s.hold.topside_angle = deg_to_rad(30.0);  // assumed, typical 30 deg (self-trimming)
  s.hold.hatch_width = 18.0;                // assumed
  s.hold.coaming_height = 1.8;              // assumed, typical 1.5-2.0 m
  s.cargo_bulk_density = 1600.0;  // assumed, nickel ore (laterite) as stowed, SF 0.625 m^3/t
  return s;
}

}  // namespace holdwatch::hull
