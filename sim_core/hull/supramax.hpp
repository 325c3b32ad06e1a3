// Validation scene S1: a ~55 000 t deadweight Supramax bulk carrier loaded with nickel ore.
#pragma once

#include "sim_core/hull/ship_data.hpp"

namespace holdwatch::hull {

/// The S1 data set; every number's source is in supramax.cpp ("typical" = representative of
/// published Supramax particulars, "assumed" = chosen here, "derived" = computed from others).
ShipData supramax_s1();

}  // namespace holdwatch::hull
