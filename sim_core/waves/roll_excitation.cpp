#include "sim_core/waves/roll_excitation.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim_core/common/constants.hpp"

namespace holdwatch::waves {

double effective_wave_slope_coefficient(double kg, double draft) {
  if (!(draft > 0.0)) throw std::invalid_argument("effective_wave_slope_coefficient: draft <= 0");
  const double r = 0.73 + 0.6 * (kg - draft) / draft;
  return std::clamp(r, 0.0, 1.0);
}

BeamSeaRollExcitation::BeamSeaRollExcitation(const WaveField& field, double displacement, double gm,
                                             double kappa_eff, double position)
    : field_(&field), coefficient_(displacement * kGravity * gm * kappa_eff), position_(position) {}

}  // namespace holdwatch::waves
